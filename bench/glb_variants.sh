#!/usr/bin/env bash
# The compression table of docs/glb.md ("Which compression by default"): for
# each named corpus mesh (default: fertility, bunny, eight, cow, elk), the
# default sketch (`ergc encode M -o M.erg`) decoded (default decode:
# decimated within half the sketch's error) to each GLB variant, with its bytes as written and after gzip -9
# (what a web server sends with transport compression). Prints a Markdown
# table and the medians.
#   bench/glb_variants.sh [BUILD_DIR] [MESH...]   (default: build; meshes relative to ../shared/meshes)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
shift || true
ergc="$build/bin/ergc"
meshes="${ERGC_MESHES:-../shared/meshes}"
list=("$@")
if [[ ${#list[@]} -eq 0 ]]; then
  list=(good/fertility.off good/bunny.off good/eight.off good/cow.off good/elk.off)
fi
source bench/corpus_lists.sh
# name and decode flags, in the table's column order
variants=("${glb_variants[@]}")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for rel in "${list[@]}"; do
  mesh="$meshes/$rel"
  name=$(basename "${rel%%.*}")
  "$ergc" encode "$mesh" -o "$work/$name.erg" >/dev/null 2>&1 || { echo "skip $rel" >&2; continue; }
  row="$rel $(stat -c %s "$work/$name.erg")"
  for v in "${variants[@]}"; do
    glb="$work/$name.${v%%:*}.glb"
    # shellcheck disable=SC2086
    faces=$("$ergc" decode "$work/$name.erg" -o "$glb" ${v#*:} --json |
      python3 -c 'import json,sys; print(json.load(sys.stdin)["faces"])')
    row+=" $(stat -c %s "$glb") $(gzip -9 -c "$glb" | wc -c)"
  done
  echo "$row $faces"
done >"$work/rows.txt"
python3 - "$work/rows.txt" "${variants[@]}" <<'PY'
import statistics, sys
names = [v.split(":")[0] for v in sys.argv[2:]]
rows = [l.split() for l in open(sys.argv[1])]
print("| mesh | triangles | .erg B | " + " | ".join(f"{n} B (gzip)" for n in names) + " |")
print("|---|---:|---:|" + "---:|" * len(names))
for r in rows:
    cells = [f"{int(r[2 + 2 * i]):,} ({int(r[3 + 2 * i]):,})" for i in range(len(names))]
    print(f"| {r[0]} | {int(r[-1]):,} | {int(r[1]):,} | " + " | ".join(cells) + " |")
med = lambda k: int(statistics.median(int(r[k]) for r in rows))
print(f"| median | | {med(1):,} | " +
      " | ".join(f"{med(2 + 2 * i):,} ({med(3 + 2 * i):,})" for i in range(len(names))) + " |")
PY
