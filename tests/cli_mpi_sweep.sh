#!/usr/bin/env bash
# tests/cli_mpi_sweep.sh EXE: a sweep on a cluster (issue 19) — under `mpirun --oversubscribe -np 3` a study
# of 300 scenarios gives byte-identical exports to one process; a job killed mid-run resumes under mpirun
# and without it; SIGTERM and SIGINT stop the job as they stop one process; a rank that cannot load the
# study fails the job with its message; a rank killed ends the job, no hang; --shard K/N folders merged
# equal a single run; an uncertainty study's samples are dealt out as scenarios too, and split by shards.
set -u
exe="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 # CI runs as root
# Under AddressSanitizer (CI's second pass) the ranks keep every check but LeakSanitizer's: Open MPI's own
# components leak at MPI_Finalize and are unloaded before it looks, leaving no frame to suppress by name.
no_leaks="${ASAN_OPTIONS:-}${ASAN_OPTIONS:+:}detect_leaks=0"
mpi() { ASAN_OPTIONS=$no_leaks timeout 300 mpirun --oversubscribe "$@"; }
# In the background: exec, without timeout, so that $! is mpirun and its children are the ranks.
mpi_bg() { ASAN_OPTIONS=$no_leaks exec mpirun --oversubscribe "$@"; }

last_status() { sqlite3 -readonly "$1/results.sqlite" "select status from runs order by id desc limit 1"; }
# Exports equal to the reference's: the CSVs byte for byte, summary.json but for the run's record.
same_exports() {
  cmp -s "$tmp/ref/results.csv" "$1/results.csv" && cmp -s "$tmp/ref/permissible_speeds.csv" "$1/permissible_speeds.csv" &&
    python3 - "$tmp/ref/summary.json" "$1/summary.json" <<"EOF"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
a.pop("run"); b.pop("run")
sys.exit(0 if a == b else 1)
EOF
}

# 300 scenarios at a fine step (slow enough to be stopped part-way): 12 configurations x 25 speeds.
cat >"$tmp/study.yaml" <<EOF
name: mpi_test
options: {dt_s: 0.000005, run_until: separation}
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT, PRMS], body_areas: [8, 10],
     speeds: {from_mm_s: 50, to_mm_s: 650, step_mm_s: 25}, free_masses_kg: [6, 17.1]}
EOF
"$exe" sweep "$tmp/study.yaml" --output "$tmp/ref" --threads 2 --quiet --no-charts >/dev/null 2>"$tmp/err" ||
  fail "one process: $(cat "$tmp/err")"
check "the study has 300 scenarios" '[[ $(tail -n +2 "$tmp/ref/results.csv" | wc -l) -eq 300 ]]'

# ---- 1. the same exports for any ranks and threads --------------------------------------------------------
mpi -np 3 "$exe" sweep "$tmp/study.yaml" --output "$tmp/m3" --threads 1 --quiet --no-charts >"$tmp/m3.out" 2>"$tmp/m3.err"
check "mpirun -np 3: done (status $?)" '[[ -s "$tmp/m3/results.csv" ]]'
check "mpirun -np 3 x 1 thread: byte-identical exports" 'same_exports "$tmp/m3"'
check "mpirun -np 3: rank 0 alone prints (one summary, no stderr)" \
  '[[ $(grep -c "300 scenarios (300 simulated now" "$tmp/m3.out") -eq 1 && ! -s "$tmp/m3.err" ]]'
check "mpirun -np 3: the run records the job's 3 threads" \
  '[[ $(sqlite3 -readonly "$tmp/m3/results.sqlite" "select threads from runs") -eq 3 ]]'
mpi -np 2 "$exe" sweep "$tmp/study.yaml" --output "$tmp/m2" --threads 2 --quiet --no-charts >/dev/null 2>&1
check "mpirun -np 2 x 2 threads: byte-identical exports" 'same_exports "$tmp/m2"'
mpi -np 1 "$exe" sweep "$tmp/study.yaml" --output "$tmp/m1" --threads 1 --quiet --no-charts >/dev/null 2>&1
check "mpirun -np 1: byte-identical exports" 'same_exports "$tmp/m1"'

# ---- 2. killed mid-run: resumes under mpirun, and without it ----------------------------------------------
mpi_bg -np 3 "$exe" sweep "$tmp/study.yaml" --output "$tmp/k" --threads 1 --quiet --no-charts >/dev/null 2>&1 &
job=$!
if wait_stored "$tmp/k" 40 $job; then
  kill -9 $(pgrep -P $job) $job 2>/dev/null # the ranks and mpirun: as a node's crash or a job's time limit
  wait $job 2>/dev/null
  n=$(stored "$tmp/k")
  check "job killed part-way ($n of 300 stored)" '[[ $n -ge 40 && $n -lt 300 ]]'
  mpi_bg -np 3 "$exe" sweep "$tmp/study.yaml" --output "$tmp/k" --threads 1 --quiet --no-charts >"$tmp/k.out" 2>&1 &
  job=$!
  if wait_stored "$tmp/k" $((n + 30)) $job; then
    kill -9 $(pgrep -P $job) $job 2>/dev/null
    wait $job 2>/dev/null
    n2=$(stored "$tmp/k")
    check "killed again under mpirun after resuming ($n2 stored, more than $n)" '[[ $n2 -gt $n && $n2 -lt 300 ]]'
    "$exe" sweep "$tmp/study.yaml" --output "$tmp/k" --threads 2 --quiet --no-charts >"$tmp/k.out" 2>&1
    check "resumed without mpirun: simulates only what is missing" \
      'grep -q "$((300 - n2)) simulated now, $n2 from the store" "$tmp/k.out"'
  else
    wait $job
    fail "the resumed job ended before it could be killed"
  fi
  check "resumed job: byte-identical exports" 'same_exports "$tmp/k"'
  check "no scenario twice" \
    '[[ $(sqlite3 -readonly "$tmp/k/results.sqlite" "select count(*) - count(distinct scenario_id) from impacts") -eq 0 ]]'
else
  wait $job
  fail "the job ended before it could be killed"
fi
# a single-process store taken up by an MPI job
rm -rf "$tmp/k2"
"$exe" sweep "$tmp/study.yaml" --output "$tmp/k2" --threads 2 --quiet --no-charts >/dev/null 2>&1 &
pid=$!
if wait_stored "$tmp/k2" 40 $pid; then
  kill -9 $pid
  wait $pid 2>/dev/null
  mpi -np 3 "$exe" sweep "$tmp/study.yaml" --output "$tmp/k2" --threads 1 --quiet --no-charts >"$tmp/k2.out" 2>&1
  check "one process killed, resumed under mpirun: byte-identical exports" 'same_exports "$tmp/k2"'
else
  wait $pid
  fail "the sweep ended before it could be killed"
fi

# ---- 3. SIGTERM and SIGINT stop the job as they stop one process ----------------------------------------
# stop_job SIG WHO OUT: starts a job into OUT, sends SIG to WHO (mpirun, or ranks: as scancel signals every
# task) once 40 scenarios are stored; sets rc.
stop_job() {
  mpi_bg -np 3 "$exe" sweep "$tmp/study.yaml" --output "$3" --threads 1 --quiet --no-charts >"$3.out" 2>"$3.err" &
  local job=$!
  if wait_stored "$3" 40 $job; then
    if [[ $2 == mpirun ]]; then kill -"$1" $job; else kill -"$1" $(pgrep -P $job); fi
  fi
  wait $job
  rc=$?
}
stop_job TERM mpirun "$tmp/st"
check "SIGTERM to mpirun: the job stops (status $rc), the run recorded as interrupted" \
  '[[ $rc -ne 0 && $(last_status "$tmp/st") == interrupted ]]'
check "SIGTERM to mpirun: one line from rank 0 says what is stored ($(cat "$tmp/st.err"))" \
  'grep -q "interrupted by SIGTERM while simulating the impacts of mpi_test: [0-9]* of its 300 scenarios are stored" "$tmp/st.err" &&
   [[ $(grep -c "interrupted by" "$tmp/st.err") -eq 1 ]]'
stop_job INT ranks "$tmp/si"
check "SIGINT to every rank: exit status 130 (got $rc), the run recorded as interrupted" \
  '[[ $rc -eq 130 && $(last_status "$tmp/si") == interrupted ]]'
mpi -np 3 "$exe" sweep "$tmp/study.yaml" --output "$tmp/si" --threads 1 --quiet --no-charts >/dev/null 2>&1
check "after SIGINT: the same command finishes the job, byte-identical exports" 'same_exports "$tmp/si"'

# ---- 4. a failed rank fails the job with a clear message, no hang -----------------------------------------
mpi -np 1 "$exe" sweep "$tmp/study.yaml" --output "$tmp/f" --quiet : -np 1 -x PFMD_CASES=/nonexistent "$exe" sweep \
  "$tmp/study.yaml" --output "$tmp/f" --quiet >/dev/null 2>"$tmp/f.err"
rc=$?
check "a rank that cannot load the cases: status 2 (got $rc), its message from rank 0 ($(cat "$tmp/f.err"))" \
  '[[ $rc -eq 2 ]] && grep -q "^pfmd-explorer sweep: rank 1: .*nonexistent.*cannot open the cases" "$tmp/f.err"'
mpi_bg -np 3 "$exe" sweep "$tmp/study.yaml" --output "$tmp/d" --threads 1 --quiet --no-charts >/dev/null 2>"$tmp/d.err" &
job=$!
if wait_stored "$tmp/d" 40 $job; then
  start=$(date +%s)
  kill -9 "$(pgrep -P $job | tail -1)" # one worker dies
  wait $job
  rc=$?
  check "a worker killed: the job ends (status $rc) within 30 s, no hang" \
    '[[ $rc -ne 0 && $(( $(date +%s) - start )) -le 30 ]]'
  check "a worker killed: mpirun says which" 'grep -qi "signal 9\|killed" "$tmp/d.err"'
else
  wait $job
  fail "the job ended before a worker could be killed"
fi

# ---- 5. shards merged equal one run ----------------------------------------------------------------------
for k in 1 2 3; do
  "$exe" sweep "$tmp/study.yaml" --shard $k/3 --output "$tmp/s$k" --threads 2 --quiet --no-charts >/dev/null 2>&1 ||
    fail "shard $k/3"
done
check "the shards split the 300 scenarios, none twice" \
  '[[ $(( $(stored "$tmp/s1") + $(stored "$tmp/s2") + $(stored "$tmp/s3") )) -eq 300 ]]'
check "a shard holds whole set-ups: each free configuration beside its fixed one" 'python3 - "$tmp" <<"EOF"
import csv, sys
for k in (1, 2, 3):
    rows = list(csv.DictReader(open(f"{sys.argv[1]}/s{k}/results.csv")))
    assert rows and all(r["fixed_peak_force_N"] != "" for r in rows if float(r["free_mass_kg"]) > 0), k
EOF'
"$exe" merge "$tmp/merged" "$tmp/s1" "$tmp/s2" "$tmp/s3" --quiet >"$tmp/merge.out" 2>&1 || fail "merge: $(cat "$tmp/merge.out")"
check "shards merged: byte-identical exports" 'same_exports "$tmp/merged"'
check "merge simulates nothing and draws the report" \
  'grep -q "300 scenarios of mpi_test, none simulated" "$tmp/merge.out" && [[ -s "$tmp/merged/report.html" ]]'
"$exe" merge "$tmp/m_missing" "$tmp/s1" "$tmp/s3" --quiet --no-charts >/dev/null 2>"$tmp/err"
check "a shard missing: refused with how much is missing" \
  '[[ $? -eq 1 ]] && grep -q "of its 300 scenarios are in none of the stores merged" "$tmp/err"'
"$exe" merge "$tmp/m_other" "$tmp/s1" "$tmp/ref" --quiet --no-charts >/dev/null 2>"$tmp/err"
check "merge of one shard and a whole run of the same study: equal too" 'same_exports "$tmp/m_other"'
"$exe" merge "$tmp/m_bad" "$tmp/s1" "$tmp/st" --quiet --no-charts >/dev/null 2>"$tmp/err"
check "an interrupted folder: status 2, says to finish it" '[[ $? -eq 2 ]] && grep -q "interrupted, not finished" "$tmp/err"'
"$exe" sweep "$tmp/study.yaml" --shard 4/3 --output "$tmp/x" >/dev/null 2>"$tmp/err"
check "--shard 4/3: status 2" '[[ $? -eq 2 ]] && grep -q -- "--shard" "$tmp/err"'

# ---- 6. Monte Carlo samples are scenarios: rank 0's queue deals them out like any (issue 17) ----------------
cat >"$tmp/mc.yaml" <<EOF
name: mpi_mc
uncertainty: {samples: 6, seed: 3, parameters: {guide_friction: {uniform: [0 N, 5 N]}, pad_stiffness: {normal_relative: 0.1}}}
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8],
     speeds: {from_mm_s: 100, to_mm_s: 600, step_mm_s: 100}, free_masses_kg: [6, 17.1]}
EOF
"$exe" sweep "$tmp/mc.yaml" --output "$tmp/mc1" --threads 2 --quiet --no-charts >/dev/null 2>&1 || fail "mc: one process"
mpi -np 3 "$exe" sweep "$tmp/mc.yaml" --output "$tmp/mc3" --threads 1 --quiet --no-charts >"$tmp/mc3.out" 2>&1
check "mpirun -np 3: an uncertainty study's samples give byte-identical uncertainty.csv and exports" \
  'cmp -s "$tmp/mc1/uncertainty.csv" "$tmp/mc3/uncertainty.csv" && cmp -s "$tmp/mc1/results.csv" "$tmp/mc3/results.csv" &&
   cmp -s "$tmp/mc1/permissible_speeds.csv" "$tmp/mc3/permissible_speeds.csv"'
check "mpirun -np 3: every sample simulated by the ranks" 'grep -q "108 scenarios (108 simulated now" "$tmp/mc3.out"'
for k in 1 2; do
  "$exe" sweep "$tmp/mc.yaml" --shard $k/2 --output "$tmp/mcs$k" --threads 1 --quiet --no-charts >/dev/null 2>&1 ||
    fail "mc: shard $k/2"
done
"$exe" merge "$tmp/mcm" "$tmp/mcs1" "$tmp/mcs2" --quiet --no-charts >/dev/null 2>&1 || fail "mc: merge"
check "an uncertainty study in 2 shards merged: the same uncertainty.csv and exports as one process" \
  'cmp -s "$tmp/mc1/uncertainty.csv" "$tmp/mcm/uncertainty.csv" && cmp -s "$tmp/mc1/results.csv" "$tmp/mcm/results.csv"'

finish
