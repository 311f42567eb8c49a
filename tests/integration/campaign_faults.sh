#!/usr/bin/env bash
# campaign_faults.sh BIN SCENARIO: one fault a long campaign must survive (docs/campaign-format.md,
# "Faults"), on a one- or two-trial ODE campaign without reports. Test-only hooks of the trial
# worker (grasp/campaign/trial_worker.h) make a chosen trial crash or hang.
#   lock      a second run on a directory in use refuses (exit 2) naming the first run
#   crash     a worker dying of SIGSEGV: retried once, then `crashed` with its signal; the other
#             trial still runs; --resume runs the crashed trial again (its retry succeeding); a
#             crash in a worker reused from an earlier trial runs again in a fresh one first
#   hang      a hung trial is stopped by the watchdog as `timeout` within its limit
#   diskfull  a full disk (a small tmpfs) stops the run cleanly; --resume completes once space is back
set -euo pipefail
bin=$1; scenario=$2
work=$(mktemp -d); mounted=""
cleanup() { [ -n "$mounted" ] && umount "$mounted" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "campaign_faults $scenario: $*"; exit 1; }
campaign() {  # campaign FILE CASES...
  local cases; cases=$(IFS=,; echo "${*:2}")
  echo "{\"name\": \"faults\", \"objects\": [\"block\"], \"supports\": [0], \"cases\": [$cases], \"engine\": \"ode\", \"reports\": false}" > "$1"
}
outcome_of() { grep "\"trial\":\"$2\"" "$1/results.jsonl" | grep -o '"outcome":"[a-z_]*"' | cut -d'"' -f4; }
lines() { [ -f "$1/results.jsonl" ] && wc -l < "$1/results.jsonl" || echo 0; }
c1=block_s0_c1_ode_seed1; c2=block_s0_c2_ode_seed1

lock() {
  campaign "$work/c.json" 1
  GRASPSIM_TEST_HANG_TRIAL=$c1 "$bin" run "$work/c.json" --out "$work/d" --jobs 1 --trial-timeout 60 --quiet > /dev/null 2>&1 &
  local first=$!
  for _ in $(seq 1 200); do [ -s "$work/d/.graspsim.lock" ] && break; sleep 0.05; done
  set +e; out=$("$bin" run "$work/c.json" --out "$work/d" --resume --quiet 2>&1); rc=$?; set -e
  kill -9 $first; wait $first 2>/dev/null || true
  [ $rc -eq 2 ] || fail "second run exit $rc, expected 2: $out"
  grep -q "in use by another graspsim run (pid $first on host .*, started 20" <<<"$out" || fail "message does not name run $first: $out"
  # The kernel released the killed run's lock: a run may take the directory now.
  "$bin" run "$work/c.json" --out "$work/d" --resume --quiet --trial-timeout 1 > /dev/null 2>&1 || true
  [ "$(lines "$work/d")" -eq 1 ] || fail "after the first run was killed, the directory stayed locked"
  echo "lock: second run refused naming pid $first; free again after SIGKILL"
}

crash() {
  campaign "$work/c.json" 1 2
  set +e; err=$(GRASPSIM_TEST_CRASH_TRIAL=$c1 "$bin" run "$work/c.json" --out "$work/d" --jobs 2 --quiet 2>&1 >/dev/null); set -e
  [ "$(lines "$work/d")" -eq 2 ] || fail "the campaign did not go on past the crash: $err"
  [ "$(outcome_of "$work/d" $c1)" = crashed ] || fail "crashed trial recorded as $(outcome_of "$work/d" $c1)"
  grep "\"trial\":\"$c1\"" "$work/d/results.jsonl" | grep -q 'crashed twice (killed by SIGSEGV' || fail "no signal in the result"
  grep -q "$c1: the trial's worker process was killed by SIGSEGV; retrying once" <<<"$err" || fail "no retry: $err"
  [ "$(outcome_of "$work/d" $c2)" != crashed ] || fail "the healthy trial crashed"
  # Resume runs the crashed trial again; its first attempt crashes, the retry gives the result.
  GRASPSIM_TEST_CRASH_TRIAL=$c1@1 "$bin" run "$work/c.json" --out "$work/d" --resume --quiet > /dev/null 2>&1
  [ "$(lines "$work/d")" -eq 2 ] || fail "resume left $(lines "$work/d") lines, expected 2"
  local o; o=$(outcome_of "$work/d" $c1)
  [ -n "$o" ] && [ "$o" != crashed ] || fail "resume did not re-run the crashed trial (outcome '$o')"
  # In a worker that ran a trial before (--jobs 1: c2 runs after c1 in the same process), the crash
  # is run again in a fresh process as the same attempt before the retry counts.
  set +e; err=$(GRASPSIM_TEST_CRASH_TRIAL=$c2@1 "$bin" run "$work/c.json" --out "$work/e" --jobs 1 --quiet 2>&1 >/dev/null); set -e
  grep -q "$c2: its worker process, reused from earlier trials, was killed by SIGSEGV; running the attempt again in a fresh process" <<<"$err" ||
    fail "no fresh re-run after a crash in a reused worker: $err"
  grep -q "$c2: the trial's worker process was killed by SIGSEGV; retrying once" <<<"$err" || fail "no retry after the fresh re-run: $err"
  o=$(outcome_of "$work/e" $c2)
  [ -n "$o" ] && [ "$o" != crashed ] || fail "the retry did not give a result (outcome '$o')"
  echo "crash: SIGSEGV retried once, recorded crashed, campaign went on; resume re-ran it; in a reused worker re-run fresh first: $o"
}

hang() {
  campaign "$work/c.json" 1
  local t0=$SECONDS
  GRASPSIM_TEST_HANG_TRIAL=$c1 "$bin" run "$work/c.json" --out "$work/d" --trial-timeout 3 --quiet > /dev/null 2>&1 || true
  local took=$((SECONDS - t0))
  [ "$(outcome_of "$work/d" $c1)" = timeout ] || fail "hung trial recorded as '$(outcome_of "$work/d" $c1)'"
  grep -q "watchdog after 3 s" "$work/d/results.jsonl" || fail "no watchdog detail"
  [ $took -le 15 ] || fail "the watchdog took $took s for a 3 s limit"
  echo "hang: timeout by the watchdog in $took s (limit 3 s)"
}

diskfull() {
  mkdir "$work/mnt"
  if ! mount -t tmpfs -o size=64m tmpfs "$work/mnt" 2>/dev/null; then
    echo "diskfull: SKIPPED (mounting a tmpfs is not permitted here: needs root or CAP_SYS_ADMIN)"; exit 0
  fi
  mounted="$work/mnt"
  campaign "$work/c.json" 1 2
  # Leave ~1 MB: less than one trial's recording.
  dd if=/dev/zero of="$work/mnt/filler" bs=1M count=63 status=none 2>/dev/null || true
  set +e; err=$("$bin" run "$work/c.json" --out "$work/mnt/d" --jobs 1 --quiet 2>&1 >/dev/null); rc=$?; set -e
  [ $rc -eq 1 ] || fail "a full disk gave exit $rc, expected 1: $err"
  grep -q "No space left on device" <<<"$err" || fail "the message does not say the disk is full: $err"
  grep -q "'$work/mnt/d/" <<<"$err" || fail "the message names no file: $err"
  grep -q "the campaign stopped" <<<"$err" || fail "the message does not say the run stopped: $err"
  grep -q "terminate" <<<"$err" && fail "std::terminate: $err"
  [ ! -e "$work/mnt/d/summary.json" ] || fail "a summary was written after the failure"
  [ "$(lines "$work/mnt/d")" -eq 0 ] || fail "a trial was recorded although its files could not be written"
  rm "$work/mnt/filler"
  "$bin" run "$work/c.json" --out "$work/mnt/d" --resume --quiet > /dev/null 2>&1 || true
  [ "$(lines "$work/mnt/d")" -eq 2 ] || fail "resume after freeing space gave $(lines "$work/mnt/d") results"
  [ -s "$work/mnt/d/summary.json" ] || fail "no summary after the resume"
  echo "diskfull: stopped with \"$(grep -o "cannot [^;]*" <<<"$err" | head -1)\"; resumed to 2 results"
}

$scenario
