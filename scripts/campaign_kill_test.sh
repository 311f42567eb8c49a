#!/usr/bin/env bash
# campaign_kill_test.sh BIN KILLS [short|quick|CAMPAIGN_FILE] [MAX_DELAY]
# Runs a campaign once uninterrupted, then again SIGKILLed KILLS times at random moments (each
# after 0.2..MAX_DELAY s, default 8 s; a run that ends first does not count as a kill), resumed
# after each kill, and resumed to its end; the two results.jsonl must hold the same results trial
# for trial (wall_seconds and phase_seconds aside). `short` is a two-trial campaign for ctest;
# `quick` is assets/campaigns/quick.yaml. Prints the kills survived and where they landed.
set -euo pipefail
bin=$1; kills=$2; which=${3:-quick}; max_delay=${4:-8}
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
case $which in
  short) campaign=$work/short.json
         echo '{"name": "kill-test", "objects": ["block"], "supports": [0], "cases": [1, 2], "engine": "ode", "reports": false}' > "$campaign" ;;
  quick) campaign=$here/assets/campaigns/quick.yaml ;;
  *) campaign=$which ;;
esac
canon() { sed -E 's/"phase_seconds":\{[^}]*\},?//; s/"wall_seconds":[^,}]*//' "$1/results.jsonl" | sort; }
"$bin" run "$campaign" --out "$work/ref" --jobs 2 --quiet > /dev/null 2>&1 || true
planned=$(grep -c '"id"' "$work/ref/manifest.json" || true)
killed=0; runs=0; at=()
while [ $killed -lt "$kills" ]; do
  resume=(); [ -d "$work/k" ] && resume=(--resume)
  "$bin" run "$campaign" --out "$work/k" --jobs 2 --quiet "${resume[@]}" > /dev/null 2>>"$work/log" &
  pid=$!; runs=$((runs + 1))
  delay=$(awk -v m="$max_delay" -v s=$RANDOM 'BEGIN { srand(s); printf "%.2f", 0.2 + rand() * (m - 0.2) }')
  sleep "$delay"
  if kill -9 $pid 2>/dev/null; then
    killed=$((killed + 1))
    at+=("${delay}s/$( [ -f "$work/k/results.jsonl" ] && wc -l < "$work/k/results.jsonl" || echo 0)")
  fi
  wait $pid 2>/dev/null || true
  # A campaign that finished before its kill starts over, so every kill lands in a live run.
  if [ -s "$work/k/summary.json" ] && [ "$killed" -lt "$kills" ]; then rm -rf "$work/k"; fi
done
"$bin" run "$campaign" --out "$work/k" --jobs 2 --resume --quiet > /dev/null 2>>"$work/log" || true
n=$(wc -l < "$work/k/results.jsonl")
[ "$n" -eq "$(wc -l < "$work/ref/results.jsonl")" ] || { echo "killed+resumed: $n results, uninterrupted: $(wc -l < "$work/ref/results.jsonl")"; exit 1; }
if ! diff <(canon "$work/ref") <(canon "$work/k") > "$work/diff"; then
  echo "killed + resumed differs from the uninterrupted run:"; head -c 3000 "$work/diff"; exit 1
fi
dups=$(grep -o '"trial":"[^"]*"' "$work/k/results.jsonl" | sort | uniq -d)
[ -z "$dups" ] || { echo "trials with more than one result line: $dups"; exit 1; }
echo "campaign_kill_test: $killed SIGKILLs survived over $runs runs; $n results identical to the uninterrupted run"
echo "kills (after s / results on disk): ${at[*]}"
