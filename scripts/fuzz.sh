#!/usr/bin/env bash
# Fuzzes graspsim's readers of untrusted input with libFuzzer (docs/testing.md, "Fuzzing"):
#   scripts/fuzz.sh [TARGET|all|list] [SECONDS]      (defaults: all, 60 s per target)
# Targets (tests/fuzz/fuzz_*.cc): scene_xml mesh_import mesh_checks campaign contacts recording
# viewer_request. Configures and builds build-fuzz/ with clang, ASan + UBSan and libFuzzer
# (GRASPSIM_FUZZ; no physics engine is needed), seeds build-fuzz/corpus/TARGET from the tests' and
# assets' files (the manifest build-fuzz/tests/fuzz/TARGET.seeds), then runs each target in turn,
# one process at a time under nice -n 19, for SECONDS. The corpus grows across runs. A crash, leak,
# timeout or sanitizer report stops that target and is kept in build-fuzz/findings/TARGET/; once
# fixed, copy it to tests/fuzz/regression/TARGET/, where the test fuzz.TARGET replays it.
# Executions per target are printed at the end (and in build-fuzz/logs/TARGET.log).
# GRASPSIM_FUZZ_NO_BUILD=1 runs the targets build-fuzz/ already has, without configuring or building.
set -euo pipefail
cd "$(dirname "$0")/.."
ALL=(scene_xml mesh_import mesh_checks campaign contacts recording viewer_request)
what=${1:-all}
seconds=${2:-60}
if [[ $what == list ]]; then printf '%s\n' "${ALL[@]}"; exit 0; fi
if [[ $what == all ]]; then targets=("${ALL[@]}"); else targets=("$what"); fi
B=build-fuzz
# Inputs go to files (most readers take a path): in memory where the machine has /dev/shm.
[[ -d /dev/shm && -w /dev/shm ]] && export TMPDIR=/dev/shm

if [[ ${GRASPSIM_FUZZ_NO_BUILD:-0} != 1 ]]; then  # 1: run what build-fuzz/ has (a build runs elsewhere)
  CC=clang CXX=clang++ cmake -S . -B $B -DCMAKE_BUILD_TYPE=Release -DGRASPSIM_FUZZ=ON \
    -DGRASPSIM_WITH_BULLET=OFF -DGRASPSIM_WITH_ODE=OFF -DGRASPSIM_WITH_MUJOCO=OFF >/dev/null
  nice cmake --build $B -j"$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}")
fi

# A seed file whose extension is one of the manifest's choices gets the choice's index as its
# first byte (as corpus_main.cc does); files under raw: directories are copied as they are.
seed_corpus() {
  python3 - "$1" "$2" <<'PY'
import hashlib, os, sys
manifest, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
choices = []
for line in open(manifest):
    kind, _, rest = line.rstrip("\n").partition(": ")
    if kind == "choices:" or line.startswith("choices:"):
        choices = line.split()[1:]
        continue
    paths = [rest] if os.path.isfile(rest) else [os.path.join(d, f) for d, _, fs in os.walk(rest) for f in fs]
    for p in paths:
        data = open(p, "rb").read()
        ext = os.path.splitext(p)[1]
        if kind == "seed" and ext in choices:
            data = bytes([choices.index(ext)]) + data
        open(os.path.join(out, hashlib.sha1(data).hexdigest()), "wb").write(data)
PY
}

summary=()
for t in "${targets[@]}"; do
  corpus=$B/corpus/$t findings=$B/findings/$t log=$B/logs/$t.log
  mkdir -p "$corpus" "$findings" "$(dirname "$log")"
  seed_corpus "$B/tests/fuzz/$t.seeds" "$corpus"
  timeout=10; [[ $t == mesh_import ]] && timeout=30  # one helper process per input, its own limits 10 s
  status=ok
  nice -n 19 "$B/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=$timeout -print_final_stats=1 \
    -artifact_prefix="$findings/" "$corpus" >"$log" 2>&1 || status="FINDING (see $findings, $log)"
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  summary+=("$t: $execs executions in ${seconds} s, $status")
done
printf '%s\n' "${summary[@]}"
