#!/usr/bin/env bash
# Builds graspsim with sanitizers in a build directory of its own and runs tests under them
# (docs/testing.md, "Sanitizers and fuzzing"):
#   scripts/sanitize.sh asan [CTEST_REGEX]   ASan + UBSan (build-asan/): everything, then CTest
#                                            (all tests, or those matching CTEST_REGEX)
#   scripts/sanitize.sh tsan [CTEST_REGEX]   TSan (build-tsan/): the threaded parts, campaign
#                                            workers (graspsim run --jobs 2) and the viewer server
#                                            (without a regex also sanitizers/campaign_and_viewer.sh)
#   scripts/sanitize.sh ci                   ASan + UBSan on the subset scripts/test.sh runs in CI
#                                            (build-asan-ci/, no physics engine; see below)
# Every sanitizer report goes to a file under BUILD/sanitizer-reports/ (besides ending the program
# that made it: no recovery); the script prints them and fails when there is any, even when the
# test that ran the program passed (a CLI test expecting exit 1, say).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-asan}
regex=${2:-}
here=$PWD
supp=$here/scripts/sanitizers

case $mode in
  asan) B=build-asan; flags=(-DGRASPSIM_SANITIZE=address,undefined) ;;
  ci) B=build-asan-ci; flags=(-DGRASPSIM_SANITIZE=address,undefined -DGRASPSIM_SANITIZE_OPT=0 -DGRASPSIM_WITH_BULLET=OFF -DGRASPSIM_WITH_ODE=OFF -DGRASPSIM_WITH_MUJOCO=OFF) ;;
  tsan) B=build-tsan; flags=(-DGRASPSIM_SANITIZE=thread) ;;
  *) echo "usage: $0 asan|tsan|ci [CTEST_REGEX]" >&2; exit 2 ;;
esac
reports=$here/$B/sanitizer-reports
rm -rf "$reports" && mkdir -p "$reports"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:log_path=$reports/asan"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$reports/ubsan:suppressions=$supp/ubsan.supp"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:log_path=$reports/tsan:suppressions=$supp/tsan.supp"
jobs=$(nproc 2>/dev/null || echo 2)

cmake -S . -B $B -DCMAKE_BUILD_TYPE=Release "${flags[@]}" >/dev/null
start=$(date +%s)
status=0
case $mode in
  asan)
    nice cmake --build $B -j"$jobs"
    ctest --test-dir $B --output-on-failure -j"$jobs" ${regex:+-R "$regex"} || status=1 ;;
  tsan)
    nice cmake --build $B -j"$jobs" --target graspsim graspsim_mesh_import test_viewer
    ctest --test-dir $B --output-on-failure -j"$jobs" \
      -R "${regex:-^cli\.campaign_resume|^(HostileClientsTest|FrontTest|ViewerServer|ViewerServerTest|ViewerServerCampaign)\.}" || status=1
    # A campaign with --jobs 2 and the live viewer under requests, then `serve` under more.
    [[ -n $regex ]] || nice -n 19 scripts/sanitizers/campaign_and_viewer.sh "$B/bin/graspsim" "$here/$B/threads-under-load" || status=1 ;;
  ci)
    # The readers of untrusted input, which need only core: test_core_io (scenes, meshes through
    # the helper process, config files, durable writes, the child process runner) and the fuzz
    # targets over their seeds and past findings (scene, mesh import and its checks, recording,
    # contacts file, the viewer's request head and policy). Measured cold time: docs/testing.md.
    targets=(test_core_io fuzz_scene_xml fuzz_mesh_import fuzz_mesh_checks fuzz_recording fuzz_contacts fuzz_viewer_request)
    nice cmake --build $B -j"$jobs" --target "${targets[@]}"
    # fuzz.campaign needs the grasp library (the engines): it runs in the asan mode, not here.
    ctest --test-dir $B --output-on-failure -j"$jobs" -R "${regex:-^fuzz\.}" -E '^fuzz\.campaign$' || status=1
    "$B/tests/core/test_core_io" --gtest_brief=1 || status=1 ;;
esac
shopt -s nullglob
found=("$reports"/*)
for f in "${found[@]}"; do echo "=== $f"; cat "$f"; done
echo "sanitize.sh $mode: ${#found[@]} sanitizer report(s); build and tests took $(( $(date +%s) - start )) s"
[[ ${#found[@]} -eq 0 && $status -eq 0 ]]
