#!/usr/bin/env bash
# Prints a hash list of what ergc writes: for every closed corpus mesh up to
# 100k triangles (good/ and valid/), the .erg of an encode at the paper's
# fixed slicing (--slices 32), the same with --draco and the binary PLY of
# its default decode; for every golden .erg in tests/data, its decode. (The
# error-bounded default decodes many candidates per mesh: too slow for a
# list to diff after every step.) Two builds that print the same list produce
# the same bytes (issue 17 keeps one in tests/data/output_hashes.tsv).
#
#   scripts/output-hashes.sh BUILD_DIR [MESHES_DIR] > hashes.tsv
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
ergc=${1:?usage: output-hashes.sh BUILD_DIR [MESHES_DIR]}/bin/ergc
meshes=${2:-$root/../shared/meshes}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

hash_of() { if [[ -f $1 ]]; then sha256sum "$1" | cut -c1-16; else echo "-"; fi; }

one_mesh() {
  local rel=$1 name out
  name=${rel//\//_}
  out=$work/$name
  "$ergc" encode "$meshes/$rel" -o "$out.erg" --slices 32 >/dev/null 2>&1 || true
  "$ergc" encode "$meshes/$rel" -o "$out.draco.erg" --slices 32 --draco >/dev/null 2>&1 || true
  [[ -f $out.erg ]] && { "$ergc" decode "$out.erg" -o "$out.ply" >/dev/null 2>&1 || true; }
  printf '%s\t%s\t%s\t%s\n' "$rel" "$(hash_of "$out.erg")" "$(hash_of "$out.draco.erg")" \
    "$(hash_of "$out.ply")"
}

one_golden() {
  local file=$1 out
  out=$work/golden_$(basename "$file")
  "$ergc" decode "$file" -o "$out.ply" >/dev/null 2>&1 || true
  printf 'tests/data/%s\t-\t-\t%s\n' "$(basename "$file")" "$(hash_of "$out.ply")"
}
export -f one_mesh one_golden hash_of
export ergc meshes work

printf 'input\terg\tdraco_erg\tdecoded_ply\n'
awk -F'\t' 'NR > 1 && ($13 == "good" || $13 == "valid") && $5 != "-" && $5 <= 100000 {print $1}' \
  "$meshes/MANIFEST.tsv" | sort | xargs -P "$(nproc)" -I{} bash -c 'one_mesh "$1"' _ {} | sort
find "$root/tests/data" -maxdepth 1 -name '*.erg' | sort |
  xargs -P "$(nproc)" -I{} bash -c 'one_golden "$1"' _ {} | sort
