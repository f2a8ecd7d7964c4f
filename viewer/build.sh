#!/usr/bin/env bash
# Regenerates dist/viewer.min.js, the viewer's script that posetween::scene
# compiles in (scene/CMakeLists.txt embeds it and src/page.html), from the
# locked npm packages: three.js and esbuild at the versions in
# package-lock.json. The same lock gives the same bytes (the tests check
# that the committed bundle is what this script makes: tests/viewer).
#   viewer/build.sh            rebuild dist/viewer.min.js
#   viewer/build.sh --check    rebuild into a temporary file and compare
set -euo pipefail
cd "$(dirname "$0")"
out=dist/viewer.min.js
[ "${1:-}" = "--check" ] && out="$(mktemp)"
[ -d node_modules/three ] && [ -d node_modules/esbuild ] || npm ci --no-audit --no-fund --loglevel=error
mkdir -p dist
node_modules/.bin/esbuild src/viewer.js --bundle --minify --format=iife --target=es2020 \
  --legal-comments=eof --charset=ascii --log-level=warning --outfile="$out"
# The script is inlined in a <script> element: it must not close it or open
# an HTML comment there.
if grep -qiE '</script|<!--' "$out"; then
  echo "viewer/build.sh: $out contains '</script' or '<!--', which would break the page" >&2
  exit 1
fi
if [ "${1:-}" = "--check" ]; then
  if ! cmp -s "$out" dist/viewer.min.js; then
    echo "viewer/build.sh: dist/viewer.min.js is not what src/ and package-lock.json make (run viewer/build.sh)" >&2
    rm -f "$out"; exit 1
  fi
  rm -f "$out"
  echo "viewer/build.sh: dist/viewer.min.js is up to date"
fi
