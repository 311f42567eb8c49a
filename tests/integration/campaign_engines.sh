#!/usr/bin/env bash
# Engines side by side (docs/engine-comparison.md): one trial on every engine this build has. Each
# engine's run must be planned alike (the same plan.json, timings aside) and the summaries must
# carry the comparison: a pair per two engines, each over that one trial.
set -euo pipefail
bin=$1; shift; engines=("$@"); work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
[ ${#engines[@]} -ge 2 ] || { echo "SKIPPED: fewer than two engines built"; exit 0; }
list=$(printf '"%s", ' "${engines[@]}"); list=${list%, }
cat > "$work/c.json" <<JSON
{"name": "engines-test", "objects": ["block"], "supports": [0], "cases": [1], "engines": [$list], "reports": false}
JSON
"$bin" run "$work/c.json" --out "$work/out" --jobs 2 --quiet > /dev/null
/usr/bin/python3 - "$work/out" "${engines[@]}" <<'PY'
import itertools, json, sys
out, engines = sys.argv[1], sorted(sys.argv[2:])
results = [json.loads(l) for l in open(f"{out}/results.jsonl")]
assert sorted(r["engine"] for r in results) == engines, [r["engine"] for r in results]
def plan(engine):
    p = json.load(open(f"{out}/trials/block_s0_c1_{engine}_seed1/plan.json"))
    for timing in ("seconds", "verified_per_second"): p.pop(timing)
    return p
for e in engines[1:]:
    assert plan(e) == plan(engines[0]), f"the plan on {e} differs from the plan on {engines[0]}"
s = json.load(open(f"{out}/summary.json"))["engines"]
assert s["engines"] == engines, s["engines"]
pairs = {tuple(p["engines"]): p for p in s["pairs"]}
assert set(pairs) == set(itertools.combinations(engines, 2)), list(pairs)
outcome = {r["engine"]: r["outcome"] for r in results}
for (a, b), p in pairs.items():
    assert p["trials"] == 1, p
    assert p["same_outcome"] == int(outcome[a] == outcome[b]), (p, outcome)
agree = len({o == "success" for o in outcome.values()}) == 1
assert len(s["disagreements"]) == (0 if agree else 1), s["disagreements"]
md = open(f"{out}/summary.md").read()
assert "## Engines side by side" in md
print("campaign_engines: one plan on", "+".join(engines), "; outcomes", outcome)
PY
