#!/usr/bin/env bash
# Renders the README's pictures through the viewer (web/viewer/) in headless
# chromium: for each mesh its original, T* coloured by region type (the
# `ergc graph -o .glb` output), the contours with the graph, and the decoded
# sketch, into docs/images/NAME_{original,regions,graph,sketch}.png; prints
# the captions (bytes, genus) as a Markdown table.
#
#   scripts/render-pictures.sh [BUILD_DIR [WEB_BUILD_DIR]]
#
# The sketch is decoded in the page by the WebAssembly decoder when
# WEB_BUILD_DIR (default BUILD_DIR/web, scripts/build-web.sh) holds it, else
# by the native ergc into a GLB (the same surface). ERGC_PICTURES_OUT
# writes elsewhere. Needs chromium and `npm ci` in tests/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
web_build=${2:-$build/web}
ergc=$build/bin/ergc
meshes=${ERGC_MESHES:-$root/../shared/meshes/good}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name, mesh file, height direction (the shape's up axis, so contours are
# horizontal and the graph upright); the views are in scripts/render_pictures.mjs.
pictures=(
  "fertility $root/samples/fertility.off y"
  "3holes $meshes/3holes.off x"
  "spot $meshes/spot.obj y"
)
for entry in "${pictures[@]}"; do
  read -r name mesh direction <<<"$entry"
  "$ergc" repair "$mesh" -o "$work/${name}.glb" >/dev/null 2>&1
  "$ergc" info "$mesh" --json >"$work/${name}_info.json"
  # 16 levels: fewer contours than the default 32, so the pictures stay legible
  "$ergc" graph "$mesh" -o "$work/${name}_graph.glb" --slices 16 --direction "$direction" \
    --json >"$work/${name}_graph.json"
  "$ergc" encode "$mesh" -o "$work/${name}.erg" --direction "$direction" >/dev/null
  "$ergc" decode "$work/${name}.erg" -o "$work/${name}_sketch.glb" \
    --json >"$work/${name}_sketch.json"
done
names=$(for entry in "${pictures[@]}"; do echo "${entry%% *}"; done)
out=${ERGC_PICTURES_OUT:-$root/docs/images}
node "$root/scripts/render_pictures.mjs" "$work" "$web_build" "$out" $names
