#!/usr/bin/env bash
# The main job on the bundled defaults: validate every shipped scene, then run the seed's
# experiment (10 objects x 3 support modes x 2 control cases) on both cores, into out/campaign.
# Re-running it resumes where an interrupted run stopped (finished trials are kept); pass --fresh
# to start over. GRASPSIM_ENGINE=bullet|ode picks the engine.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin/graspsim
for scene in assets/scenes/*.xml; do
  "$bin" validate "$scene" > /dev/null || { echo "main-job: $scene does not validate" >&2; exit 2; }
done
echo "main-job: all $(ls assets/scenes/*.xml | wc -l) shipped scenes validate"
engine=${GRASPSIM_ENGINE:-}
out=out/campaign${engine:+-$engine}
[ "${1:-}" = "--fresh" ] && rm -rf "$out"
"$bin" run assets/campaigns/default.json --out "$out" ${engine:+--engine "$engine"} --resume || {
  code=$?
  [ $code -eq 2 ] && echo "main-job: could not resume $out (see above); bash scripts/main-job.sh --fresh starts over" >&2
  exit $code
}
echo "main-job: open $out/index.html for the gallery; $out/summary.md has the numbers"
