#!/usr/bin/env bash
# tests/bench/bench_uncertainty.sh [EXE] [SAMPLES] [THREADS] [VARIANT]: the speed goal of issue 17 - the seed's
# test plan with tolerances (cases/studies/test_plan_tolerances.yaml, 200 samples) on 2 cores in at most 10
# minutes. Runs the study with SAMPLES samples (default 200; fewer to measure under load) on THREADS threads
# (default 2), no charts, and prints the wall and CPU time, the scenarios and simulations, the CPU time per
# scenario, and what 200 samples take on 2 cores extrapolated from it (the time grows with the samples: each
# is a copy of the plan). VARIANT `stop` (default) runs the study as it is; `passive` with the passive drive
# and frictionless guides (guide_friction and guide_static_friction 0 N, the friction tolerance dropped):
# a model linear in the speed, whose permissible speeds take no root finding (physics/linearity.h). A
# benchmark: prints figures, asserts nothing.
set -eu
exe=${1:-build/pfmd-explorer}
samples=${2:-200}
threads=${3:-2}
variant=${4:-stop}
here=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed "s/samples: 200/samples: $samples/" "$here/cases/studies/test_plan_tolerances.yaml" >"$tmp/study.yaml"
if [ "$variant" = passive ]; then
  sed -i -e 's/^  drive: stop .*/  drive: passive/' -e '/^    guide_friction: {uniform/d' \
      -e 's/^uncertainty:/vary:\n  guide_friction: [0 N]\n  guide_static_friction: [0 N]\n\nuncertainty:/' "$tmp/study.yaml"
fi
export PFMD_CASES=$here/cases
start=$(date +%s.%N)
TIMEFORMAT="%U %S"
cpu=$( { time "$exe" sweep "$tmp/study.yaml" --output "$tmp/out" --threads "$threads" --quiet --no-charts \
         >"$tmp/log" 2>&1; } 2>&1 )
wall=$(python3 -c "import sys; print(float(sys.argv[1]) - float(sys.argv[2]))" "$(date +%s.%N)" "$start")
line=$(grep -m1 "scenarios (" "$tmp/log")
python3 - "$samples" "$threads" "$wall" "$cpu" "$line" "$variant" <<'PY'
import re, sys
samples, threads, wall = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
user, system = (float(x) for x in sys.argv[4].split())
m = re.match(r"(\d+) scenarios .*?, (\d+) simulations", sys.argv[5])
scenarios, simulations = int(m.group(1)), int(m.group(2))
cpu = user + system
print(f"test_plan_tolerances ({sys.argv[6]} drive): {samples} samples, {threads} threads")
print(f"  scenarios {scenarios}, simulations {simulations} ({simulations / scenarios:.2f} per scenario)")
print(f"  wall {wall:.1f} s, CPU {cpu:.1f} s ({1e3 * cpu / scenarios:.2f} ms per scenario), "
      f"CPU / wall {cpu / wall:.2f} (2 free cores: 2.0)")
print(f"  200 samples, extrapolated: {wall * 200 / samples:.0f} s wall at this load, "
      f"{cpu * 200 / samples / 2:.0f} s on 2 free cores (goal: 600 s)")
PY
