#!/usr/bin/env bash
# The decode-time table of docs/web.md: for each named closed corpus mesh
# (default: the twelve of bench/glb_sizes.sh and ten more), the
# default sketch (`ergc encode M -o M.erg`) decoded natively (`ergc decode
# --json` seconds) and by the WebAssembly decoder in node (decodeSeconds),
# the fastest of REPEATS runs of each, and whether the two surfaces are the
# same bit for bit (they should be). Prints a Markdown table, the median and worst
# ratio, and the size of the module files.
#   bench/web_decode.sh [BUILD_DIR] [WEB_BUILD_DIR] [MESH...]
#   (defaults: build, BUILD_DIR/web; meshes relative to ../shared/meshes; REPEATS=5)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
web="${2:-$build/web}"
shift 2 || shift $# || true
ergc="$build/bin/ergc"
meshes="${ERGC_MESHES:-../shared/meshes}"
repeats="${REPEATS:-5}"
source bench/corpus_lists.sh
list=("$@")
if [[ ${#list[@]} -eq 0 ]]; then
  list=("${glb_meshes[@]}" good/1002_tray_bottom.STL good/armadillo.off good/bumpy-cube.obj
        good/eight.off good/elk.off good/horse.ply good/igea.ply good/knot.off
        good/rotor_small.off good/sphere.off)
fi
[[ -f "$web/ergc_decoder.js" ]] || { echo "web_decode: no web build in $web (scripts/build-web.sh)" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
sketches=()
for rel in "${list[@]}"; do
  [[ -f "$meshes/$rel" ]] || { echo "skip $rel: not found" >&2; continue; }
  name=$(basename "${rel%%.*}")
  "$ergc" encode "$meshes/$rel" -o "$work/$name.erg" >/dev/null 2>&1 || { echo "skip $rel: encode failed" >&2; continue; }
  best=
  for ((k = 0; k < repeats; ++k)); do
    "$ergc" decode "$work/$name.erg" -o "$work/$name.obj" --json >"$work/$name.native.json"
    best=$(python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['seconds']; b=sys.argv[2]; print(min(s, float(b)) if b else s)" "$work/$name.native.json" "$best")
  done
  echo "$rel $best" >>"$work/native.txt"
  sketches+=("$work/$name.erg")
done
node bench/web_decode.mjs "$web" "$repeats" "${sketches[@]}" >"$work/web.jsonl"
python3 - "$work" "$web" <<'PY'
import gzip, json, os, statistics, sys
work, web = sys.argv[1], sys.argv[2]
native = [l.split() for l in open(os.path.join(work, "native.txt"))]
rows = [json.loads(l) for l in open(os.path.join(work, "web.jsonl"))]
print("| mesh | sketch B | triangles | genus | native s | wasm s (1st / best) | wasm / native | same surface |")
print("|---|---:|---:|---:|---:|---:|---:|---|")
ratios = []
for (rel, seconds), r in zip(native, rows):
    name = os.path.basename(r["file"])[:-4]
    d = json.load(open(os.path.join(work, name + ".native.json")))
    same = d["faces"] == r["triangles"] and d["genus"] == r["genus"]
    ratio = r["warm"] / float(seconds)
    ratios.append(ratio)
    print(f"| {rel} | {os.path.getsize(r['file'])} | {r['triangles']}{'' if same else ' (native ' + str(d['faces']) + ')'} | "
          f"{r['genus']} | {float(seconds):.3f} | {r['first']:.3f} / {r['warm']:.3f} | {ratio:.2f} | "
          f"{'yes' if r['same'] else 'NO'} |")
print()
print(f"wasm / native over {len(ratios)} sketches: median {statistics.median(ratios):.2f}, "
      f"worst {max(ratios):.2f}; the same surface on {sum(r['same'] for r in rows)} of {len(rows)}")
for f in ("ergc_wasm.wasm", "ergc_wasm.js", "ergc_decoder.js", "ergc_worker.js", "ergc_worker_client.js", "ERGCLoaderPlugin.js"):
    p = os.path.join(web, f)
    if os.path.exists(p):
        data = open(p, "rb").read()
        print(f"{f}: {len(data)} B, {len(gzip.compress(data, 9))} B gzipped")
PY
