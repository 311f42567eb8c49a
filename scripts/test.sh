#!/usr/bin/env bash
# Builds (installing what is missing, via setup.sh) and runs the whole test suite with CTest, then
# the ASan + UBSan subset of scripts/sanitize.sh ci (docs/testing.md; its own build directory,
# build-asan-ci/): the readers of untrusted input under the sanitizers, with zero reports allowed.
# GRASPSIM_SANITIZE_CI=0 skips that part (its cold build and run take about 10 minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
status=0
ctest --test-dir build --output-on-failure -j"$jobs" || status=$?
if [[ ${GRASPSIM_SANITIZE_CI:-1} != 0 ]]; then
  bash scripts/sanitize.sh ci || status=1
fi
exit $status
