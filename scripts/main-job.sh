#!/usr/bin/env bash
# The main job on the bundled defaults. Today: validate every shipped scene (the scene model,
# the SDH/LWA3, the table, camera and object database). Later issues extend it to the campaign.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin/graspsim
status=0
for scene in assets/scenes/*.xml; do
  "$bin" validate "$scene" || status=1
done
exit $status
