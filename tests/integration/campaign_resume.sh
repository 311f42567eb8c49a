#!/usr/bin/env bash
# A small campaign three ways: --jobs 1, --jobs 2, and killed after its first result then resumed.
# All three must give the same result per trial id (wall-clock fields aside): nothing lost, nothing
# duplicated, no dependence on the number of workers.
set -euo pipefail
bin=$1; engine=$2; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cat > "$work/c.json" <<JSON
{"name": "resume-test", "objects": ["block", "ball"], "supports": [0], "cases": [1, 2], "engine": "$engine",
 "reports": false}
JSON
canon() {  # trial id -> result line without timings, sorted
  sed -E 's/"phase_seconds":\{[^}]*\},?//; s/"wall_seconds":[^,}]*//' "$1/results.jsonl" | sort
}
"$bin" run "$work/c.json" --out "$work/j1" --jobs 1 --quiet > /dev/null || true
"$bin" run "$work/c.json" --out "$work/j2" --jobs 2 --quiet > /dev/null || true
[ "$(wc -l < "$work/j1/results.jsonl")" -eq 4 ] || { echo "expected 4 results with --jobs 1"; exit 1; }
diff <(canon "$work/j1") <(canon "$work/j2") || { echo "--jobs 1 and --jobs 2 differ"; exit 1; }
# Kill the run as soon as one result is on disk, then resume.
"$bin" run "$work/c.json" --out "$work/k" --jobs 1 --quiet > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -s "$work/k/results.jsonl" ] && break
  sleep 0.1
done
kill -9 $pid 2>/dev/null || true
wait $pid 2>/dev/null || true
before=$(wc -l < "$work/k/results.jsonl")
[ "$before" -ge 1 ] && [ "$before" -lt 4 ] || { echo "kill came too late or too early ($before results)"; exit 1; }
if "$bin" run "$work/c.json" --out "$work/k" --jobs 2 --quiet > /dev/null 2>&1; then
  echo "re-running into a campaign directory without --resume must be refused"; exit 1
fi
"$bin" run "$work/c.json" --out "$work/k" --jobs 2 --resume --quiet > /dev/null || true
[ "$(wc -l < "$work/k/results.jsonl")" -eq 4 ] || { echo "resume did not give exactly 4 results"; exit 1; }
diff <(canon "$work/j1") <(canon "$work/k") || { echo "killed + resumed differs from an uninterrupted run"; exit 1; }
# The blind heights were computed once, by the campaign, and recorded for its workers.
/usr/bin/python3 -c "import json,sys; h=json.load(open(sys.argv[1]))['database_heights']['paper']; sys.exit(0 if 0 < h['zmin'] < h['zmax'] else 1)" \
  "$work/j1/manifest.json" || { echo "manifest.json lacks the paper set's database_heights"; exit 1; }
grep -q "successes" "$work/k/summary.md" && [ -f "$work/k/index.html" ] || { echo "summary or gallery missing"; exit 1; }
/usr/bin/python3 "$(dirname "$0")/../results/validate_results.py" "$work/j1" "$work/k" || { echo "results do not match the schema"; exit 1; }
echo "campaign_resume: jobs 1 == jobs 2 == killed after $before and resumed (4 trials, $engine)"
