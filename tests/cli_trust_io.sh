#!/usr/bin/env bash
# tests/cli_trust_io.sh EXE SOURCE_DIR: issue 14 ("results you can trust") for reading traces and the command
# lines — units a file does not name (inferred only without doubt, else refused), plausibility warnings,
# rows with a cell too many, extrapolated permissible speeds, bounded reading (/dev/zero), the fitted
# material's name as YAML, repeated options, one range for speeds and masses, and '--'.
set -u
exe="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")" # absolute: the '--' tests run in $tmp
src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"

# half_sine FILE HEADER DELIM TIME_SCALE FORCE_SCALE STEP_S MASS_KG [SPIKE]: a closed-form impact of MASS on
# 25 N/mm at 340 mm/s starting at 2 ms, times written in s * TIME_SCALE, forces in N * FORCE_SCALE, decimal
# commas with ';'; SPIKE puts one sample of 3x the peak at 1/8 of the contact.
half_sine() {
  python3 - "$@" <<'EOF'
import math, sys
path, header, delim, ts, fs, step, m = sys.argv[1:8]
spike = len(sys.argv) > 8
ts, fs, step, m = float(ts), float(fs), float(step), float(m)
k, v = 25000.0, 0.34
w = math.sqrt(k / m)
T = math.pi / w
n = int(round((2 * T + 0.004) / step))
with open(path, 'w') as f:
    f.write(header + '\n')
    for i in range(n + 1):
        t = i * step
        F = v * math.sqrt(k * m) * math.sin(w * (t - 0.002)) if 0.002 <= t <= 0.002 + T else 0.0
        if spike and i == int(round((0.002 + T / 8) / step)):
            F = 3 * v * math.sqrt(k * m)
        row = '%.10g%s%.10g' % (t * ts, delim, F * fs)
        f.write((row.replace('.', ',') if delim == ';' else row) + '\n')
EOF
}

# ---- 3. units the file does not name ----
# A German export `Zeit;Kraft` in ms (the issue's de.csv): read as seconds it gave t_max 54 850 ms, m_R* 28 000
# kg and F_free 6.9 N with exit 0. Now ms and N are inferred and said so; m_R* is 28 kg.
half_sine "$tmp/de.csv" "Zeit;Kraft" ";" 1e3 1 1e-4 28
check_json "d['time_unit'] == 'ms' and d['time_unit_source'] == 'inferred' and d['force_unit'] == 'N'
            and d['force_unit_source'] == 'inferred' and abs(d['apparent_mass_kg'] - 28) < 0.5
            and abs(d['peak_time_s'] - 0.0546) < 0.001 and d['free_peak_force_N'] > 150
            and any('time unit ms is inferred' in w for w in d['warnings'])" \
  convert "$tmp/de.csv" --speed 340mm/s --free-mass 17.1kg --json
"$exe" convert "$tmp/de.csv" --speed 340mm/s --free-mass 17.1kg >"$tmp/out" 2>&1
check "text says the units are inferred" "grep -q \"time  'Zeit' in ms (inferred: only ms\" '$tmp/out' &&
  grep -q \"force 'Kraft' in N (inferred\" '$tmp/out' && grep -q 'warning: the time unit ms is inferred' '$tmp/out'"
# The options say it: no inference, no warning about it.
check_json "d['time_unit_source'] == 'option' and d['force_unit_source'] == 'option' and d['warnings'] == []" \
  convert "$tmp/de.csv" --speed 340mm/s --free-mass 17.1kg --time-unit ms --force-unit N --json
# 200 Hz with a 3 s contact, or 200 kHz with 3 ms: the data cannot tell s from ms.
python3 -c "
import math
with open('$tmp/ambiguous.csv', 'w') as f:
    f.write('time,force\n')
    for i in range(1201): t = i * 0.005; f.write('%.3f,%.6g\n' % (t, 200 * math.sin(math.pi * (t - 1) / 3) if 1 <= t <= 4 else 0))"
expect_error "the data leave it open: s and ms both put the samples" convert "$tmp/ambiguous.csv" --speed 300 --free-mass 10
expect_error "give --time-unit s, ms, us or ns" convert "$tmp/ambiguous.csv" --speed 300 --free-mass 10
check_json "d['time_unit'] == 's' and d['time_unit_source'] == 'option'" \
  convert "$tmp/ambiguous.csv" --speed 300 --free-mass 10 --time-unit s --json
# A peak of 50: 50 N or 500 N (daN) both fit a 1000 N range; with --device PRMS (500 N) too.
half_sine "$tmp/small.csv" "t [ms],Kraft" "," 1e3 1 1e-4 0.86
expect_error "give --force-unit N, daN or kN" convert "$tmp/small.csv" --speed 340 --free-mass 10
check_json "d['force_unit'] == 'N' and d['force_unit_source'] == 'option' and d['time_unit_source'] == 'header'" \
  convert "$tmp/small.csv" --speed 340 --free-mass 10 --force-unit N --json
# kN read as kN: only kN puts a peak of 0.28 in the range
half_sine "$tmp/kn.csv" "t [ms];Kraft" ";" 1e3 1e-3 1e-4 28
check_json "d['force_unit'] == 'kN' and d['force_unit_source'] == 'inferred' and abs(d['peak_force_N'] - 284.5) < 1" \
  convert "$tmp/kn.csv" --speed 340 --free-mass 10 --json
expect_error "--time-unit s contradicts the header: column 'Time [ms]' is in ms" \
  convert "$src/cases/traces/kolrobot_sternum_300mm_s.csv" --speed 300 --free-mass 10 --time-unit s
expect_error "--time-unit: expected s, ms, us or ns, not 'min'" convert "$tmp/de.csv" --speed 300 --free-mass 10 --time-unit min
expect_error "--force-unit: expected N, daN or kN, not 'lbf'" convert "$tmp/de.csv" --speed 300 --free-mass 10 --force-unit lbf

# Plausibility warnings, in words in the text and in the JSON's warnings; the exit status stays 0.
check_json "any('apparent robot mass m_R* = 2.8' in w and 'outside 0.5 to 500 kg' in w for w in d['warnings'])
            and any('longer than the 5 s' in w for w in d['warnings'])" \
  convert "$tmp/de.csv" --speed 340mm/s --free-mass 17.1kg --time-unit s --json
half_sine "$tmp/spike.csv" "time_s,force_N" "," 1 1 1e-4 28 spike
check_json "any('single-sample spike of 853' in w for w in d['warnings'])" \
  convert "$tmp/spike.csv" --speed 340 --free-mass 17.1 --json
half_sine "$tmp/short.csv" "time_s,force_N" "," 1 1 1e-6 0.001
check_json "any('shorter than the 1 ms' in w for w in d['warnings'])" convert "$tmp/short.csv" --speed 340 --free-mass 17.1 --json
check_json "any('at or above the 500 N range of PRMS' in w for w in d['warnings'])" \
  convert "$tmp/spike.csv" --speed 340 --free-mass 17.1 --device PRMS --json
check_json "d['warnings'] == []" convert "$src/cases/traces/kolrobot_sternum_300mm_s.csv" --speed 300 --free-mass 17.1 --json
"$exe" convert "$tmp/spike.csv" --speed 340 --free-mass 17.1 --device PRMS >"$tmp/out" 2>&1
check "text warnings" "grep -q '^  warning: a single-sample spike' '$tmp/out' && grep -q '^  warning: the peak .* PRMS' '$tmp/out'"
expect_error "--device: no device 'FOO'" convert "$tmp/de.csv" --speed 340 --free-mass 17.1 --device FOO

# ---- 4. a row whose cell count differs from the header's ----
printf 'time_s,force_N\n0,0\n0.001,100,5\n0.002,0\n' >"$tmp/extra.csv"
expect_error "extra.csv:3: the row has 3 cells, the header 2" convert "$tmp/extra.csv" --speed 300 --free-mass 10
printf 'Zeit [ms];Kraft [N]\n0;0\n0,1;50;0\n0,2;0\n' >"$tmp/extra_de.csv"
expect_error "extra_de.csv:3: the row has 3 cells" convert "$tmp/extra_de.csv" --speed 300 --free-mass 10

# ---- 8. a permissible speed outside the traces' speeds is marked extrapolated ----
for v in 200 300 400; do
  "$exe" simulate --robot-mass 20kg --speed ${v}mm/s --trace "$tmp/t$v.csv" >/dev/null || fail "simulate $v"
done
lines=("$tmp/t200.csv" --speed 200 "$tmp/t300.csv" --speed 300 "$tmp/t400.csv" --speed 400 --free-mass 17.1)
check_json "d['permissible_speed_fixed_mm_s'] > 400 and d['permissible_speed_fixed_extrapolated'] is True
            and d['permissible_speed_converted_extrapolated'] is True and d['trace_speed_max_mm_s'] == 400
            and any('extrapolated above the traces' in w for w in d['warnings'])" convert "${lines[@]}" --limit 1000N --json
peak300=$(awk -F, 'NR > 1 && $2 > m { m = $2 } END { print m }' "$tmp/t300.csv")
check_json "200 <= d['permissible_speed_fixed_mm_s'] <= 400 and d['permissible_speed_fixed_extrapolated'] is False" \
  convert "${lines[@]}" --limit "${peak300}N" --json
"$exe" convert "${lines[@]}" --limit 1000N >"$tmp/out" 2>&1
check "text marks extrapolated" "grep -q 'fixed PFMD .* mm/s  extrapolated: above the traces' '$tmp/out'"

# ---- 11. bounded reading: /dev/zero fails at once with bounded memory, a long line names the limit ----
limit_memory="ulimit -v 600000;" # 600 MB of address space; AddressSanitizer reserves far more: no limit there
if ldd "$exe" 2>/dev/null | grep -q libasan; then limit_memory=""; fi
start=$(date +%s)
( eval "$limit_memory"; exec timeout 30 "$exe" convert /dev/zero --speed 300 --free-mass 10 ) >"$tmp/out" 2>"$tmp/err"
rc=$?
check "/dev/zero: status 2 at line 1, quickly (rc $rc: $(cat "$tmp/err"))" \
  "[[ $rc -eq 2 ]] && grep -q '/dev/zero:1: NUL byte' '$tmp/err' && [[ \$((\$(date +%s) - start)) -lt 20 ]]"
python3 -c "open('$tmp/long.csv', 'w').write('time_s,force_N\n0,' + '1' * 70000 + '\n')"
expect_error "long.csv:2: line longer than 65536 bytes" convert "$tmp/long.csv" --speed 300 --free-mass 10

# ---- 12. the fitted material's name as YAML; repeated options; one range; '--' ----
pfmd=(--pad-stiffness 300 --pad-damping 150 --spring 25)
"$exe" synth --out "$tmp/i350.csv" --speed 350mm/s --robot-mass 6.5kg "${pfmd[@]}" --noise 0.5% >/dev/null || fail "synth"
name=$'evil: x\n  - name: SH10 # not a comment\n\'"'
fit_args=("$tmp/i350.csv" --speed 350 --robot-mass 6.5kg --spring 25 --fit pad_stiffness)
"$exe" fit "${fit_args[@]}" --pad-stiffness 200 --pad-damping 100 --shore-a 70 --material-name "$name" \
  --material-out "$tmp/m.yaml" >/dev/null 2>"$tmp/err" || fail "fit --material-out: $(cat "$tmp/err")"
check "the name reads back as one material of that name" "python3 -c \"
import sys, yaml; d = yaml.safe_load(open('$tmp/m.yaml'))
sys.exit(0 if list(d) == ['materials'] and len(d['materials']) == 1 and d['materials'][0]['name'] == sys.argv[1] else 1)
\" \"\$name\" 2>/dev/null"
# and the program's own loader finds it by that name (fit --material NAME), writing it again unchanged
mkdir -p "$tmp/cases" && cp -r "$src/cases/." "$tmp/cases/"
grep -v '^materials:' "$tmp/m.yaml" | sed 's/^/  /' >>"$tmp/cases/materials.yaml"
"$exe" fit "${fit_args[@]}" --material "$name" --cases "$tmp/cases" --material-out "$tmp/m2.yaml" >/dev/null 2>"$tmp/err" ||
  fail "fit --material with the name: $(cat "$tmp/err")"
check "loaded by name, written again" "python3 -c \"
import sys, yaml; sys.exit(0 if yaml.safe_load(open('$tmp/m2.yaml'))['materials'][0]['name'] == sys.argv[1] else 1)
\" \"\$name\" 2>/dev/null"
check "simulate --cases loads it" "'$exe' simulate --cases '$tmp/cases' --body-area 8 --json >/dev/null 2>&1"
expect_error "--material-name: not UTF-8 text" fit "${fit_args[@]}" --material-name $'\xff' --material-out "$tmp/x.yaml"

# A single-valued option given twice is an error in every command (it used to keep the last silently).
expect_error "--free-mass: given twice ('17' and '18')" convert "$tmp/t300.csv" --speed 300 --free-mass 17 --free-mass 18
expect_error "--time-unit: given twice" convert "$tmp/de.csv" --speed 300 --free-mass 17 --time-unit ms --time-unit s
expect_error "--speed: given twice ('300' and '400')" simulate --speed 300 --speed 400
expect_error "--out: given twice" synth --out "$tmp/a.csv" --out "$tmp/b.csv" --speed 300
expect_error "--spring: given twice" fit "${fit_args[@]}" --spring 30
expect_error "--payload: given twice" mass --robot UR10e --payload 10.2 --payload 5
expect_error "--robot-mass: given twice" limits --robot-mass 20 --robot-mass 30
# options meant to repeat stay allowed: convert's and fit's --speed, one per trace
check_json "len(d['traces']) == 2" convert "$tmp/t200.csv" --speed 200 "$tmp/t300.csv" --speed 300 --free-mass 17 --json
check "help says which options repeat" "'$exe' convert --help | grep -q 'Each option is given once, except --speed' &&
  '$exe' fit --help | grep -q 'Each option is given once, except the TEST options'"

# One plausibility range for speeds and masses, in every command.
for cmd in "convert $tmp/t300.csv --free-mass 17 --speed" "simulate --speed" "synth --out $tmp/x.csv --speed"; do
  expect_error "--speed: '1e9m/s' is not a plausible speed: the commands take speeds below 100 m/s" $cmd 1e9m/s
done
expect_error "--free-mass: '1e6kg' is not a plausible mass" convert "$tmp/t300.csv" --speed 300 --free-mass 1e6kg
expect_error "--free-mass: '1e6kg' is not a plausible mass" simulate --free-mass 1e6kg
expect_error "--robot-mass: '2e4' is not a plausible mass" limits --robot-mass 2e4
expect_error "--speed-uncertainty: '200m/s' is not a plausible speed" \
  convert "$tmp/t300.csv" --speed 300 --free-mass 17 --speed-uncertainty 200m/s

# '--' ends the options: a trace named -x.csv.
cd "$tmp" || exit 1
cp "$tmp/t300.csv" "$tmp/-x.csv"
check_json "d['trace'] == '-x.csv' and d['peak_force_N'] > 0" \
  convert --speed 300 --free-mass 17 --json -- -x.csv
expect_error "a file whose name starts with '-' goes after '--'" convert -x.csv --speed 300 --free-mass 17
check_json "d['parameters']['pad_stiffness']['value'] > 0" \
  fit --speed 350 --robot-mass 6.5kg --spring 25 --fit pad_stiffness --json -- "$tmp/i350.csv"
expect_error "unexpected argument 'x'" simulate --speed 300 -- x
expect_error "unexpected argument '--json'" limits -- --json
check "an option's value may start with '--' when written with '='" \
  "'$exe' simulate --speed 300 --trace=--x.csv >/dev/null && [[ -s ./--x.csv ]] && rm -f ./--x.csv"

finish
