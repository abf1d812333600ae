#!/usr/bin/env bash
# The progressive-sketch table of docs/FORMAT.md ("Chunks"): for each mesh
# given (default: a set of closed corpus meshes), the default sketch in
# format version 4 against the same encode in version 3 (the bytes of an
# ergc 0.4.0 binary, V3_ERGC, when given), its chunk count, and for every
# prefix of whole chunks its bytes and the Hausdorff distance `ergc compare`
# measures on `ergc decode --max-bytes N`. Prints one Markdown row per prefix.
#   bench/progressive_chunks.sh BUILD_DIR [MESH...]     (env V3_ERGC: a v3 ergc)
set -euo pipefail
cd "$(dirname "$0")/.."
ergc="$1/bin/ergc"
shift
meshes="${ERGC_MESHES:-../shared/meshes}"
if [ $# -eq 0 ]; then
  set -- "$meshes"/good/{eight.off,plate_holes.STL,round.stl,elk.off,knot.off,3holes.off,rotor_small.off,cow.off,bunny.off,fertility.off}
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "| mesh | triangles | v3 bytes | v4 bytes | chunks | prefix | bytes | stored Hausdorff | measured Hausdorff | genus kept |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"
for mesh in "$@"; do
  name="$(basename "$mesh")"
  "$ergc" encode "$mesh" -o "$work/s.erg" --json > "$work/enc.json"
  v3="-"
  if [ -n "${V3_ERGC:-}" ]; then
    "$V3_ERGC" encode "$mesh" -o "$work/s3.erg" >/dev/null && v3=$(stat -c %s "$work/s3.erg")
  fi
  "$ergc" info "$work/s.erg" --json > "$work/info.json"
  triangles=$("$ergc" info "$mesh" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["faces"])')
  python3 -c 'import json,sys
for c in json.load(open(sys.argv[1]))["chunks"]: print(c["bytes"], c["hausdorff_rel"])' "$work/info.json" > "$work/chunks.txt"
  count=$(wc -l < "$work/chunks.txt")
  k=0
  while read -r bytes stored; do
    "$ergc" decode "$work/s.erg" --max-bytes "$bytes" -o "$work/x.ply" --json > "$work/dec.json"
    measured=$("$ergc" compare "$mesh" "$work/x.ply" --json | python3 -c 'import json,sys; print("%.5f" % json.load(sys.stdin)["hausdorff_rel"])')
    kept=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print("yes" if d["topology_ok"] and d["genus"]==d["original_genus"] else "NO")' "$work/dec.json")
    if [ "$k" -eq 0 ]; then
      echo "| $name | $triangles | $v3 | $(stat -c %s "$work/s.erg") | $count | 0 | $bytes | $stored | $measured | $kept |"
    else
      echo "| | | | | | $k | $bytes | $stored | $measured | $kept |"
    fi
    k=$((k + 1))
  done < "$work/chunks.txt"
done
