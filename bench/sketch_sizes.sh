#!/usr/bin/env bash
# The sketch-size table of docs/performance.md: for every closed corpus mesh in
# ../shared/meshes/{good,valid}, the default .erg sketch and the --draco one
# beside the raw binary PLY (formats::write_mesh: double coordinates) and
# draco_encoder's output at its defaults (fed the same mesh as a float32 PLY,
# which is all draco_encoder reads). Prints a Markdown table and the median ratio over meshes
# with >= 5000 triangles.
#   bench/sketch_sizes.sh [BUILD_DIR]      (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
tool="$build/bin/ergc_sketch_size"
meshes="${ERGC_MESHES:-../shared/meshes}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for mesh in "$meshes"/good/* "$meshes"/valid/*; do
  [ -f "$mesh" ] || continue
  ply="$work/m.ply"
  line="$("$tool" "$mesh" "$ply" "$work/f32.ply" 2>/dev/null)" || continue
  drc=0
  if echo "$line" | grep -q '"closed":true'; then
    draco_encoder -i "$work/f32.ply" -o "$work/m.drc" >/dev/null 2>&1 && drc=$(stat -c %s "$work/m.drc")
  fi
  echo "$line" | python3 -c "import json,sys; d=json.load(sys.stdin); d['drc_bytes']=$drc; print(json.dumps(d))"
done > "$work/all.jsonl"
python3 - "$work/all.jsonl" <<'PY'
import json, os, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
rows = [r for r in rows if r.get("closed")]
print("| mesh | triangles | genus | PLY bytes | draco_encoder bytes | .erg bytes | .erg --draco bytes | .erg / Draco mesh | points | largest section |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
ratios = []
for r in rows:
    name = "/".join(r["mesh"].split("/")[-2:])
    erg, ergd = r["erg"]["bytes"], r["erg_draco"]["bytes"]
    ratio = erg / r["drc_bytes"] if r["drc_bytes"] else float("nan")
    if r["triangles"] >= 5000 and r["drc_bytes"]:
        ratios.append(ratio)
    sec = max(r["erg"]["sections"].items(), key=lambda kv: kv[1])
    print(f"| {name} | {r['triangles']} | {r['genus']} | {r['ply_bytes']} | {r['drc_bytes']} | {erg} | {ergd} | {100*ratio:.2f}% | {r['erg']['points']} | {sec[0]} {sec[1]} |")
if ratios:
    print(f"\nmedian .erg / draco_encoder over {len(ratios)} closed meshes with >= 5000 triangles: {100*statistics.median(ratios):.2f}%")
tot = sum(r["erg"]["bytes"] for r in rows)
pts = sum(r["erg"]["sections"].get("points", 0) for r in rows)
print(f"points share of all .erg bytes: {100*pts/tot:.1f}%")
PY
