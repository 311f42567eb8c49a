#!/usr/bin/env bash
# Builds (installing what is missing, via setup.sh) and runs the whole test suite with CTest, then
# the ASan + UBSan subset of scripts/sanitize.sh ci (docs/testing.md; its own build directory,
# build-asan-ci/) when GRASPSIM_SANITIZE_CI=1. It is off by default: its cold ASan build (the CGAL
# mesh-repair file of the import helper among it) took over 20 minutes on 2 busy cores, which with
# the rest does not fit CI's 45 minutes; docs/testing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
status=0
ctest --test-dir build --output-on-failure -j"$jobs" || status=$?
if [[ ${GRASPSIM_SANITIZE_CI:-0} == 1 ]]; then
  bash scripts/sanitize.sh ci || status=1
fi
exit $status
