#!/usr/bin/env bash
# install_footprint.sh [PACKAGE_LIST]: what `scripts/setup.sh` would install on a fresh Debian 12
# machine, measured on this one (which may have everything installed already): the packages of
# PACKAGE_LIST (default scripts/packages.txt) with their full dependency closure, counted against a
# fresh base — the installed packages of priority required, the essential ones and apt, with
# their dependencies (about 90, a debian:12 image) — by `apt-get -s` over a dpkg status file holding
# only that base. Prints the package count and the download and installed sizes (the archive's
# Size and Installed-Size fields). Changes nothing on the machine. docs/cluster.md, "A lean install".
set -euo pipefail
list=${1:-$(dirname "$0")/packages.txt}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
python3 - "$work/status" <<'PY'
import re, sys
entries, provides = {}, {}
for e in open("/var/lib/dpkg/status").read().split("\n\n"):
    name, status = re.search(r"^Package: (\S+)", e, re.M), re.search(r"^Status: (.*)", e, re.M)
    if not name or not status or not status.group(1).endswith(" installed"):
        continue
    entries[name.group(1)] = e
    p = re.search(r"^Provides: (.*)", e, re.M)
    for virtual in (p.group(1).split(",") if p else []):
        provides.setdefault(virtual.split("(")[0].strip(), name.group(1))
def depends(e):
    for field in ("Depends", "Pre-Depends"):
        m = re.search(r"^%s: (.*)" % field, e, re.M)
        for group in (m.group(1).split(",") if m else []):
            for alt in group.split("|"):
                n = alt.split("(")[0].strip().split(":")[0]
                if n in entries or n in provides:
                    yield entries.get(n) and n or provides[n]
                    break
base = [n for n, e in entries.items()
        if re.search(r"^(Priority: required|Essential: yes)$", e, re.M) or n == "apt"]
seen, todo = set(), base
while todo:
    n = todo.pop()
    if n not in seen:
        seen.add(n)
        todo.extend(depends(entries[n]))
open(sys.argv[1], "w").write("\n\n".join(entries[n] for n in sorted(seen)) + "\n\n")
print("fresh base: %d packages" % len(seen), file=sys.stderr)
PY
packages=$(grep -v '^\s*#' "$list" | tr -s ' \n' ' ')
apt-get -s -o Dir::State::status="$work/status" install --no-install-recommends $packages > "$work/sim" 2>&1 ||
  { cat "$work/sim"; exit 1; }
grep '^Inst' "$work/sim" | awk '{print $2}' > "$work/closure"
apt-cache show --no-all-versions $(cat "$work/closure") 2> /dev/null |
  awk -v n="$(wc -l < "$work/closure")" '/^Size:/{s+=$2} /^Installed-Size:/{i+=$2}
       END{printf "%d packages, %.1f MB download, %.1f MB installed\n", n, s/1e6, i/1024}'
[ -z "${FOOTPRINT_LIST:-}" ] || cp "$work/closure" "$FOOTPRINT_LIST"  # the closure, one package a line
