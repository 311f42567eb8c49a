#!/usr/bin/env bash
# graspsim replay end to end (docs/hardware-interfaces.md): a case-2 trial of the block, replayed
# into its own controller, reproduces every recorded command (exit 0); a changed parameter is a
# mismatch (exit 1); a directory without a recording or a parameter that does not exist is bad
# input (exit 2).
set -euo pipefail
bin=$1; engine=$2; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
"$bin" trial --object block --case 2 --engine "$engine" --no-report --out "$work/t" > /dev/null
expect() {  # expect CODE REGEX ARGS...: graspsim ARGS exits CODE and prints REGEX
  local code=$1 regex=$2 rc=0; shift 2
  "$bin" "$@" > "$work/out.txt" 2>&1 || rc=$?
  tail -n 3 "$work/out.txt"
  [ "$rc" -eq "$code" ] || { echo "graspsim $*: exit $rc, expected $code"; exit 1; }
  grep -Eq -- "$regex" "$work/out.txt" || { echo "graspsim $*: output lacks /$regex/"; exit 1; }
}
expect 0 "max deviation 0 .* 0 of [0-9]+ updates beyond .*reproduces the recorded commands" replay "$work/t"
expect 1 "MISMATCH" replay "$work/t" --set closing_speed=0.6
expect 1 "MISMATCH" replay "$work/t" --set step_size=0.03
mkdir "$work/no_recording" && cp "$work/t/result.json" "$work/t/scene.xml" "$work/no_recording/"
expect 2 "recording.gsrec.*not found" replay "$work/no_recording"
expect 2 "unknown control parameter 'closing_sped'" replay "$work/t" --set closing_sped=1
