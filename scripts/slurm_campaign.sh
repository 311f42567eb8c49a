#!/usr/bin/env bash
# slurm_campaign.sh CAMPAIGN --out DIR --shards N [--jobs J] [--bin GRASPSIM] [--shard-dir D] [-- SBATCH_ARGS...]
#
# Runs a graspsim campaign on a Slurm cluster: one job array of N tasks, task I running
# `graspsim run CAMPAIGN --shard I/N --out D/I --jobs J --resume` (J trials at once, J CPUs per
# task), and one merge job, started only once every task has succeeded (--dependency=afterok),
# that runs `graspsim merge DIR D/1 ... D/N`. DIR is then the campaign directory an unsharded run
# writes (docs/cluster.md). Logs: D/logs/shard-I.log and D/logs/merge.log.
#
# D defaults to DIR.shards. Every path must be on a file system the compute nodes share. A task
# that fails, or is preempted and requeued, resumes its shard when run again (--resume): submit the
# same command once more and only unfinished trials run. SBATCH_ARGS (e.g. --partition, --time,
# --account) go to both sbatch calls. Prints the two job ids: "array JOBID" and "merge JOBID".
set -euo pipefail

usage() { sed -n '2,3p' "$0" | sed 's/^# //' >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
campaign="" out="" shards="" jobs=1 bin="$here/../build/bin/graspsim" shard_dir=""
extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --shards) shards=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --shard-dir) shard_dir=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -*) echo "slurm_campaign.sh: unknown option '$1'" >&2; usage ;;
    *) [ -z "$campaign" ] || { echo "slurm_campaign.sh: one campaign file only" >&2; usage; }; campaign=$1; shift ;;
  esac
done
[ -n "$campaign" ] && [ -n "$out" ] && [ -n "$shards" ] || usage
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "slurm_campaign.sh: --shards: expected a positive integer, got '$shards'" >&2; exit 2; }
[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "slurm_campaign.sh: --jobs: expected a positive integer, got '$jobs'" >&2; exit 2; }
[ -f "$campaign" ] || { echo "slurm_campaign.sh: $campaign: no such campaign file" >&2; exit 2; }
[ -x "$bin" ] || { echo "slurm_campaign.sh: $bin: not an executable graspsim (--bin)" >&2; exit 2; }
command -v sbatch > /dev/null || { echo "slurm_campaign.sh: sbatch not found (is this a Slurm login node?)" >&2; exit 2; }

# Absolute paths: the jobs may start in another directory, on another node.
campaign=$(realpath "$campaign"); bin=$(realpath "$bin"); out=$(realpath -m "$out")
shard_dir=$(realpath -m "${shard_dir:-$out.shards}")
mkdir -p "$shard_dir/logs"
q() { printf '%q' "$1"; }  # one shell word for --wrap

array=$(sbatch --parsable --job-name=graspsim-shards --array="1-$shards" --cpus-per-task="$jobs" \
  --output="$shard_dir/logs/shard-%a.log" "${extra[@]}" \
  --wrap="$(q "$bin") run $(q "$campaign") --shard \$SLURM_ARRAY_TASK_ID/$shards --out $(q "$shard_dir")/\$SLURM_ARRAY_TASK_ID --jobs $jobs --resume --quiet")
array=${array%%;*}  # "JOBID;CLUSTER" on multi-cluster set-ups
shard_dirs=""
for i in $(seq 1 "$shards"); do shard_dirs+=" $(q "$shard_dir/$i")"; done
merge=$(sbatch --parsable --job-name=graspsim-merge --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$shard_dir/logs/merge.log" "${extra[@]}" --wrap="$(q "$bin") merge $(q "$out")$shard_dirs")
merge=${merge%%;*}
echo "array $array"
echo "merge $merge"
echo "slurm_campaign.sh: $shards shards of $(basename "$campaign") as job array $array (logs in $shard_dir/logs); merge job $merge writes $out once all succeed" >&2
