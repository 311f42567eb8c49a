#!/usr/bin/env bash
# A tiny parameter search run through, and the same search with its last evaluation removed and
# resumed: search.jsonl must come out identical (timing-free), and search.md / best.json written.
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
# Simulate a crash during the last evaluation: drop its line and its trial result, tear the log.
cp -r "$work/a" "$work/b"
head -n 3 "$work/a/search.jsonl" > "$work/b/search.jsonl"
printf '{"evaluation": "e00' >> "$work/b/search.jsonl"
: > "$work/b/evals/e003/results.jsonl"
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
echo "search_resume: 4 evaluations, resumed after a torn line identically"
