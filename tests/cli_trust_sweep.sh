#!/usr/bin/env bash
# tests/cli_trust_sweep.sh EXE CASES: issue 14's sweep items end to end — SIGINT and SIGTERM stop the chart
# phase (and the impacts) within a second with 130 / 143, one line saying what is stored and the run
# recorded as interrupted; a next run removes leftover temporary files and finishes the charts; progress
# lines on a non-terminal; the charts counted per study; the scenario limit (--max-scenarios); YAML nested
# too deep; free masses the store would take for one; chart names that sanitising would have merged.
set -u
exe="$1"
cases="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"

now() { date +%s.%N; }
chart_files() { find "$1" -maxdepth 1 -name '*.svg' 2>/dev/null | wc -l; }
last_status() { sqlite3 -readonly "$1/results.sqlite" "select status from runs order by id desc limit 1"; }
lines() { wc -l <"$1"; }

# ---- 1. Stopping: the default study's numbers first (no charts), so later runs go straight to charts -----
"$exe" sweep --output "$tmp/s" --threads 2 --quiet --no-charts >/dev/null 2>"$tmp/err" ||
  fail "default study: $(cat "$tmp/err")"

# stop_in_charts SIG: reruns the stored study (its charts only) and sends SIG once 3 of the study's own
# charts exist; sets rc and secs (from the signal to the exit).
stop_in_charts() {
  rm -rf "$tmp/s/charts"
  "$exe" sweep --output "$tmp/s" --threads 2 --quiet >"$tmp/stop.out" 2>"$tmp/stop.err" &
  local pid=$! t0
  for _ in $(seq 1 1200); do
    [[ $(chart_files "$tmp/s/charts") -ge 3 ]] && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.05
  done
  t0=$(now)
  kill -"$1" $pid 2>/dev/null
  wait $pid
  rc=$?
  secs=$(python3 -c "print(round($(now) - $t0, 2))")
}

for sig in INT TERM; do
  [[ $sig == INT ]] && want=130 || want=143
  stop_in_charts $sig
  check "SIG$sig in the charts: exit status $want (got $rc)" '[[ $rc -eq $want ]]'
  check "SIG$sig in the charts: exits within 2 s (took $secs s)" 'python3 -c "import sys; sys.exit(0 if $secs < 2 else 1)"'
  check "SIG$sig in the charts: one line saying what is stored ($(cat "$tmp/stop.err"))" \
    '[[ $(lines "$tmp/stop.err") -eq 1 ]] &&
     grep -q "interrupted by SIG$sig while drawing the charts of seed_test_plan: its 1500 scenarios and their permissible speeds are stored, [0-9]* of its 147 charts drawn" "$tmp/stop.err"'
  check "SIG$sig in the charts: the run is recorded as interrupted" '[[ $(last_status "$tmp/s") == interrupted ]]'
  check "SIG$sig in the charts: stopped before the last chart" '[[ $(chart_files "$tmp/s/charts") -lt 147 ]]'
  check "SIG$sig in the charts: no report.html beside half the charts" '[[ ! -e "$tmp/s/report.html" ]]'
  check "SIG$sig in the charts: no summary printed" '[[ ! -s "$tmp/stop.out" ]]'
done

# SIGTERM while simulating: within 2 s, 143, interrupted, and the line says how many are stored.
"$exe" sweep --output "$tmp/t" --threads 2 --quiet --no-charts >/dev/null 2>"$tmp/t.err" &
pid=$!
for _ in $(seq 1 600); do
  [[ -f "$tmp/t/results.sqlite" && $(stored "$tmp/t") -ge 100 ]] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.05
done
t0=$(now)
kill -TERM $pid
wait $pid
rc=$?
secs=$(python3 -c "print(round($(now) - $t0, 2))")
n=$(stored "$tmp/t")
check "SIGTERM in the impacts: exit status 143 (got $rc)" '[[ $rc -eq 143 ]]'
check "SIGTERM in the impacts: exits within 2 s (took $secs s)" 'python3 -c "import sys; sys.exit(0 if $secs < 2 else 1)"'
check "SIGTERM in the impacts: says how many are stored ($(cat "$tmp/t.err"))" \
  'grep -q "while simulating the impacts of seed_test_plan: $n of its 1500 scenarios are stored" "$tmp/t.err"'
check "SIGTERM in the impacts: the run is recorded as interrupted" '[[ $(last_status "$tmp/t") == interrupted ]]'

# ---- 2. Leftover temporary files of killed runs are removed by the next run ---------------------------
sleep 0 &
dead=$!
wait $dead
mkdir -p "$tmp/s/charts"
: >"$tmp/s/charts/force_speed_x.png.tmp.$dead"
: >"$tmp/s/results.csv.tmp.$dead"
: >"$tmp/s/seed_fig2/summary.json.tmp.$dead"
: >"$tmp/s/charts/other.png.tmp.$$"   # this test's own shell runs: not a leftover
: >"$tmp/s/charts/notes.tmp.txt"      # not a temporary file's name
"$exe" sweep --output "$tmp/s" --threads 2 --quiet --no-charts >/dev/null 2>"$tmp/err" || fail "rerun: $(cat "$tmp/err")"
check "leftovers of a dead process removed (charts/, the folder, a companion's)" \
  '[[ ! -e "$tmp/s/charts/force_speed_x.png.tmp.$dead" && ! -e "$tmp/s/results.csv.tmp.$dead" &&
     ! -e "$tmp/s/seed_fig2/summary.json.tmp.$dead" ]]'
check "temporary files of a running process and other names stay" \
  '[[ -e "$tmp/s/charts/other.png.tmp.$$" && -e "$tmp/s/charts/notes.tmp.txt" ]]'
rm -f "$tmp/s/charts/other.png.tmp.$$" "$tmp/s/charts/notes.tmp.txt"

# ---- 3. The run after a stop finishes the charts; progress lines on a non-terminal; charts per study ---
: >"$tmp/s/charts/late.png.tmp.$dead"
"$exe" sweep --output "$tmp/s" --threads 2 >"$tmp/full.out" 2>"$tmp/full.err"
rc=$?
check "the next run finishes (status $rc)" '[[ $rc -eq 0 && $(last_status "$tmp/s") == finished && -s "$tmp/s/report.html" ]]'
check "all 147 charts of the study drawn" '[[ $(chart_files "$tmp/s/charts") -eq 147 ]]'
check "the chart phase removed a leftover too" '[[ ! -e "$tmp/s/charts/late.png.tmp.$dead" ]]'
check "the summary counts the study's own charts and the companions' apart ($(tail -1 "$tmp/full.out"))" \
  'grep -q "report.html and 147 charts in charts/; companion studies in seed_fig2/, seed_section7/ (with 12 charts of their own)" "$tmp/full.out"'
check "progress on a non-terminal: lines naming the study and the phase, the charts too" \
  'grep -qx "seed_test_plan: charts 0/147" "$tmp/full.err" && grep -q "^seed_test_plan: charts 147/147 in [0-9.]* s$" "$tmp/full.err" &&
   grep -qx "seed_fig2: charts 0/7" "$tmp/full.err" && grep -q "^seed_fig2: charts 7/7 in [0-9.]* s$" "$tmp/full.err"'
check "progress: no carriage returns on a non-terminal" '! grep -q $'"'"'\r'"'"' "$tmp/full.err"'
# a chart phase longer than the line interval (5 s) shows a line on the way
took=$(sed -n 's/^seed_test_plan: charts 147\/147 in \([0-9.]*\) s$/\1/p' "$tmp/full.err")
if python3 -c "import sys; sys.exit(0 if float('${took:-0}') > 6 else 1)"; then
  check "progress: a line every few seconds in a ${took} s chart phase" \
    'grep -qE "^seed_test_plan: charts [0-9]+/147 \([0-9]+ %\), [0-9]+/s, ETA [0-9]+ s$" "$tmp/full.err"'
fi
"$exe" chart "$tmp/s/results.sqlite" --threads 2 >"$tmp/chart.out" 2>"$tmp/chart.err" || fail "chart: $(cat "$tmp/chart.err")"
check "chart counts the study's own charts and the companions' apart ($(cat "$tmp/chart.out"))" \
  'grep -qF "147 charts in $tmp/s/charts/ and 12 of the companion studies in $tmp/s/seed_fig2/charts/, $tmp/s/seed_section7/charts/" "$tmp/chart.out"'

# ---- 4. The scenario limit -----------------------------------------------------------------------------
cat >"$tmp/big.yaml" <<EOF
name: big
options: {output: $tmp/big}
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8],
     speeds: {from_mm_s: 1, to_mm_s: 100000, step_mm_s: 1},
     free_masses_kg: [10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29]}
EOF
t0=$(now)
timeout 20 "$exe" sweep "$tmp/big.yaml" --threads 2 --quiet >/dev/null 2>"$tmp/err"
rc=$?
secs=$(python3 -c "print(round($(now) - $t0, 2))")
check "2.1 million scenarios refused: status 2 (got $rc) within 5 s ($secs s)" \
  '[[ $rc -eq 2 ]] && python3 -c "import sys; sys.exit(0 if $secs < 5 else 1)"'
check "the refusal: one line with the count, the limit, time, memory and disk, and the option ($(cat "$tmp/err"))" \
  '[[ $(lines "$tmp/err") -eq 1 ]] && grep -q "study big has 2100000 scenarios, more than the limit of 1000000: it would take roughly .* of one core (.* on 2 threads), [0-9.]* [MG]B of memory and [0-9.]* [MG]B of disk" "$tmp/err" &&
   grep -q -- "--max-scenarios 2100000" "$tmp/err"'
check "nothing was written for the refused study" '[[ ! -e "$tmp/big" ]]'
cat >"$tmp/small.yaml" <<EOF
name: small
options: {output: $tmp/small}
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8],
     speeds: {from_mm_s: 100, to_mm_s: 300, step_mm_s: 100}, free_masses_kg: [17.1]}
EOF
expect_error "study small has 6 scenarios, more than the limit of 5" sweep "$tmp/small.yaml" --quiet --max-scenarios 5
"$exe" sweep "$tmp/small.yaml" --quiet --no-charts --max-scenarios 6 >"$tmp/out" 2>"$tmp/err"
check "--max-scenarios 6 runs a study of 6 scenarios" '[[ $(stored "$tmp/small") -eq 6 ]]'
check "the companions count towards the limit" \
  '"$exe" sweep --quiet --max-scenarios 1500 >/dev/null 2>"$tmp/err"; [[ $? -eq 2 ]] && grep -q "1565 scenarios with its companions" "$tmp/err"'
for bad in 0 -5 1e7 abc ""; do
  expect_error "--max-scenarios: expected a whole number of at least 1, not '$bad'" sweep "$tmp/small.yaml" --max-scenarios "$bad"
done
check "--help names --max-scenarios and the signals" \
  '"$exe" sweep --help | grep -q -- "--max-scenarios N" && "$exe" sweep --help | grep -q "143 by SIGTERM"'

# ---- 5. YAML nested too deep: refused at once with FILE:LINE:COLUMN ---------------------------------------
python3 -c "
import sys
n = 100000
open(sys.argv[1], 'w').write('name: deep\ncampaigns: ' + '[' * n + ']' * n + '\n')
open(sys.argv[2], 'w').write('name: deep\ncampaigns: ' + '[' * 63 + ']' * 63 + '\n')
" "$tmp/deep.yaml" "$tmp/deep64.yaml"
t0=$(now)
timeout 20 "$exe" sweep "$tmp/deep.yaml" --quiet >/dev/null 2>"$tmp/err"
rc=$?
secs=$(python3 -c "print(round($(now) - $t0, 2))")
check "100 000 levels deep: status 2 (got $rc) within 2 s ($secs s)" \
  '[[ $rc -eq 2 ]] && python3 -c "import sys; sys.exit(0 if $secs < 2 else 1)"'
check "100 000 levels deep: one line at FILE:LINE:COLUMN ($(head -c 300 "$tmp/err"))" \
  '[[ $(lines "$tmp/err") -eq 1 ]] && grep -q "deep.yaml:2:[0-9]*: lists and mappings nested more than 64 deep" "$tmp/err"'
"$exe" sweep "$tmp/deep64.yaml" --quiet >/dev/null 2>"$tmp/err"
rc=$?
check "64 levels are read (and then refused for what they hold)" \
  '[[ $rc -eq 2 ]] && ! grep -q "nested" "$tmp/err" && grep -q "deep64.yaml:2:13: expected a mapping" "$tmp/err"'
cp -r "$cases" "$tmp/cases_deep"
python3 -c "
import sys
open(sys.argv[1], 'a').write('extra: ' + '[' * 70 + ']' * 70 + '\n')
" "$tmp/cases_deep/devices.yaml"
"$exe" sweep "$tmp/small.yaml" --cases "$tmp/cases_deep" --quiet >/dev/null 2>"$tmp/err"
rc=$?
check "a case file nested too deep: FILE:LINE:COLUMN ($(cat "$tmp/err"))" \
  '[[ $rc -eq 2 ]] && grep -qE "devices.yaml:[0-9]+:[0-9]+: lists and mappings nested more than 64 deep" "$tmp/err"'

# ---- 6. Free masses the results store would take for one ------------------------------------------------
printf 'name: dup\noptions: {output: %s/dup}\ncampaigns:\n  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8],\n     speeds: {from_mm_s: 100, to_mm_s: 200, step_mm_s: 100}, free_masses_kg: [17.1, 20, %s]}\n' \
  "$tmp" 17.1000001 >"$tmp/dup.yaml"
expect_error "dup.yaml:5:89: 'free_masses_kg' lists 17.1000001 and 17.1 (line 5, column 79)" sweep "$tmp/dup.yaml" --quiet --no-charts
sed -i 's/17.1000001/17.100049/' "$tmp/dup.yaml"   # rounds to 17.1 in 6 digits, as the store's keys print it
expect_error "lists 17.100049 and 17.1" sweep "$tmp/dup.yaml" --quiet --no-charts
sed -i 's/17.100049/17.2/' "$tmp/dup.yaml"
"$exe" sweep "$tmp/dup.yaml" --quiet --no-charts >/dev/null 2>"$tmp/err"
check "17.1 and 17.2 kg are two free masses: 2 speeds x (fixed + 3 free)" '[[ $(stored "$tmp/dup") -eq 8 ]]'
cp -r "$cases" "$tmp/cases_dup"
sed -i 's/free_masses_kg: \[4, 10, 15, 20\]/free_masses_kg: [4, 10, 15, 15.0000001]/' "$tmp/cases_dup/devices.yaml"
expect_error "devices.yaml:" sweep "$tmp/small.yaml" --cases "$tmp/cases_dup" --quiet
check "a device's repeated free mass: at its item" 'grep -qE "devices.yaml:[0-9]+:[0-9]+: .free_masses_kg. lists 15.0000001 and 15" "$tmp/err"'

# ---- 7. Chart names that sanitising would have merged stay apart ------------------------------------------
cp -r "$cases" "$tmp/cases_names"
long="Pressure_and_force_measurement_device_of_laboratory_"
python3 - "$tmp/cases_names/devices.yaml" "$long" <<"EOF"
import sys
path, long = sys.argv[1], sys.argv[2]
entry = """  - name: "{}"
    maker: PILZ
    range_min_N: 0
    range_max_N: 500
    sample_rate_Hz: 2000
    free_masses_kg: [15]
    bumper_mass_kg: 0.1
    bumper_mass_basis: assumed
    guide_friction_N: 2
"""
with open(path, "a") as f:
    for name in ["PRMS?", "PRMS!", long + "A", long + "B"]:
        f.write(entry.format(name))
EOF
cat >"$tmp/names.yaml" <<EOF
name: names
options: {output: $tmp/names}
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [PRMS, "PRMS?", "PRMS!", "${long}A", "${long}B"], body_areas: [8],
     speeds: {from_mm_s: 100, to_mm_s: 200, step_mm_s: 100}, free_masses_kg: [15]}
EOF
"$exe" sweep "$tmp/names.yaml" --cases "$tmp/cases_names" --threads 2 --quiet >"$tmp/names.out" 2>"$tmp/err" ||
  fail "names study: $(cat "$tmp/err")"
# per device a force-speed chart and an overview; the histograms and the two sensitivity maps
check "5 devices, 5 x 2 + 3 charts, none lost ($(chart_files "$tmp/names/charts"))" '[[ $(chart_files "$tmp/names/charts") -eq 13 ]]'
check "the summary counts them all" 'grep -q "report.html and 13 charts in charts/" "$tmp/names.out"'
check "a plain name keeps its file name" '[[ -e "$tmp/names/charts/force_speed_UR10e_10.2kg_PRMS_area8_free15kg.svg" ]]'
check "PRMS? and PRMS! get a hash each" \
  '[[ $(find "$tmp/names/charts" -name "force_speed_UR10e_10.2kg_PRMS_-????????_area8_free15kg.svg" | wc -l) -eq 2 ]]'
check "report.html shows every chart it names" 'python3 - "$tmp/names" <<"EOF"
import os, re, sys
d = sys.argv[1]
srcs = re.findall(r"<img src=\"([^\"]+)\"", open(os.path.join(d, "report.html")).read())
assert len(set(s for s in srcs if "force_speed" in s)) == 10, srcs
assert all(os.path.exists(os.path.join(d, s)) for s in srcs)
EOF'

finish
