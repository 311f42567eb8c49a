#!/usr/bin/env bash
# campaign_and_viewer.sh BIN WORK [OBJECT]: the threads of graspsim under load, for a TSan build
# (scripts/sanitize.sh tsan): a campaign of 4 trials of OBJECT (default block) on ODE with
# --jobs 2 and --serve, while a client keeps asking the live viewer for the campaign, its trials,
# scenes, frames, tactile images and the live stream; then `graspsim serve` over the finished
# directory under the same requests, several at once. The trial workers and the mesh import
# helper are the ones beside BIN. Fails when a run fails; the sanitizer's reports are counted by
# the caller (TSAN_OPTIONS log_path).
set -euo pipefail
bin=$1; work=$2; object=${3:-block}
rm -rf "$work" && mkdir -p "$work"
echo "{\"name\": \"tsan\", \"objects\": [\"$object\"], \"supports\": [0], \"cases\": [1, 2], \"seeds\": [1, 2],
       \"engine\": \"ode\", \"reports\": true}" > "$work/campaign.json"

# The viewer's address from the line it prints to stderr ("viewer: http://127.0.0.1:PORT").
viewer_url() {
  for _ in $(seq 600); do
    url=$(grep -o 'http://127.0.0.1:[0-9]*' "$1" 2>/dev/null | head -1 || true)
    [[ -n $url ]] && { echo "$url"; return; }
    sleep 0.2
  done
  echo "no viewer address in $1" >&2; return 1
}

get() { curl -s -o /dev/null --max-time 90 -w '%{http_code} ' "$1" || echo "--- "; }

# One round of requests: what a browser with the viewer open asks for.
request_round() {
  local url=$1 id
  get "$url/api/campaign"; get "$url/api/trials"; get "$url/"
  for id in $(curl -s --max-time 90 "$url/api/trials" | grep -o '"id":"[^"]*"' | cut -d'"' -f4); do
    get "$url/api/trials/$id"; get "$url/api/trials/$id/scene"
    get "$url/api/trials/$id/frames?stride=50"; get "$url/api/trials/$id/tactile/0.png?t=3"
    get "$url/api/trials/$id/camera.png"
  done
  curl -s -o /dev/null --max-time 2 "$url/api/live" || true  # the stream, for 2 s
  echo
}

# Requests, N at once, until the file STOP exists.
load_until() {
  local url=$1 stop=$2 n=$3 rounds=0
  while [[ ! -e $stop ]]; do
    for _ in $(seq "$n"); do request_round "$url" >> "$work/requests.log" & done
    wait; rounds=$((rounds + 1))
  done
  echo "$rounds rounds of $n clients" >> "$work/requests.log"
}

"$bin" run "$work/campaign.json" --out "$work/c" --jobs 2 --serve --port 0 > "$work/run.out" 2> "$work/run.err" &
run=$!
url=$(viewer_url "$work/run.err")
load_until "$url" "$work/c/summary.json" 2 &
load=$!
# The campaign is done once its summary is written; the viewer then serves until interrupted
# (an interrupt before it says so ends graspsim at once, exit 130).
while [[ ! -s $work/c/summary.json ]] && kill -0 $run 2> /dev/null; do sleep 1; done
wait $load || true
while ! grep -q "still serving" "$work/run.err" && kill -0 $run 2> /dev/null; do sleep 0.5; done
kill -INT $run
status=0; wait $run || status=$?
[[ $status -eq 0 ]] || { echo "graspsim run --serve exited $status"; cat "$work/run.err"; exit 1; }

"$bin" serve "$work/c" --port 0 > "$work/serve.out" 2> "$work/serve.err" &
serve=$!
url=$(viewer_url "$work/serve.err")
(sleep 60; touch "$work/serve.stop") &
load_until "$url" "$work/serve.stop" 4
# Ctrl+C; under TSan `serve` has been seen to miss it (its sigwait thread never woke), so
# SIGTERM after 30 s, which ended it.
kill -INT $serve
for _ in $(seq 30); do kill -0 $serve 2> /dev/null || break; sleep 1; done
kill -0 $serve 2> /dev/null && { echo "graspsim serve ignored SIGINT for 30 s; SIGTERM"; kill -TERM $serve; }
status=0; wait $serve || status=$?
[[ $status -eq 0 || $status -eq 143 ]] || { echo "graspsim serve exited $status"; cat "$work/serve.err"; exit 1; }
echo "campaign_and_viewer: $(wc -l < "$work/c/results.jsonl") trials with --jobs 2 and --serve;" \
     "$(grep -c . "$work/requests.log") request rounds; $(grep -o '[0-9]\{3\} ' "$work/requests.log" | sort | uniq -c | tr -s ' \n' ' ')"
