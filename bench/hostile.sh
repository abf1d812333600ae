#!/usr/bin/env bash
# Hostile but valid inputs (issue 16): shapes that made ergc quadratic or
# huge, each timed as a whole `ergc` process (wall seconds, peak RSS).
#   - a closed bipyramid, 200k triangles, both apexes of valence 100k, its
#     faces in forward, reversed and random order (info, encode, repair);
#   - 80,000 copies of one triangle (info);
#   - one OBJ polygon of 160k corners, convex and star-shaped (info);
#   - one OBJ face line of 100 MB (info);
#   - fertility at 1,048,576 slices (graph: refused up front).
# Usage: bash bench/hostile.sh [WORK_DIR]   (default: a temporary directory)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ERGC_BUILD_DIR:-$root/build}
ergc="$build/bin/ergc"
[[ -x "$ergc" ]] || { echo "hostile.sh: $ergc not built" >&2; exit 1; }
work=${1:-$(mktemp -d)}
mkdir -p "$work"
python3 - "$work" <<'PY'
import math, random, sys
work = sys.argv[1]
def bipyramid(n, order):
    lines = ['OFF', '%d %d 0' % (n + 2, 2 * n), '0 0 1', '0 0 -1']
    lines += ['%.17g %.17g 0' % (math.cos(2 * math.pi * i / n), math.sin(2 * math.pi * i / n)) for i in range(n)]
    faces = []
    for i in range(n):
        a, b = 2 + i, 2 + (i + 1) % n
        faces += ['3 %d %d 0' % (a, b), '3 %d %d 1' % (b, a)]
    if order == 'reversed': faces.reverse()
    if order == 'random': random.Random(1).shuffle(faces)
    open('%s/bipyramid_%s.off' % (work, order), 'w').write('\n'.join(lines + faces) + '\n')
for order in ('forward', 'reversed', 'random'): bipyramid(100000, order)
open(work + '/copies.off', 'w').write('OFF\n3 80000 0\n0 0 0\n1 0 0\n0 1 0\n' + '3 0 1 2\n' * 80000)
n = 160000
for name, inner in (('convex', 1.0), ('star', 0.5)):
    with open('%s/polygon_%s.obj' % (work, name), 'w') as f:
        for i in range(n):
            r = 1.0 if i % 2 == 0 else inner
            f.write('v %.17g %.17g 0\n' % (r * math.cos(2 * math.pi * i / n), r * math.sin(2 * math.pi * i / n)))
        f.write('f ' + ' '.join(str(i + 1) for i in range(n)) + '\n')
with open(work + '/long_face.obj', 'w') as f:
    f.write('v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nf ' + '1 2 3 4 ' * (100 * 1024 * 1024 // 8) + '\n')
PY
run() {  # label, then the ergc arguments
  local label=$1
  shift
  /usr/bin/time -o "$work/time.txt" -f '%e %M' "$ergc" "$@" >/dev/null 2>&1 || true
  read -r seconds kib < <(tail -1 "$work/time.txt")
  printf '| %s | %s | %.0f |\n' "$label" "$seconds" "$((kib / 1024))"
}
echo "| input and verb | seconds | peak RSS MB |"
echo "|---|---:|---:|"
for order in forward reversed random; do
  run "bipyramid 200k, $order: info" info "$work/bipyramid_$order.off"
  run "bipyramid 200k, $order: encode" encode "$work/bipyramid_$order.off" -o "$work/out.erg"
  run "bipyramid 200k, $order: repair" repair "$work/bipyramid_$order.off" -o "$work/out.off"
done
run "80,000 copies of a triangle: info" info "$work/copies.off"
run "convex polygon, 160k corners: info" info "$work/polygon_convex.obj"
run "star polygon, 160k corners: info" info "$work/polygon_star.obj"
run "100 MB face line: info" info "$work/long_face.obj"
run "fertility, 1,048,576 slices: graph (refused)" graph "$root/samples/fertility.off" --slices 1048576
