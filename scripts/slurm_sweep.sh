#!/usr/bin/env bash
# scripts/slurm_sweep.sh: an example Slurm batch script — one study swept on 4 nodes, one MPI rank per node
# with all of its cores as threads. Submit from the repository: sbatch scripts/slurm_sweep.sh STUDY OUTDIR
#SBATCH --job-name=pfmd-sweep
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=04:00:00
#SBATCH --signal=B:TERM@120        # SIGTERM two minutes before the time limit: the sweep stores and stops
set -euo pipefail
study="${1:-seed_test_plan}"
out="${2:-output/$study}"          # on a file system every node sees; rank 0 alone writes into it
export OMP_NUM_THREADS="${SLURM_CPUS_PER_TASK:-1}"
# Rank 0 owns results.sqlite; the others simulate. Resubmitting the same script continues where a killed
# or timed-out job stopped.
exec mpirun --bind-to none build/pfmd-explorer sweep "$study" --output "$out" --threads "$OMP_NUM_THREADS" --quiet

# Without MPI jobs, an array job of shards, then one merge:
#   sbatch --array=1-8 --wrap 'build/pfmd-explorer sweep STUDY --shard $SLURM_ARRAY_TASK_ID/8 --output out/shard$SLURM_ARRAY_TASK_ID'
#   build/pfmd-explorer merge out/all out/shard{1..8}
