#!/usr/bin/env bash
# Rate-distortion against the peers (issue 18 item 6). For every closed corpus
# mesh (../shared/meshes/{good,valid}, closed per MANIFEST.tsv) with at least
# 1,000 triangles (and at most 300,000 unless --include-large):
#   draco     draco_encoder -qp Q -cl 10 (Q = 4..11) on a positions-only float32
#             PLY, decoded by draco_decoder;
#   gltfpack  the npm one pinned in tests/package-lock.json, -si S -cc for S from
#             0.5 down to 0.005, with and without -sa, on a float GLB of the mesh;
#             the GLB it writes is what is metered (ergc reads EXT_meshopt_compression);
#   ergc      `ergc encode --max-error E` for E = 0.01 0.02 0.05, decoded by
#             `ergc decode` (skipped with a notice while `ergc encode --help`
#             does not list --max-error).
# Every output is metered the same way: its bytes, and `ergc compare ORIGINAL
# DECODED --json` (hausdorff_rel: the symmetric Hausdorff distance relative to
# the original's diagonal; topology_equal: closed, manifold, same genus per
# component, which the table calls genus_kept).
#
# Writes OUT_DIR/rate_distortion.tsv (one row per output; an interrupted run
# resumes where it stopped unless --fresh), OUT_DIR/summary.tsv (per target
# 0.01 0.02 0.05, mesh and codec: the smallest file within the target that
# keeps the genus) and OUT_DIR/summary.md (the table of docs/performance.md).
#   bench/rate_distortion.sh [--include-large] [--fresh] [--codecs draco,gltfpack,ergc]
#                            BUILD_DIR [OUT_DIR]        (OUT_DIR: BUILD_DIR/rate_distortion)
# ERGC_MESHES overrides the corpus folder. Plot: bench/plot_rate_distortion.py.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

include_large=0
fresh=0
codecs="draco,gltfpack,ergc"
while (($# > 0)); do
  case "$1" in
    --include-large) include_large=1 ;;
    --fresh) fresh=1 ;;
    --codecs)
      codecs="${2:?--codecs needs a list}"
      shift
      ;;
    -h | --help)
      sed -n '2,26p' "$0"
      exit 0
      ;;
    -*)
      echo "rate_distortion: unknown option $1" >&2
      exit 2
      ;;
    *) break ;;
  esac
  shift
done
build="$(cd "${1:?usage: bench/rate_distortion.sh [options] BUILD_DIR [OUT_DIR]}" && pwd)"
out="${2:-$build/rate_distortion}"
meshes="${ERGC_MESHES:-$root/../shared/meshes}"
ergc="$build/bin/ergc"
gltfpack="$root/tests/node_modules/.bin/gltfpack"
python=/usr/bin/python3 # Debian's, with python3-matplotlib (install-deps.sh)
max_triangles=300000
draco_qp=(4 5 6 7 8 9 10 11)
gltfpack_si=(0.5 0.35 0.25 0.18 0.12 0.08 0.05 0.035 0.02 0.01 0.005)
# The ergc targets; ERGC_MAX_ERRORS="0.02" runs one (each encode decodes many candidates).
read -r -a ergc_max_error <<<"${ERGC_MAX_ERRORS:-0.01 0.02 0.05}"

[[ -x "$ergc" ]] || { echo "rate_distortion: no $ergc (build first)" >&2; exit 2; }
[[ -f "$meshes/MANIFEST.tsv" ]] || { echo "rate_distortion: no corpus at $meshes" >&2; exit 2; }
mkdir -p "$out"
rows="$out/rate_distortion.tsv"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
started=$SECONDS

if ((fresh)) || [[ ! -s "$rows" ]]; then
  printf 'mesh\ttriangles\tcodec\tsetting\tbytes\thausdorff_rel\tgenus_kept\n' >"$rows"
fi
# Rows already measured (mesh, codec, setting), so that a rerun resumes.
declare -A measured=()
while IFS=$'\t' read -r mesh _ codec setting _; do
  measured["$mesh|$codec|$setting"]=1
done < <(tail -n +2 "$rows")

enabled() { [[ ",$codecs," == *",$1,"* ]]; }

# "HAUSDORFF_REL<TAB>yes|no" for DECODED against ORIGINAL; "NA<TAB>no" when
# ergc cannot compare them (an empty or unreadable output).
meter() { # ORIGINAL DECODED
  if ! "$ergc" compare "$1" "$2" --json >"$work/compare.json" 2>"$work/compare.err"; then
    printf 'NA\tno\n'
    return
  fi
  "$python" -c 'import json, sys
d = json.load(open(sys.argv[1]))
print("%.6g\t%s" % (d["hausdorff_rel"], "yes" if d["topology_equal"] else "no"))' "$work/compare.json"
}

row() { # NAME TRIANGLES CODEC SETTING BYTES ORIGINAL DECODED
  local metered
  metered="$(meter "$6" "$7")"
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4" "$5" "$metered" | tee -a "$rows" >&2
}

skip() { [[ -n "${measured["$1|$2|$3"]:-}" ]]; } # NAME CODEC SETTING

# The float32 PLY draco_encoder reads (it refuses ergc's double PLY), from
# the binary double PLY `ergc repair` writes.
float_ply() { # IN.ply OUT.ply
  "$python" - "$1" "$2" <<'PY'
import sys
import numpy as np
data = open(sys.argv[1], "rb").read()
end = data.index(b"end_header\n") + len(b"end_header\n")
header = data[:end].decode().split("\n")
vertices = int(next(l for l in header if l.startswith("element vertex")).split()[2])
faces = int(next(l for l in header if l.startswith("element face")).split()[2])
assert "property double x" in header and "property list uchar uint vertex_indices" in header
xyz = np.frombuffer(data, "<f8", 3 * vertices, end).astype("<f4")
tri = np.frombuffer(data, [("n", "u1"), ("v", "<u4", 3)], faces, end + 24 * vertices)
assert (tri["n"] == 3).all()
with open(sys.argv[2], "wb") as f:
    f.write((f"ply\nformat binary_little_endian 1.0\nelement vertex {vertices}\n"
             "property float x\nproperty float y\nproperty float z\n"
             f"element face {faces}\nproperty list uchar int vertex_indices\nend_header\n").encode())
    f.write(xyz.tobytes())
    out = np.zeros(faces, [("n", "u1"), ("v", "<i4", 3)])
    out["n"] = 3
    out["v"] = tri["v"]
    f.write(out.tobytes())
PY
}

draco_codec() { # ORIGINAL NAME TRIANGLES
  local q
  [[ -f "$work/mesh_f32.ply" ]] || float_ply "$work/mesh.ply" "$work/mesh_f32.ply"
  for q in "${draco_qp[@]}"; do
    skip "$2" draco "-qp $q" && continue
    draco_encoder -i "$work/mesh_f32.ply" -o "$work/d.drc" -qp "$q" -cl 10 >/dev/null
    draco_decoder -i "$work/d.drc" -o "$work/d.ply" >/dev/null
    row "$2" "$3" draco "-qp $q" "$(stat -c %s "$work/d.drc")" "$1" "$work/d.ply"
    rm -f "$work/d.drc" "$work/d.ply"
  done
}

gltfpack_codec() { # ORIGINAL NAME TRIANGLES
  local s aggressive setting
  for aggressive in "" "-sa"; do
    for s in "${gltfpack_si[@]}"; do
      setting="-si $s -cc${aggressive:+ $aggressive}"
      skip "$2" gltfpack "$setting" && continue
      # shellcheck disable=SC2086 # $aggressive is one option or none
      if ! "$gltfpack" -i "$work/mesh.glb" -o "$work/g.glb" -si "$s" -cc $aggressive \
        >/dev/null 2>"$work/gltfpack.err"; then
        echo "rate_distortion: gltfpack $setting failed on $2: $(tail -1 "$work/gltfpack.err")" >&2
        continue
      fi
      row "$2" "$3" gltfpack "$setting" "$(stat -c %s "$work/g.glb")" "$1" "$work/g.glb"
      rm -f "$work/g.glb"
    done
  done
}

# ---------------------------------------------------------------------------
# THE ERGC CODEC. `ergc encode MESH -o X.erg --max-error E --json` for each
# target (issue 18 item 1, being written), metered exactly like the peers:
# the .erg's bytes, and `ergc compare` against what `ergc decode` rebuilds.
# Until `ergc encode --help` lists --max-error, these rows are skipped.
ergc_has_max_error() { "$ergc" encode --help 2>/dev/null | grep -q -- '--max-error'; }

ergc_codec() { # ORIGINAL NAME TRIANGLES
  local e
  for e in "${ergc_max_error[@]}"; do
    skip "$2" ergc "--max-error $e" && continue
    if ! "$ergc" encode "$1" -o "$work/e.erg" --max-error "$e" --json >"$work/encode.json" \
      2>"$work/encode.err"; then
      echo "rate_distortion: ergc encode --max-error $e failed on $2: $(tail -1 "$work/encode.err")" >&2
      continue
    fi
    if ! "$ergc" decode "$work/e.erg" -o "$work/e.ply" >/dev/null 2>"$work/decode.err"; then
      echo "rate_distortion: ergc decode failed on $2 at --max-error $e: $(tail -1 "$work/decode.err")" >&2
      continue
    fi
    row "$2" "$3" ergc "--max-error $e" "$(stat -c %s "$work/e.erg")" "$1" "$work/e.ply"
    rm -f "$work/e.erg" "$work/e.ply"
  done
}
# ---------------------------------------------------------------------------

if enabled draco && ! command -v draco_encoder >/dev/null; then
  echo "rate_distortion: draco_encoder not found (Debian package draco); skipping Draco" >&2
  codecs="${codecs//draco/}"
fi
if enabled gltfpack && [[ ! -x "$gltfpack" ]]; then
  echo "rate_distortion: $gltfpack not found (npm ci in tests/); skipping gltfpack" >&2
  codecs="${codecs//gltfpack/}"
fi
if enabled ergc && ! ergc_has_max_error; then
  echo "rate_distortion: notice: ergc encode has no --max-error yet; the ergc rows are skipped" >&2
  codecs="${codecs//ergc/}"
fi

# The closed meshes of good/ and valid/ (MANIFEST columns: file, closed, category).
mapfile -t corpus < <(awk -F'\t' 'NR > 1 && $9 == "yes" && ($13 == "good" || $13 == "valid") { print $1 }' \
  "$meshes/MANIFEST.tsv")
for name in "${corpus[@]}"; do
  original="$meshes/$name"
  # Triangles as ergc reads the mesh (polygons triangulated).
  triangles="$("$ergc" info "$original" --json | "$python" -c 'import json, sys; print(json.load(sys.stdin)["faces"])')"
  if ((triangles < 1000)) || { ((triangles > max_triangles)) && ((!include_large)); }; then
    continue
  fi
  echo "== $name ($triangles triangles)" >&2
  rm -f "$work"/mesh*
  # The peers' input: the mesh as ergc reads it, written as a double PLY (for
  # Draco's float32 one) and a float GLB (gltfpack reads glTF or OBJ).
  "$ergc" repair "$original" -o "$work/mesh.ply" >/dev/null
  "$ergc" repair "$original" -o "$work/mesh.glb" >/dev/null
  enabled draco && draco_codec "$original" "$name" "$triangles"
  enabled gltfpack && gltfpack_codec "$original" "$name" "$triangles"
  enabled ergc && ergc_codec "$original" "$name" "$triangles"
done

# Per target: the smallest file of each codec within it that keeps the genus,
# and how often each codec's outputs (and its smallest file within the target,
# whatever the genus) lost the genus.
"$python" - "$rows" "$out/summary.tsv" "$out/summary.md" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
for r in rows:
    r["bytes"] = int(r["bytes"])
    r["h"] = float(r["hausdorff_rel"]) if r["hausdorff_rel"] != "NA" else float("inf")
    r["kept"] = r["genus_kept"] == "yes"
meshes = sorted({r["mesh"] for r in rows})
codecs = [c for c in ("ergc", "draco", "gltfpack") if any(r["codec"] == c for r in rows)]
peers = [c for c in codecs if c != "ergc"]
triangles = {r["mesh"]: int(r["triangles"]) for r in rows}
targets = (0.01, 0.02, 0.05)
with open(sys.argv[2], "w") as f:
    w = csv.writer(f, delimiter="\t", lineterminator="\n")
    w.writerow(["target", "mesh", "triangles", "codec", "bytes", "setting", "hausdorff_rel",
                "smallest_within_target_bytes", "smallest_within_target_genus_kept"])
    best = {}
    for t in targets:
        for m in meshes:
            for c in codecs:
                within = sorted((r for r in rows if r["mesh"] == m and r["codec"] == c and r["h"] <= t),
                                key=lambda r: r["bytes"])
                kept = [r for r in within if r["kept"]]
                b = kept[0] if kept else None
                best[t, m, c] = (b, within[0] if within else None)
                w.writerow([t, m, triangles[m], c, b["bytes"] if b else "", b["setting"] if b else "",
                            b["hausdorff_rel"] if b else "",
                            within[0]["bytes"] if within else "",
                            ("yes" if within[0]["kept"] else "no") if within else ""])

def median(values):
    return f"{statistics.median(values):,.0f}" if values else "–"

lines = []
head = ["target", "meshes"] + [f"{c}: reached · median B" for c in codecs] + \
       ["best peer: median B", "gltfpack's smallest within target lost the genus"]
lines.append("| " + " | ".join(head) + " |")
lines.append("|" + "---|" * len(head))
for t in targets:
    cells = [f"{t:.0%}", str(len(meshes))]
    for c in codecs:
        got = [best[t, m, c][0]["bytes"] for m in meshes if best[t, m, c][0]]
        cells.append(f"{len(got)} · {median(got)}")
    best_peer = [min(best[t, m, c][0]["bytes"] for c in peers if best[t, m, c][0])
                 for m in meshes if any(best[t, m, c][0] for c in peers)]
    cells.append(f"{median(best_peer)} ({len(best_peer)} meshes)")
    smallest = [best[t, m, "gltfpack"][1] for m in meshes if "gltfpack" in codecs and best[t, m, "gltfpack"][1]]
    lost = sum(1 for r in smallest if not r["kept"])
    cells.append(f"{lost} of {len(smallest)}" if smallest else "–")
    lines.append("| " + " | ".join(cells) + " |")
lines.append("")
for c in codecs:
    mine = [r for r in rows if r["codec"] == c]
    lost = sum(1 for r in mine if not r["kept"])
    hit = sorted({r["mesh"] for r in mine if not r["kept"]})
    lines.append(f"- {c}: {lost} of {len(mine)} outputs lost the genus "
                 f"({len(hit)} of {len({r['mesh'] for r in mine})} meshes at some setting)")
open(sys.argv[3], "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
elapsed=$((SECONDS - started))
echo "rate_distortion: $(($(wc -l <"$rows") - 1)) rows in $rows, summary in $out/summary.tsv and $out/summary.md; this run took $((elapsed / 60)) min $((elapsed % 60)) s" >&2
