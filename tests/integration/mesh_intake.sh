#!/usr/bin/env bash
# A damaged mesh through a whole trial: a millimetre box without its top, with flipped faces, per-face
# corners and a degenerate triangle (meshes/box_open_top_mm.off), fitted to 9 cm. The trial must run
# to a recorded outcome (exit 0 or 1, never 2), say where the inertia comes from on its way and in
# result.json, and the result must match the schema.
set -euo pipefail
bin=$1; engine=$2; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mesh="$(dirname "$0")/meshes/box_open_top_mm.off"
rc=0
"$bin" trial --mesh "$mesh" --fit 0.09 --engine "$engine" --no-report --out "$work/t" > "$work/out.txt" 2>&1 || rc=$?
cat "$work/out.txt"
[ "$rc" -le 1 ] || { echo "trial exited $rc"; exit 1; }
grep -q "inertia from the convex hull: 8 boundary edges" "$work/out.txt" || { echo "no inertia note on the way"; exit 1; }
grep -q "as read 8 boundary, 0 non-manifold edges; after repair 8 boundary edges: 20 duplicate vertices merged" "$work/out.txt" ||
  { echo "no repair note"; exit 1; }
grep -q '"object_inertia": "shell: inertia from the convex hull: 8 boundary edges"' "$work/t/result.json" ||
  { echo "result.json lacks object_inertia"; exit 1; }
grep -Eq '"outcome": "[a-z_]+"' "$work/t/result.json" || { echo "no outcome"; exit 1; }
/usr/bin/python3 "$(dirname "$0")/../results/validate_results.py" "$work/t" || { echo "result does not match the schema"; exit 1; }
