#!/usr/bin/env bash
# same_campaign.sh A B: campaign directories A (an unsharded run) and B (its shards merged) hold the
# same campaign. Byte for byte: summary.json and index.html. summary.md up to its last section,
# "Where the time went" (wall-clock seconds, which differ between any two runs). Per trial:
# results.jsonl lines and trials/<id>/result.json without their two wall-clock fields
# (wall_seconds, phase_seconds); the same files in every trials/<id>/, reports/ and recordings/.
# manifest.json without B's merged_from. Prints what differs and exits 1.
set -euo pipefail
a=$1; b=$2
fail() { echo "same_campaign: $*"; exit 1; }
cmp "$a/summary.json" "$b/summary.json" || fail "summary.json differs"
cmp "$a/index.html" "$b/index.html" || fail "index.html differs"
untimed_md() { sed '/^## Where the time went/,$d' "$1/summary.md"; }
diff <(untimed_md "$a") <(untimed_md "$b") || fail "summary.md differs (beyond the wall-clock table)"
untimed() { sed -E 's/"phase_seconds": ?\{[^}]*\},?//; s/"wall_seconds": ?[^,}]*,?//' "$@"; }
diff <(untimed "$a/results.jsonl" | sort) <(untimed "$b/results.jsonl" | sort) || fail "results.jsonl lines differ"
diff <(cd "$a" && find trials reports recordings -type f | sort) <(cd "$b" && find trials reports recordings -type f | sort) ||
  fail "the trial folders or report/recording links differ"
for f in "$a"/trials/*/result.json; do
  id=$(basename "$(dirname "$f")")
  diff <(tr -d ' \n' < "$f" | untimed) <(tr -d ' \n' < "$b/trials/$id/result.json" | untimed) > /dev/null ||
    fail "trials/$id/result.json differs"
done
python3 - "$a/manifest.json" "$b/manifest.json" <<'PY' || fail "manifest.json differs (merged_from aside)"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
b.pop("merged_from", None)
sys.exit(0 if a == b else 1)
PY
echo "same_campaign: $a and $b hold the same campaign ($(wc -l < "$a/results.jsonl") trials)"
