#!/usr/bin/env bash
# tests/bench/bench_mpi.sh [EXE]: the sweep under mpirun on this machine — wall time and speed-up of 1, 2
# and 4 ranks of one thread each on a study of 1 200 scenarios (no charts), and what rank 0 sent and
# received per scenario (a benchmark: prints figures, asserts nothing; ranks beyond the cores share them).
set -eu
exe=${1:-build/pfmd-explorer}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/study.yaml" <<YAML
name: bench_mpi
campaigns:
  - {robot: UR10e, payloads_kg: [10.2, 6.9], devices: [KOLROBOT], body_areas: [8, 10, 25],
     speeds: {from_mm_s: 10, to_mm_s: 650, step_mm_s: 10}, free_masses_kg: [6, 17, 40]}
YAML
printf "%6s %10s %9s  %s\n" ranks "wall [s]" speed-up "traffic (rank 0)"
base=""
for np in 1 2 4; do
  start=$(date +%s.%N)
  mpirun --oversubscribe -np $np "$exe" sweep "$tmp/study.yaml" --output "$tmp/out$np" --threads 1 --quiet \
    --no-charts >"$tmp/log$np" 2>&1
  wall=$(python3 -c "import sys; print(float(sys.argv[1]) - float(sys.argv[2]))" "$(date +%s.%N)" "$start")
  base=${base:-$wall}
  traffic=$(grep -o "rank 0 sent.*" "$tmp/log$np" || echo "(one rank: none)")
  printf "%6d %10.2f %8.2fx  %s\n" $np "$wall" "$(python3 -c "import sys; print(float(sys.argv[1]) / float(sys.argv[2]))" "$base" "$wall")" "$traffic"
done
grep -m1 "scenarios (" "$tmp/log1"
