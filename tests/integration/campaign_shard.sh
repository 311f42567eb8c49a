#!/usr/bin/env bash
# campaign_shard.sh BIN ENGINE: a small campaign run whole, and as 3 shards (`run --shard I/3`)
# merged by `graspsim merge`: the merged directory must be the unsharded run's (same_campaign.sh).
# Also: a shard resumes like a run, and merge refuses a missing, doubled, unfinished or foreign
# shard, and bad --shard values, each with exit 2 and a message naming the directory or value.
set -euo pipefail
bin=$1; engine=$2; here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cat > "$work/c.json" <<JSON
{"name": "shard-test", "objects": ["block", "ball"], "supports": [0], "cases": [1, 2], "engine": "$engine",
 "reports": false}
JSON
fail() { echo "campaign_shard: $*"; exit 1; }
refused() {  # refused REGEX COMMAND...: exit 2 and REGEX in the output
  local regex=$1; shift
  "$here/expect.sh" 2 "$regex" -- "$@" > "$work/refusal.txt" || { cat "$work/refusal.txt"; fail "not refused as expected: $*"; }
}
"$bin" run "$work/c.json" --out "$work/whole" --jobs 2 --quiet > /dev/null || true
for i in 1 2 3; do "$bin" run "$work/c.json" --shard "$i/3" --out "$work/s$i" --jobs 1 --quiet > /dev/null || true; done
# Round-robin over the 4 planned trials: shard 1 has trials 0 and 3, shards 2 and 3 one each.
[ "$(wc -l < "$work/s1/results.jsonl")" -eq 2 ] && [ "$(wc -l < "$work/s3/results.jsonl")" -eq 1 ] ||
  fail "shard sizes are not 2, 1, 1"
"$bin" merge "$work/merged" "$work/s3" "$work/s1" "$work/s2" > /dev/null
"$here/same_campaign.sh" "$work/whole" "$work/merged"

# The merged results.jsonl is in planned order (the manifest's trials).
python3 - "$work/merged" <<'PY' || fail "merged results.jsonl is not in planned order"
import json, sys
d = sys.argv[1]
planned = [t["id"] for t in json.load(open(d + "/manifest.json"))["trials"]]
got = [json.loads(l)["trial"] for l in open(d + "/results.jsonl")]
sys.exit(0 if got == planned else 1)
PY

# A shard resumes like a run: a lost result line is run again, and only that one.
cp -a "$work/s1" "$work/s1r" && sed -i '$d' "$work/s1r/results.jsonl"
"$bin" run "$work/c.json" --shard 1/3 --out "$work/s1r" --resume --jobs 1 > "$work/resume.txt" 2>&1 || true
grep -q "shard 1/3 of its 4: 2 trials, 1 already done, 1 to run" "$work/resume.txt" ||
  { cat "$work/resume.txt"; fail "resuming shard 1/3 did not run exactly its one missing trial"; }
"$bin" merge "$work/merged_r" "$work/s1r" "$work/s2" "$work/s3" > /dev/null
"$here/same_campaign.sh" "$work/whole" "$work/merged_r"
refused "holds shard 1/3 of the campaign, this run is shard 2/3 of the campaign" "$bin" run "$work/c.json" --shard 2/3 --out "$work/s1" --resume
refused "holds the whole campaign, this run is shard 1/3 of the campaign" \
  "$bin" run "$work/c.json" --shard 1/3 --out "$work/whole" --resume

# Bad --shard values.
for bad in 0/3 4/3 3 1/0 a/b 1/3/2 -1/3; do
  refused "--shard: .*(expected I/N|must be in)" "$bin" run "$work/c.json" --shard "$bad" --out "$work/bad"
done

# Merge refuses what is not one whole split of one campaign.
refused "1 of the 3 shards missing \(2/3\)" "$bin" merge "$work/m1" "$work/s1" "$work/s3"
cp -a "$work/s2" "$work/s2copy"
refused "s2copy: is shard 2/3, as is '.*s2'" "$bin" merge "$work/m2" "$work/s1" "$work/s2" "$work/s2copy" "$work/s3"
refused "s2: given twice" "$bin" merge "$work/m3" "$work/s1" "$work/s2" "$work/s2" "$work/s3"
cp -a "$work/s1" "$work/s1short" && sed -i '$d' "$work/s1short/results.jsonl"
refused "s1short: shard 1/3 is unfinished: no result for 1 of its 2 trials .*--shard 1/3 --out .*s1short --resume" \
  "$bin" merge "$work/m4" "$work/s1short" "$work/s2" "$work/s3"
python3 - "$work/s2copy/manifest.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); m["campaign"]["name"] = "another"; json.dump(m, open(sys.argv[1], "w"))
PY
refused "s2copy: is a shard of a different campaign than '.*s1' \(manifest.json's \"campaign\" differs\)" \
  "$bin" merge "$work/m5" "$work/s1" "$work/s2copy" "$work/s3"
refused "whole: is not a shard" "$bin" merge "$work/m6" "$work/whole"
refused "merged: already holds a campaign" "$bin" merge "$work/merged" "$work/s1" "$work/s2" "$work/s3"
[ ! -e "$work/m1/manifest.json" ] && [ ! -e "$work/m5/manifest.json" ] || fail "a refused merge wrote into its OUT"
echo "campaign_shard: 3 shards merged == the unsharded run ($engine); resume and every refusal checked"
