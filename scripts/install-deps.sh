#!/usr/bin/env bash
# Installs everything posetween needs from Debian 12 packages (and the npm
# registry for the glTF validator used by the tests). Safe to run again.
#   scripts/install-deps.sh            build, test and benchmark dependencies
#   scripts/install-deps.sh --render   also Blender, ffmpeg, Xvfb and Slurm for rendering, the add-on and the farm
#   scripts/install-deps.sh --fuzz     also clang-14 and Debian's OpenMesh source
#                                      for scripts/fuzz.sh (enables deb-src)
#   scripts/install-deps.sh --windows  also mingw-w64 (posix threads) and Wine, for
#                                      scripts/build-windows.sh (enables deb-src)
set -euo pipefail
cd "$(dirname "$0")/.."

render=0
fuzz=0
windows=0
for arg in "$@"; do
  case "$arg" in
    --render) render=1 ;;
    --fuzz) fuzz=1 ;;
    --windows) windows=1 ;;
    *) echo "install-deps.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

# The deb-src entries that match the deb entries configured under $1 (/etc/apt),
# in deb822 form: each enabled "Types: deb" stanza of sources.list.d/*.sources
# with its own URIs, suites, components and keys, and each "deb" line of
# sources.list (options in brackets kept when they name a key).
deb_src_of() {
  local f
  for f in "$1"/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk 'BEGIN { RS = ""; ORS = "\n\n" }
      /(^|\n)Types:[^\n]*[ \t]deb([ \t]|\n|$)/ && !/(^|\n)Enabled:[ \t]*no/ {
        n = split($0, lines, "\n"); out = ""
        for (i = 1; i <= n; i++) {
          if (lines[i] ~ /^#/) continue
          if (lines[i] ~ /^Types:/) lines[i] = "Types: deb-src"
          out = out lines[i] "\n"
        }
        printf "%s\n", out
      }' "$f"
  done
  [ -f "$1/sources.list" ] && awk '$1 == "deb" {
      keys = ""
      if ($2 ~ /^\[/) { opts = $2; sub(/^\[/, "", opts); sub(/\]$/, "", opts); if (opts ~ /signed-by=/) { sub(/.*signed-by=/, "", opts); keys = "Signed-By: " opts "\n" }; $2 = ""; $0 = $0; }
      comps = ""; for (i = 4; i <= NF; i++) comps = comps (i > 4 ? " " : "") $i
      printf "Types: deb-src\nURIs: %s\nSuites: %s\nComponents: %s\n%s\n", $2, $3, comps, keys
    }' "$1/sources.list"
  return 0
}

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps.sh: run as root or install sudo" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

packages=(build-essential cmake pkg-config
          libglm-dev libopenmesh-dev libtinygltf-dev libcli11-dev nlohmann-json3-dev
          libdraco-dev        # KHR_draco_mesh_compression glTF (decoded by posetween::scene)
          libnanoflann-dev    # the kd-tree of posetween/match_rigid.hpp
          libfcl-dev          # FCL 0.7: distance queries for --schedule collision-free
          catch2 libeigen3-dev libbenchmark-dev python3-scipy python3-numpy
          python3-dev python3-venv python3-pip   # the Python package (pip install .)
          assimp-testmodels   # outside models for the tests (Khronos glTF samples)
          mono-devel          # the C# binding's tests (mcs, mono)
          chromium            # the HTML viewer's tests (headless, through npm's playwright-core)
          libclang-rt-14-dev) # FuzzedDataProvider.h, for the fuzz targets' replay tests
# Node.js runs the glTF validator in the tests; keep a Node the machine already has.
command -v node >/dev/null || packages+=(nodejs)
command -v npm >/dev/null || packages+=(npm)
if [ "$render" -eq 1 ]; then
  packages+=(blender ffmpeg xvfb xauth)   # xvfb: the Blender add-on's UI test (undo, the panel's screenshot)
  packages+=(slurm-wlm munge)             # the farm script's tests (a one-node cluster)
fi
if [ "$windows" -eq 1 ]; then
  # The Windows cross build (the posix thread model, for std::thread) and
  # Wine to run its tests; its OpenMesh and draco come from Debian's source
  # packages (below).
  packages+=(g++-mingw-w64-x86-64-posix wine64 wine dpkg-dev)
fi
if [ "$fuzz" -eq 1 ] || [ "$windows" -eq 1 ]; then
  # libFuzzer, ASan and UBSan come with clang's runtime (only Recommended by
  # clang-14, hence named); dpkg-dev unpacks source packages.
  if [ "$fuzz" -eq 1 ]; then packages+=(clang-14 libclang-rt-14-dev dpkg-dev); fi
  # scripts/fuzz.sh and scripts/build-windows.sh compile OpenMesh's Core (and
  # the latter draco) from Debian's source packages (apt-get source), which
  # need deb-src entries. They are derived from the
  # machine's own deb entries (its mirror or proxy, as configured), never a
  # fixed host: every "Types: deb" stanza of /etc/apt/sources.list.d/*.sources
  # and every "deb" line of /etc/apt/sources.list, as deb-src.
  if ! grep -rqs "^Types:.*deb-src\|^deb-src" /etc/apt/sources.list /etc/apt/sources.list.d/ --include='*.sources' --include='*.list'; then
    derived="$(deb_src_of /etc/apt)"
    if [ -z "$derived" ]; then
      echo "install-deps.sh: no deb entry in /etc/apt/sources.list or /etc/apt/sources.list.d/*.sources to derive deb-src from" >&2
      exit 1
    fi
    printf '%s\n' "$derived" | "${sudo_cmd[@]}" tee /etc/apt/sources.list.d/posetween-debian-src.sources >/dev/null
  fi
fi

export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null

# The Khronos glTF-Validator, pinned in tests/gltf/package.json; the
# viewer's three.js, esbuild and playwright-core, pinned in
# viewer/package-lock.json (viewer/build.sh rebuilds the page's script from
# them; the tests drive Debian's chromium with playwright-core).
for dir in tests/gltf viewer; do
  if [ -f "$dir/package.json" ]; then
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
  fi
done
echo "install-deps.sh: dependencies installed"
