#!/usr/bin/env bash
# Builds (installing what is missing, via setup.sh) and runs the whole test suite with CTest, then
# the ASan + UBSan subset of scripts/sanitize.sh ci (docs/testing.md; its own build directory,
# build-asan-ci/). GRASPSIM_SKIP_SANITIZE=1 skips the sanitized subset.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
status=0
ctest --test-dir build --output-on-failure -j"$jobs" || status=$?
if [[ ${GRASPSIM_SKIP_SANITIZE:-0} != 1 ]]; then
  bash scripts/sanitize.sh ci || status=1
fi
exit $status
