#!/usr/bin/env bash
# Submits an evograsp-cli batch to Slurm as a job array of N shards, each writing its own
# database, and a merge job that runs once every shard has finished (afterok), combining them.
#
#   scripts/slurm-batch.sh N OUT_DIR [batch options: --hand H --objects DIR --seeds 1-10 ...]
#
# OUT_DIR (on storage every node sees) gets shard-<i>.sqlite, all.sqlite and the jobs' logs.
# Re-submitting the same command resumes: each shard skips the jobs its database holds.
# EVOGRASP_CLI (default: evograsp-cli on PATH, else build/app/evograsp-cli beside this script)
# names the program; SBATCH_OPTIONS adds options to both sbatch calls (e.g. "--partition=cpu").
set -euo pipefail

if [[ $# -lt 3 ]]; then
  echo "usage: $0 SHARDS OUT_DIR --hand H --objects DIR|LIST [batch options]" >&2
  exit 2
fi
shards=$1
out=$2
shift 2
if ! [[ $shards =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: SHARDS must be a whole number of at least 1, got '$shards'" >&2
  exit 2
fi
for arg in "$@"; do
  case $arg in --db | --db=* | --shard | --shard=*)
    echo "$0: the script sets --db and --shard itself" >&2
    exit 2
    ;;
  esac
done
command -v sbatch >/dev/null || { echo "$0: sbatch not found (install slurm-wlm)" >&2; exit 1; }

here=$(cd "$(dirname "$0")" && pwd)
cli=${EVOGRASP_CLI:-$(command -v evograsp-cli || echo "$here/../build/app/evograsp-cli")}
[[ -x $cli ]] || { echo "$0: $cli is not an executable evograsp-cli" >&2; exit 1; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
quoted=$(printf ' %q' "$@")

read -r -a extra <<<"${SBATCH_OPTIONS:-}"
array_id=$(sbatch --parsable "${extra[@]}" --job-name=evograsp-batch --array="0-$((shards - 1))" \
  --output="$out/shard-%a.log" --wrap="$(printf '%q' "$cli") batch$quoted \
--shard \$SLURM_ARRAY_TASK_ID/$shards --db $(printf '%q' "$out")/shard-\$SLURM_ARRAY_TASK_ID.sqlite")
inputs=""
for ((i = 0; i < shards; ++i)); do inputs+=" $(printf '%q' "$out/shard-$i.sqlite")"; done
merge_id=$(sbatch --parsable "${extra[@]}" --job-name=evograsp-merge \
  --dependency="afterok:${array_id%%;*}" --output="$out/merge.log" \
  --wrap="$(printf '%q' "$cli") db merge$inputs --out $(printf '%q' "$out/all.sqlite")")
echo "array job ${array_id%%;*} ($shards shards), merge job ${merge_id%%;*}: $out/all.sqlite"
