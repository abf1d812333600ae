#!/usr/bin/env bash
# The GLB table of docs/glb.md: for each named closed corpus mesh (default:
# twelve with >= 5,000 triangles), the default sketch (`ergc encode M -o M.erg`)
# decoded to the default GLB (Draco, normals, decimated within half the
# sketch's error) and to `--compress meshopt`, with the triangles before and
# after decimation, the decode's seconds, and
# `ergc compare original M.glb`: Hausdorff distance and normal deviation to
# the original, and whether the topology is equal; beside it gltfpack's
# smallest file within the GLB's own distance, from the metered gltfpack
# outputs (-si S -cc, with and without -sa) of bench/rate_distortion.sh in
# docs/rate_distortion.tsv ($ERGC_PEER_ROWS), and whether it kept the genus.
# Prints a Markdown table and the medians.
#   bench/glb_sizes.sh [BUILD_DIR] [MESH...]      (default: build; meshes relative to ../shared/meshes)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
shift || true
ergc="$build/bin/ergc"
meshes="${ERGC_MESHES:-../shared/meshes}"
source bench/corpus_lists.sh
list=("$@")
if [[ ${#list[@]} -eq 0 ]]; then
  list=("${glb_meshes[@]}")
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for rel in "${list[@]}"; do
  mesh="$meshes/$rel"
  name=$(basename "${rel%%.*}")
  "$ergc" encode "$mesh" -o "$work/$name.erg" >/dev/null 2>&1 || { echo "skip $rel" >&2; continue; }
  "$ergc" decode "$work/$name.erg" -o "$work/$name.glb" --json >"$work/$name.decode.json"
  "$ergc" decode "$work/$name.erg" -o "$work/$name.meshopt.glb" --compress meshopt >/dev/null
  "$ergc" compare "$mesh" "$work/$name.glb" --json >"$work/$name.compare.json"
  "$ergc" info "$work/$name.erg" --json >"$work/$name.info.json"
  python3 - "$rel" "$work/$name" <<'PY'
import json, os, sys
rel, base = sys.argv[1], sys.argv[2]
d = json.load(open(base + ".decode.json"))
c = json.load(open(base + ".compare.json"))
i = json.load(open(base + ".info.json"))
print(json.dumps({"mesh": rel, "triangles": i["original"]["faces"], "genus": i["genus"],
                  "erg": os.path.getsize(base + ".erg"), "glb": os.path.getsize(base + ".glb"),
                  "meshopt": os.path.getsize(base + ".meshopt.glb"),
                  "before": d["triangles_before_decimation"], "after": d["faces"],
                  "seconds": d["seconds"],
                  "sketch_hausdorff": i["hausdorff_rel"], "hausdorff": c["hausdorff_rel"],
                  "normals": c["normal_deviation_deg"], "genus_kept": c["topology_equal"]}))
PY
done >"$work/rows.jsonl"
python3 - "$work/rows.jsonl" "${ERGC_PEER_ROWS:-docs/rate_distortion.tsv}" <<'PY'
import csv, json, os, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
peers = list(csv.DictReader(open(sys.argv[2]), delimiter="\t")) if os.path.exists(sys.argv[2]) else []

def gltfpack_within(mesh, distance):
    """gltfpack's smallest metered file within `distance`, and its smallest that keeps the genus."""
    within = [p for p in peers if p["mesh"] == mesh and p["codec"] == "gltfpack"
              and float(p["hausdorff_rel"]) <= distance]
    smallest = min(within, key=lambda p: int(p["bytes"]), default=None)
    kept = min((p for p in within if p["genus_kept"] == "yes"), key=lambda p: int(p["bytes"]), default=None)
    return smallest, kept

print("| mesh | triangles | genus | .erg B | GLB B (Draco, default) | GLB / .erg | GLB B (meshopt) | triangles decoded → decimated | decode s | Hausdorff, sketch | Hausdorff, GLB | normal deviation | genus kept | gltfpack within the GLB's distance: smallest B · smallest keeping the genus B |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|")
ratios, meshopt_ratios = [], []
for r in rows:
    smallest, kept = gltfpack_within(r["mesh"], r["hausdorff"])
    peer = "none"
    if smallest:
        peer = f"{smallest['bytes']}{'' if smallest['genus_kept'] == 'yes' else ' (genus lost)'} · {kept['bytes'] if kept else 'none'}"
    if kept:
        ratios.append(r["glb"] / int(kept["bytes"]))
        meshopt_ratios.append(r["meshopt"] / int(kept["bytes"]))
    print(f"| {r['mesh']} | {r['triangles']} | {r['genus']} | {r['erg']} | {r['glb']} | {r['glb']/r['erg']:.2f} | "
          f"{r['meshopt']} | {r['before']} → {r['after']} | {r['seconds']:.2f} | {100*r['sketch_hausdorff']:.2f} % | "
          f"{100*r['hausdorff']:.2f} % | {r['normals']:.1f}° | {'yes' if r['genus_kept'] else 'NO'} | {peer} |")
med = lambda k: statistics.median(r[k] for r in rows)
print()
print(f"medians over {len(rows)} meshes: .erg {med('erg'):.0f} B, GLB {med('glb'):.0f} B "
      f"(decode {med('seconds'):.2f} s) "
      f"(GLB/.erg {statistics.median(r['glb']/r['erg'] for r in rows):.2f}), meshopt GLB {med('meshopt'):.0f} B, "
      f"Hausdorff {100*med('hausdorff'):.2f} %, normal deviation {med('normals'):.1f}°; "
      f"genus kept on {sum(r['genus_kept'] for r in rows)} of {len(rows)}")
if ratios:
    print(f"GLB / gltfpack's smallest genus-keeping file within the same distance: median "
          f"{statistics.median(ratios):.2f} (meshopt GLB {statistics.median(meshopt_ratios):.2f}) "
          f"over {len(ratios)} meshes; GLB no larger on {sum(x <= 1 for x in ratios)} "
          f"(meshopt {sum(x <= 1 for x in meshopt_ratios)})")
PY
