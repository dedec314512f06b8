#!/usr/bin/env bash
# A Curio sweep as a Slurm job array: each array task runs one shard, and a
# dependent job merges them. Submit from the repository root on a cluster
# whose nodes have Curio built (scripts/build.sh) and the maps on shared storage:
#
#   SHARDS=16 OUT=/shared/sweep-1 sbatch --array=0-15 deploy/sweep-slurm.sh MAP.png LABELS.png
#   sbatch --dependency=afterok:<array job id> --wrap \
#     "build/tools/curio/curio sweep-merge --inputs /shared/sweep-1/runs-shard-*.csv --out /shared/sweep-1"
#
# In budget mode the merged table is identical to an unsharded run's.
#SBATCH --job-name=curio-sweep
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=02:00:00
set -euo pipefail
: "${SHARDS:?set SHARDS to the array size}"
: "${OUT:?set OUT to a directory on shared storage}"
map="$1"
labels="${2:-}"
args=(--map "$map" --out "$OUT" --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" --threads "${SLURM_CPUS_PER_TASK:-1}"
      --restarts "${RESTARTS:-20}" --budget "${BUDGET:-1000000}" --seed "${SEED:-1}")
[ -n "$labels" ] && args+=(--labels "$labels")
# Every shard computes Z_b into the same cache; the first to finish writes it,
# the others read it (files are renamed into place, so readers never see half).
export CURIO_CACHE_DIR="${CURIO_CACHE_DIR:-$OUT/cache}"
exec build/tools/curio/curio sweep "${args[@]}"
