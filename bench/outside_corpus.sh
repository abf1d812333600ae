#!/usr/bin/env bash
# The rate-distortion bench (bench/rate_distortion.sh) on meshes the encoder
# was not tuned on: twelve corpus meshes the tuning never looked at (eleven
# of good/ of 1,120-52,000 triangles, genus 0-3, CAD and scanned, and
# valid/bones.off with its 26 components), each turned 40 degrees about x and then -35 about y,
# which gives every one a slicing geometry no corpus run has seen. Writes the
# turned meshes (OFF, via `ergc repair`) with a MANIFEST.tsv of their rows to
# OUT_DIR/meshes, then runs bench/rate_distortion.sh on them into OUT_DIR
# (rate_distortion.tsv, summary.tsv, summary.md; 8 min on one core).
#   bench/outside_corpus.sh BUILD_DIR [OUT_DIR]     (OUT_DIR: BUILD_DIR/outside_corpus)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:?usage: bench/outside_corpus.sh BUILD_DIR [OUT_DIR]}" && pwd)"
out="${2:-$build/outside_corpus}"
corpus="$root/../shared/meshes"
ergc="$build/bin/ergc"
python=/usr/bin/python3
meshes=(good/3holes.off good/bull.off good/cow.off good/elk.off good/homer.obj
        good/armadillo.off good/rotor_small.off good/round.stl good/torus.STL
        good/elephant.obj valid/bones.off good/bumpy-cube.obj)
[[ -x "$ergc" ]] || { echo "outside_corpus: no $ergc (build first)" >&2; exit 2; }

mkdir -p "$out/meshes/good"
manifest="$out/meshes/MANIFEST.tsv"
head -1 "$corpus/MANIFEST.tsv" >"$manifest"
for mesh in "${meshes[@]}"; do
  name="$(basename "${mesh%.*}")_r40.off"
  "$ergc" repair "$corpus/$mesh" -o "$out/meshes/plain.off" >/dev/null
  # Turned about x, then y; the faces as they were.
  "$python" - "$out/meshes/plain.off" "$out/meshes/good/$name" <<'PY'
import math, sys
tokens = open(sys.argv[1]).read().split()
assert tokens[0] == "OFF"
vertices, faces = int(tokens[1]), int(tokens[2])
cx, sx = math.cos(math.radians(40)), math.sin(math.radians(40))
cy, sy = math.cos(math.radians(-35)), math.sin(math.radians(-35))
lines, i = ["OFF", f"{vertices} {faces} 0"], 4
for _ in range(vertices):
    x, y, z = map(float, tokens[i:i + 3])
    i += 3
    y, z = cx * y - sx * z, sx * y + cx * z
    x, z = cy * x + sy * z, -sy * x + cy * z
    lines.append(f"{x!r} {y!r} {z!r}")
for _ in range(faces):
    n = int(tokens[i])
    lines.append(" ".join(tokens[i:i + n + 1]))
    i += n + 1
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
PY
  # The original's row under the new name (a turn changes no topology).
  awk -F'\t' -v OFS='\t' -v file="good/$name" -v mesh="$mesh" \
    '$1 == mesh { $1 = file; print }' "$corpus/MANIFEST.tsv" >>"$manifest"
done
rm -f "$out/meshes/plain.off"
ERGC_MESHES="$out/meshes" "$root/bench/rate_distortion.sh" "$build" "$out"
