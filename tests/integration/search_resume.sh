#!/usr/bin/env bash
# A tiny parameter search run through (two evaluations at a time with --jobs 2), the same search one
# evaluation at a time (--jobs 1), and the first with its last batch cut short by a simulated crash
# and resumed: search.jsonl must come out identical every time (timing-free), later evaluations
# must reuse the approaches their worker planned, and search.md / best.json be written.
set -euo pipefail
bin=$1; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cat > "$work/s.yaml" <<YAML
name: resume-test
campaign: {objects: [block], supports: [0], engine: ode, trial: {hold_time: 0.3}}
random_starts: 0
iterations: 1
YAML
"$bin" search "$work/s.yaml" --out "$work/a" --jobs 2 --quiet > "$work/a.out"
[ "$(wc -l < "$work/a/search.jsonl")" -eq 4 ] || { echo "expected 4 evaluations"; exit 1; }
grep -q "best" "$work/a.out" && [ -s "$work/a/search.md" ] && [ -s "$work/a/best.json" ] || { echo "outputs missing"; exit 1; }
if "$bin" search "$work/s.yaml" --out "$work/a" --quiet > /dev/null 2>&1; then
  echo "searching into a search directory without --resume must be refused"; exit 1
fi
"$bin" search "$work/s.yaml" --out "$work/one" --jobs 1 --quiet > /dev/null
diff "$work/a/search.jsonl" "$work/one/search.jsonl" || { echo "two evaluations at a time differ from one at a time"; exit 1; }
# The evaluations' workers are kept from one evaluation to the next and remember the approaches
# they planned: the block is perceived and planned once per worker (2 workers: at least 2 of the
# 4 trials share; 1 worker: 3 of 4).
shared() { cat "$1"/evals/e*/results.jsonl | /usr/bin/python3 -c 'import json,sys; print(sum(json.loads(l)["phase_seconds"]["perceive"] == 0 for l in sys.stdin))'; }
[ "$(shared "$work/a")" -ge 2 ] || { echo "--jobs 2: later evaluations planned again ($(shared "$work/a") of 4 shared)"; exit 1; }
[ "$(shared "$work/one")" -eq 3 ] || { echo "--jobs 1: later evaluations planned again ($(shared "$work/one") of 4 shared)"; exit 1; }
# Simulate a crash while the last batch (e002 and e003, run side by side) was in flight: e003 had
# finished its campaign but was not logged yet (e002 comes first), e002 had no trial result yet,
# and the log was torn.
cp -r "$work/a" "$work/b"
head -n 2 "$work/a/search.jsonl" > "$work/b/search.jsonl"
printf '{"evaluation": "e00' >> "$work/b/search.jsonl"
: > "$work/b/evals/e002/results.jsonl"
"$bin" search "$work/s.yaml" --out "$work/b" --jobs 1 --resume --quiet > /dev/null
diff "$work/a/search.jsonl" "$work/b/search.jsonl" || { echo "resumed search differs"; exit 1; }
cat > "$work/other.yaml" <<YAML
name: resume-test
campaign: {objects: [block], supports: [0], engine: ode, trial: {hold_time: 0.3}}
random_starts: 0
iterations: 2
YAML
if "$bin" search "$work/other.yaml" --out "$work/b" --resume --quiet > /dev/null 2>&1; then
  echo "resuming a different search must be refused"; exit 1
fi
/usr/bin/python3 "$(dirname "$0")/../results/validate_results.py" "$work/a" || { echo "results do not match the schema"; exit 1; }
echo "search_resume: 4 evaluations, the same one at a time, resumed after a torn line identically"
