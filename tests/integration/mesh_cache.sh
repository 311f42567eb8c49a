#!/usr/bin/env bash
# mesh_cache.sh BIN WORK_ROOT: the disk cache of mesh imports across processes (core/io/mesh_cache.h)
# through `graspsim plan --object soda_can`, which imports the object and, for the blind planner's
# heights, every mesh of the database:
#   1. a cold run fills the cache (one entry per mesh);
#   2. a warm run reads its entries (each one that reads back as a mesh is touched) and plans the same;
#   3. entries cut short, garbage, or whole but not holding a mesh are misses: the run imports
#      again, plans the same and writes whole entries back, which the next run reads;
#   4. GRASPSIM_MESH_CACHE=off writes no cache.
set -euo pipefail
bin=$1; root=$2
rm -rf "$root"; mkdir -p "$root"
export GRASPSIM_MESH_CACHE=$root/cache
fail() { echo "mesh_cache: $*"; exit 1; }
plan() { "$bin" plan --object soda_can --out "$root/$1.json" > /dev/null; }
# plan.json without its timing line (the planner's own seconds and rate).
same_plan() {
  diff <(grep -v -e '"seconds"' -e '"verified_per_second"' "$root/$1.json") \
       <(grep -v -e '"seconds"' -e '"verified_per_second"' "$root/$2.json") > /dev/null ||
    fail "$2.json differs from $1.json"
}
entries() { { find "$root/cache" -name '*.mesh' 2> /dev/null || true; } | sort; }
sizes() { find "$root/cache" -name '*.mesh' -printf '%f %s\n' | sort; }
# Every entry old, a run, then every entry read by it as a mesh (which touches the entry).
all_read_by() {
  find "$root/cache" -name '*.mesh' -exec touch -d 2000-01-01 {} +
  plan "$1"
  local stale; stale=$(find "$root/cache" -name '*.mesh' ! -newermt '2001-01-01' | wc -l)
  [ "$stale" -eq 0 ] || fail "the $1 run did not read $stale of the $n entries"
}
# Zeroes the first 8 bytes of an entry's wire part (the helper's magic), keeping its frame whole:
# the entry reads, but not as a mesh.
spoil_wire() {
  /usr/bin/python3 - "$1" <<'PY'
import struct, sys
with open(sys.argv[1], "r+b") as f:
    head = f.read(40)
    identity, source, wire = struct.unpack("<QQQ", head[16:40])
    f.seek(40 + identity + source)
    f.write(bytes(8))
PY
}

plan cold
n=$(entries | wc -l)
[ "$n" -ge 2 ] || fail "the cold run left $n cache entries (expected one per imported mesh)"
cold_sizes=$(sizes)

all_read_by warm
same_plan cold warm

[ "$n" -ge 3 ] || fail "expected at least 3 entries to damage, found $n"
truncate -s 100 "$(entries | sed -n 1p)"
printf 'garbage' > "$(entries | sed -n 2p)"
spoil_wire "$(entries | sed -n 3p)"
plan repaired
same_plan cold repaired
# Written back whole (the same sizes; the bytes differ only in the repair's own wall time), and read.
[ "$(sizes)" = "$cold_sizes" ] || fail "damaged entries were not written back whole"
all_read_by rewarm
same_plan cold rewarm

GRASPSIM_MESH_CACHE=off XDG_CACHE_HOME=$root/xdg HOME=$root/home "$bin" plan --object soda_can --out "$root/off.json" > /dev/null
same_plan cold off
[ ! -e "$root/xdg/graspsim" ] && [ ! -e "$root/home/.cache/graspsim" ] || fail "GRASPSIM_MESH_CACHE=off still wrote a cache"
echo "mesh_cache: $n entries; warm, damaged and off runs plan as the cold run"
