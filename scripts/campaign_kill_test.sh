#!/usr/bin/env bash
# campaign_kill_test.sh [--seed N] [--jobs N] [--keep DIR [--reuse-reference]] BIN KILLS [short|quick|CAMPAIGN_FILE]
#
# Runs a campaign once uninterrupted (the reference), then again in a second directory that is
# SIGKILLed KILLS times and resumed with --resume after each kill, and resumed to its end. The
# kill moments are drawn (seeded: --seed, default 1) uniformly over the reference's time line,
# sorted. Moment u, at which the reference had written k result lines (the last one at t_k),
# becomes: once the resumed run has k result lines, u - t_k seconds more. So the kills are spread
# from the start (planning the campaign) to its last trial whatever the machine's load, and the
# killed directory does not finish before its last kill. The reference's time line is its trials'
# wall times replayed over the jobs in plan order, as the campaign hands them out. --keep keeps
# the work directory; --reuse-reference then takes the reference an earlier run left in it.
# `short` is a two-trial campaign for ctest; `quick` is assets/campaigns/quick.yaml.
#
# The killed run must end with the reference's results: results.jsonl equal byte for byte once
# the only fields that differ between identical runs are removed, `wall_seconds` and
# `phase_seconds` (wall-clock times; docs/results-format.md), and, with more than one job, once
# its lines are sorted (workers finish in an order of their own); no trial twice, no torn line;
# every recording, scene.xml and camera.png identical byte for byte, and plan.json too once the
# planner's wall-clock figures (`seconds`, `verified_per_second`) are taken out. Prints where each
# kill landed: the results on disk and, per trial in flight, the phase its folder shows.
set -euo pipefail
seed=1; jobs=2; keep=; reuse=0
while [[ ${1:-} == --* ]]; do
  case $1 in
    --seed) seed=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --keep) keep=$2; shift ;;
    --reuse-reference) reuse=1 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[[ $# -ge 2 ]] || { sed -n 2,2p "$0" >&2; exit 2; }
bin=$1; kills=$2; which=${3:-quick}
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
if [[ -n $keep ]]; then
  work=$keep; mkdir -p "$work"; rm -rf "$work/k"
  [[ $reuse -eq 1 && -s $work/ref/summary.json ]] || { reuse=0; rm -rf "$work/ref"; }
fi
[[ -n $keep ]] || trap 'rm -rf "$work"' EXIT
case $which in
  short) campaign=$work/short.json
         echo '{"name": "kill-test", "objects": ["block"], "supports": [0], "cases": [1, 2], "engine": "ode", "reports": false}' > "$campaign" ;;
  quick) campaign=$here/assets/campaigns/quick.yaml ;;
  *) campaign=$which ;;
esac

now() { date +%s.%N; }
results_in() { [[ -f $1/results.jsonl ]] && wc -l < "$1/results.jsonl" || echo 0; }
run_campaign() {  # DIR [--resume]: one run in the background; its pid in $pid
  "$bin" run "$campaign" --out "$1" --jobs "$jobs" --quiet "${@:2}" > /dev/null 2>> "$work/log" &
  pid=$!
}

# The phase a trial folder shows: each phase leaves its file (grasp/trial/trial.cc).
trial_phase() {
  local d=$1
  if [[ -f $d/report.png ]]; then echo "handing-over"
  elif [[ -f $d/result.json ]]; then echo "report"
  elif [[ -f $d/recording.gsrec ]]; then echo "dynamics"
  elif [[ -f $d/plan.json ]]; then echo "place"
  elif [[ -f $d/camera.png ]]; then echo "plan"
  elif [[ -f $d/scene.xml ]]; then echo "perceive"
  else echo "setup"; fi
}

# Where a run killed in DIR stopped: the campaign's own phase, or its trials in flight (folders
# made by this run, marked by the file MARK, whose result line is not in results.jsonl).
kill_landing() {
  local dir=$1 mark=$2 flight=() d id
  if [[ ! $dir/manifest.json -nt $mark ]]; then echo "campaign-start"; return; fi
  for d in "$dir"/trials/*/; do
    [[ -d $d && $d -nt $mark ]] || continue
    id=$(basename "$d")
    grep -q "\"trial\":\"$id\"" "$dir/results.jsonl" 2>/dev/null && continue
    flight+=("$id:$(trial_phase "$d")")
  done
  if [[ ${#flight[@]} -gt 0 ]]; then (IFS=,; echo "${flight[*]}")
  elif [[ $(results_in "$dir") -eq $planned ]]; then echo "summary"
  else echo "between-trials"; fi
}

# The reference's time line: when each of its result lines came [s], from its trials' wall times
# handed to `jobs` workers in plan order, each to the first one free.
ref_timeline() {
  jq -r --argjson wall "$(jq -s 'map({(.trial): .wall_seconds}) | add' "$1/results.jsonl")" '.trials[].id | $wall[.]' \
      "$1/manifest.json" |
    awk -v j="$jobs" '{ w = 0; for (i = 1; i < j; ++i) if (free[i] + 0 < free[w] + 0) w = i; free[w] += $1; print free[w] }' |
    sort -g
}

# "k e" for moment U: the reference had k result lines then, the last e seconds before.
kill_target() {
  printf '%s\n' "${ref_done[@]}" | awk -v u="$1" '$1 <= u { k++; last = $1 } END { printf "%d %.2f\n", k, u - last }'
}

# COUNT sorted moments [s], uniform over the reference time line (0, T): kill_moments T SEED COUNT.
kill_moments() {
  awk -v t="$1" -v s="$2" -v n="$3" 'BEGIN { srand(s); for (i = 0; i < n; ++i) printf "%.2f\n", rand() * t }' | sort -g
}

# Both runs write into the same path ($work/k; the reference is moved to $work/ref once done):
# recordings name their scene file by its absolute path.
ref_wall="reused"
if [[ $reuse -eq 0 ]]; then
  t0=$(now)
  "$bin" run "$campaign" --out "$work/k" --jobs "$jobs" --quiet > /dev/null 2>> "$work/log" || true
  mv "$work/k" "$work/ref"
  ref_wall=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f s", b - a }')
fi
planned=$(jq '.trials | length' "$work/ref/manifest.json")
mapfile -t ref_done < <(ref_timeline "$work/ref")
ref_seconds=${ref_done[-1]}

# Comparison with the reference.
canon() {
  sed -E 's/"phase_seconds":\{[^}]*\},//; s/,"wall_seconds":[^,}]*//' "$1/results.jsonl" | { [[ $jobs -gt 1 ]] && sort || cat; }
}
# plan.json less the planner's wall-clock figures (`seconds`, `verified_per_second`).
same_file() {
  case $1 in
    *plan.json) cmp -s <(jq -c 'del(.seconds, .verified_per_second)' "$1") <(jq -c 'del(.seconds, .verified_per_second)' "$2") ;;
    *) cmp -s "$1" "$2" ;;
  esac
}
# DIR, a killed and resumed directory that ran to its end, against the reference ($n, $files).
compare_with_reference() {
  local d=$1
  n=$(results_in "$d")
  [[ $n -eq $(results_in "$work/ref") && $n -eq $planned ]] ||
    { echo "killed+resumed: $n results, uninterrupted: $(results_in "$work/ref"), planned: $planned"; exit 1; }
  if ! diff <(canon "$work/ref") <(canon "$d") > "$work/diff"; then
    echo "killed + resumed differs from the uninterrupted run:"; head -c 3000 "$work/diff"; exit 1
  fi
  dups=$(grep -o '"trial":"[^"]*"' "$d/results.jsonl" | sort | uniq -d)
  [[ -z $dups ]] || { echo "trials with more than one result line: $dups"; exit 1; }
  files=0
  for f in "$work"/ref/recordings/*.gsrec "$work"/ref/trials/*/{plan.json,scene.xml,camera.png}; do
    [[ -f $f ]] || continue
    same_file "$f" "$d/${f#"$work"/ref/}" || { echo "differs from the uninterrupted run: ${f#"$work"/ref/}"; exit 1; }
    files=$((files + 1))
  done
  [[ -s $d/summary.json ]] || { echo "no summary.json after the last resume"; exit 1; }
}

killed=0; dir_kills=0; runs=0; restarts=0; landed=()
t1=$(now)
mapfile -t moments < <(kill_moments "$ref_seconds" "$seed" "$kills")
i=0
while [[ $killed -lt $kills ]]; do
  u=${moments[i]}
  read -r k e < <(kill_target "$u")
  resume=(); [[ -d $work/k ]] && resume=(--resume)
  touch "$work/mark"; sleep 0.01
  run_campaign "$work/k" "${resume[@]}"; runs=$((runs + 1))
  while [[ $(results_in "$work/k") -lt $k ]] && kill -0 "$pid" 2> /dev/null; do sleep 0.2; done
  sleep "$e"
  if kill -9 "$pid" 2>/dev/null; then
    wait "$pid" 2>/dev/null || true
    killed=$((killed + 1)); dir_kills=$((dir_kills + 1)); i=$((i + 1))
    landed+=("u=${u}s (${k} results + ${e}s) results=$(results_in "$work/k") $(kill_landing "$work/k" "$work/mark")")
    echo "kill $killed: ${landed[-1]}"
  else
    wait "$pid" 2>/dev/null || true
    # It finished before its kill: the directory starts over with new moments for the kills
    # still to come, so every kill lands in a live run.
    compare_with_reference "$work/k"; echo "finished before kill $((killed + 1)): its $dir_kills kills compared, identical; started over"
    restarts=$((restarts + 1)); dir_kills=0; rm -rf "$work/k"; landed+=("(finished before its kill: started over)")
    mapfile -t moments < <(kill_moments "$ref_seconds" "$((seed + restarts))" "$((kills - killed))")
    i=0
  fi
done
run_campaign "$work/k" --resume; runs=$((runs + 1)); wait "$pid" || true
kill_seconds=$(awk -v a="$t1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')

compare_with_reference "$work/k"

echo "campaign_kill_test (seed $seed, --jobs $jobs): $killed SIGKILLs survived over $runs runs" \
     "($restarts started over after finishing before their kill; the final directory took $dir_kills); $n results identical to the uninterrupted run" \
     "(wall_seconds, phase_seconds aside), $files recordings/plans/scenes/camera images identical byte for byte"
echo "uninterrupted run: ${ref_wall} (its trials' wall times over $jobs jobs: ${ref_seconds} s); killed and resumed runs ${kill_seconds} s in all"
echo "kills (moment on the reference time line, as results + seconds, results on disk, trials in flight:phase):"
printf '  %s\n' "${landed[@]}"
