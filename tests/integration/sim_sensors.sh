#!/usr/bin/env bash
# sim_sensors.sh GRASPSIM: `graspsim sim` on the bundled sensor bench records every sensor at its
# rate: over 0.5 s, readings at t = 0, 1/R, ... 0.5 s, i.e. 0.5 R + 1 per sensor (range and
# switches 100 Hz: 51, line scanner 30 Hz: 16, 3D scanner 10 Hz: 6), and scene.xml for serve.
set -eu
graspsim=$1
here=$(cd "$(dirname "$0")" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$graspsim" sim "$here/../../assets/scenes/sensor_bench.xml" --engine ode --duration 0.5 --out "$out"
test -s "$out/recording.gsrec"
test -s "$out/scene.xml"
python3 - "$out/summary.json" <<'PY'
import json, sys
got = json.load(open(sys.argv[1]))["sensor_samples"]
want = {"palm_range": 51, "palm_line": 16, "overhead_scan": 6, "f1_tip": 51, "f2_tip": 51, "thumb_tip": 51}
if got != want:
    sys.exit(f"sensor samples {got}, expected {want}")
print("sensor samples as expected:", got)
PY
