#!/usr/bin/env bash
# Regenerates dist/, what posetween::scene compiles into the viewer's page
# (scene/CMakeLists.txt embeds it with src/page.html), from the locked npm
# packages: three.js and esbuild at the versions in package-lock.json.
#   dist/viewer.min.js   src/viewer.js and three.js, bundled and minified
#   dist/draco.b64       three.js's Draco decoder for glTF (its WebAssembly
#                        wrapper and module, base64, one per line): only in
#                        pages whose GLB holds KHR_draco_mesh_compression
# The same lock gives the same bytes (the tests check that the committed
# files are what this script makes: tests/viewer).
#   viewer/build.sh            rebuild dist/
#   viewer/build.sh --check    rebuild into a temporary folder and compare
set -euo pipefail
cd "$(dirname "$0")"
dir=dist
[ "${1:-}" = "--check" ] && dir="$(mktemp -d)"
out="$dir/viewer.min.js"
[ -d node_modules/three ] && [ -d node_modules/esbuild ] || npm ci --no-audit --no-fund --loglevel=error
mkdir -p "$dir"
# import.meta.url: DRACOLoader makes its decoder's URLs from it at load
# time (an IIFE has none); the page never fetches them (src/viewer.js).
node_modules/.bin/esbuild src/viewer.js --bundle --minify --format=iife --target=es2020 \
  --define:import.meta.url='"file:///posetween/three/examples/jsm/loaders/DRACOLoader.js"' \
  --legal-comments=eof --charset=ascii --log-level=warning --outfile="$out"
draco=node_modules/three/examples/jsm/libs/draco/gltf
{ base64 -w0 "$draco/draco_wasm_wrapper.js"; echo; base64 -w0 "$draco/draco_decoder.wasm"; echo; } > "$dir/draco.b64"
# The script is inlined in a <script> element: it must not close it or open
# an HTML comment there.
if grep -qiE '</script|<!--' "$out"; then
  echo "viewer/build.sh: $out contains '</script' or '<!--', which would break the page" >&2
  exit 1
fi
if [ "${1:-}" = "--check" ]; then
  for f in viewer.min.js draco.b64; do
    if ! cmp -s "$dir/$f" "dist/$f"; then
      echo "viewer/build.sh: dist/$f is not what src/ and package-lock.json make (run viewer/build.sh)" >&2
      rm -rf "$dir"; exit 1
    fi
  done
  rm -rf "$dir"
  echo "viewer/build.sh: dist/ is up to date"
fi
