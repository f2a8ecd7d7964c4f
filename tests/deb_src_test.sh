#!/usr/bin/env bash
# install-deps.sh's deb-src entries come from the machine's own deb entries
# (deb822 .sources and one-line sources.list), never from a fixed host.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
eval "$(sed -n '/^deb_src_of() {/,/^}/p' "$here/scripts/install-deps.sh")"
apt="$(mktemp -d)"
trap 'rm -rf "$apt"' EXIT
mkdir -p "$apt/sources.list.d"
printf 'Types: deb\nURIs: http://mirror.internal/debian\nSuites: bookworm bookworm-updates\nComponents: main\nSigned-By: /k.gpg\n\nTypes: deb\nURIs: http://off.example\nSuites: x\nComponents: main\nEnabled: no\n' \
  > "$apt/sources.list.d/a.sources"
printf 'deb [signed-by=/k2.gpg] http://proxy:3142/debian bookworm main contrib\n# deb http://commented.example x y\n' > "$apt/sources.list"
out="$(deb_src_of "$apt")"
expected='Types: deb-src
URIs: http://mirror.internal/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /k.gpg

Types: deb-src
URIs: http://proxy:3142/debian
Suites: bookworm
Components: main contrib
Signed-By: /k2.gpg'
if [ "$out" != "$expected" ]; then
  printf 'deb_src_test: got\n%s\n--- expected\n%s\n' "$out" "$expected" >&2
  exit 1
fi
grep -q 'deb.debian.org' <<<"$(sed -n '/^deb_src_of() {/,/^}/p' "$here/scripts/install-deps.sh")" && { echo "deb_src_test: a fixed host in deb_src_of" >&2; exit 1; }
echo "deb_src_test: ok"
