#!/usr/bin/env bash
# tests/cli_fit.sh EXE SOURCE_DIR: the synth and fit commands end to end, with good and bad traces.
set -u
exe="$1"
src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"

# A PFMD with an SH70-like pad (300 N/mm, 150 N s/m) on 25 N/mm, hit by 6.5 kg.
pfmd=(--pad-stiffness 300 --pad-damping 150 --spring 25)
for v in 200 350 500; do
  "$exe" synth --out "$tmp/i$v.csv" --speed ${v}mm/s --robot-mass 6.5kg "${pfmd[@]}" --noise 0.5% --seed $v >/dev/null ||
    fail "synth at $v mm/s"
done
three=("$tmp/i200.csv" --speed 200mm/s "$tmp/i350.csv" --speed 350mm/s "$tmp/i500.csv" --speed 0.5m/s)
start=(--robot-mass 6.5kg --pad-stiffness 200 --pad-damping 100 --spring 25)

# The fit finds the truth within 3 standard errors; parameters in SI with value and std_error.
within='all(abs(d["parameters"][k]["value"] - t) < 3 * d["parameters"][k]["std_error"] for k, t in
            (("pad_stiffness", 300e3), ("pad_damping", 150)))'
check_json "$within and d['iterations'] > 0 and d['simulations'] > 0 and d['termination'].endswith('tolerance')
            and d['r_squared'] > 0.999 and d['identifiable'] and set(d['parameters']) == {'pad_stiffness', 'pad_damping'}" \
  fit "${start[@]}" "${three[@]}" --fit pad_stiffness,pad_damping --json

# The table: estimates with units, correlation, RMS, R^2, iterations and why Ceres stopped.
if "$exe" fit "${start[@]}" "${three[@]}" --fit pad_stiffness,pad_damping >"$tmp/out" 2>"$tmp/err" &&
  grep -q "pad_stiffness .* N/mm" "$tmp/out" && grep -q "^Correlation" "$tmp/out" &&
  grep -q "RMS residual .* R^2" "$tmp/out" && grep -q "^Ceres: [0-9]* iterations, stopped on" "$tmp/out" &&
  ! grep -q "warning" "$tmp/out"; then
  pass
else
  fail "table: $(cat "$tmp/out" "$tmp/err")"
fi

# A material file with its origin, in the materials.yaml schema: the cases loader accepts it.
mkdir -p "$tmp/cases"
cp -r "$src/cases/." "$tmp/cases/"
if "$exe" fit "${start[@]}" "${three[@]}" --fit pad_stiffness,pad_damping --material SH70 \
  --material-name SH70-fitted --material-out "$tmp/fitted.yaml" --cases "$tmp/cases" >/dev/null 2>"$tmp/err" &&
  grep -q "^# Traces" "$tmp/fitted.yaml" && grep -q "illustrative: false" "$tmp/fitted.yaml" &&
  grep -q "shore_A: 70" "$tmp/fitted.yaml"; then
  # libyaml writes the list at the key's indentation; under the file's "materials:" it goes two spaces in
  grep -v '^materials:' "$tmp/fitted.yaml" | sed 's/^/  /' >>"$tmp/cases/materials.yaml"
  if "$exe" simulate --cases "$tmp/cases" --body-area 8 --json >/dev/null 2>"$tmp/err"; then pass; else
    fail "the fitted material does not load: $(cat "$tmp/err")"; fi
else
  fail "material file: $(cat "$tmp/err") $(cat "$tmp/fitted.yaml" 2>/dev/null)"
fi
# ... and a study runs on it as a case file of its own (README's worked example): its fixed permissible speed
# is the fitted pad's, not the stock SH70's
for pad in SH70-fitted SH70; do
  cat >"$tmp/study_$pad.yaml" <<YAML
name: pad_$pad
materials: [fitted.yaml]
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], pad: $pad, free: false,
     speeds: {from_mm_s: 100, to_mm_s: 600, step_mm_s: 100}}
YAML
  "$exe" sweep "$tmp/study_$pad.yaml" --output "$tmp/sweep_$pad" --no-charts --quiet >/dev/null 2>"$tmp/err" ||
    fail "a study on the fitted material: $(cat "$tmp/err")"
done
fixed_speed() { grep ',fixed,' "$tmp/sweep_$1/permissible_speeds.csv" | cut -d, -f7; }
check "a study with materials: [fitted.yaml] and pad: SH70-fitted uses the fitted pad ($(fixed_speed SH70-fitted) \
vs SH70's $(fixed_speed SH70) mm/s)" \
  "python3 -c 'import sys; a, b = float(\"$(fixed_speed SH70-fitted)\"), float(\"$(fixed_speed SH70)\"); sys.exit(abs(a - b) < 1)'"
expect_error "--shore-a" fit "${start[@]}" "${three[@]}" --fit pad_stiffness --material-out "$tmp/x.yaml"
# a Hunt-Crossley name on a Kelvin-Voigt pad would silently mean c_D or d_D
expect_error "force_at_1mm names a Hunt-Crossley pad's coefficient; this pad is Kelvin-Voigt" \
  fit "${start[@]}" "${three[@]}" --fit force_at_1mm
expect_error "damping_factor names a Hunt-Crossley pad's coefficient" \
  fit "${start[@]}" "${three[@]}" --fit pad_stiffness --bound damping_factor=0:1

# Time offsets: a trace shifted by 5 ms is found shifted by 5 ms.
"$exe" synth --out "$tmp/shift.csv" --speed 350mm/s --robot-mass 6.5kg "${pfmd[@]}" --noise 0.5% --time-shift 5ms \
  >/dev/null || fail "synth --time-shift"
check_json 'abs(d["time_offsets"][0]["value"] - 0.005) < 5e-5 and abs(d["parameters"]["pad_stiffness"]["value"] / 300e3 - 1) < 0.02' \
  fit "$tmp/shift.csv" --speed 350mm/s "${start[@]}" --fit pad_stiffness,pad_damping,time_offset --json

# Drop tests (gravity) and compression tests.
"$exe" synth --out "$tmp/drop.csv" --drop-height 30mm --robot-mass 2kg "${pfmd[@]}" --noise 0.5% >/dev/null ||
  fail "synth drop"
check_json 'abs(d["parameters"]["pad_stiffness"]["value"] - 300e3) < 3 * d["parameters"]["pad_stiffness"]["std_error"]
            and d["traces"][0]["test"] == "drop"' \
  fit "$tmp/drop.csv" --drop-height 30mm --robot-mass 2kg --pad-stiffness 250 --pad-damping 120 --spring 25 \
  --fit pad_stiffness,pad_damping --json
"$exe" synth --out "$tmp/spring.csv" --compression spring --spring 25 --max-displacement 8mm --noise 0.2% >/dev/null ||
  fail "synth compression"
check_json 'abs(d["parameters"]["spring"]["value"] / 25e3 - 1) < 0.002' \
  fit "$tmp/spring.csv" --compression spring --spring 40 --fit spring --json
# Compression tests go through the trace reader: the displacement in any of m, mm, um, the force in N, kN or
# daN, a decimal comma with ';', a time column ignored; the same fit as from displacement_m,force_N.
python3 -c "
import csv
rows = list(csv.reader(open('$tmp/spring.csv')))
with open('$tmp/spring_mm.csv', 'w') as f:
    f.write('time_s;Weg [mm];Kraft [kN]\\n')
    for i, (x, F) in enumerate(rows[1:]): f.write(('%d;%.17g;%.17g\\n' % (i, float(x) * 1e3, float(F) * 1e-3)).replace('.', ','))
"
"$exe" fit "$tmp/spring.csv" --compression spring --spring 40 --fit spring --json >"$tmp/fit_m.json" 2>&1
check_json "abs(d['parameters']['spring']['value'] / json.load(open('$tmp/fit_m.json'))['parameters']['spring']['value'] - 1) < 1e-9" \
  fit "$tmp/spring_mm.csv" --compression spring --spring 40 --fit spring --json
printf 'time_s,force_N\n0,1\n1,2\n' >"$tmp/nodisp.csv"
expect_error "nodisp.csv:1: no displacement column in the header" fit "$tmp/nodisp.csv" --compression spring --fit spring
printf 'x_mm,force_N\n0.1,1\n0.2,oops\n' >"$tmp/badx.csv"
expect_error "badx.csv:3: not a number in column 'force_N' (force): 'oops'" fit "$tmp/badx.csv" --compression spring \
  --fit spring
printf 'displacement,force_N\n0.1,1\n0.2,2\n' >"$tmp/nounit.csv"
expect_error "the displacement column 'displacement' has no unit" fit "$tmp/nounit.csv" --compression spring --fit spring
"$exe" synth --out "$tmp/hc.csv" --compression pad --pad-model hunt-crossley --pad-stiffness 6e5 --pad-damping 1e5 \
  --pad-exponent 1.6 --max-displacement 6mm >/dev/null || fail "synth progressive pad"
check_json 'abs(d["parameters"]["pad_exponent"]["value"] - 1.6) < 1e-3' \
  fit "$tmp/hc.csv" --compression pad --pad-model hunt-crossley --pad-stiffness 4e5 --pad-damping 1e5 \
  --pad-exponent 1.3 --fit pad_stiffness,pad_exponent --json

# Measured-like traces: contact 10 ms in, a baseline offset of 2 N drifting 20 N/s, 40 ms recorded after
# the robot separated. By default each trace gets its own time offset from its onset (fitted), its
# baseline from the samples outside the contact, its weight from its noise; the truth comes back.
for v in 200 350 500; do
  "$exe" synth --out "$tmp/m$v.csv" --speed ${v}mm/s --robot-mass 6.5kg "${pfmd[@]}" --noise 0.5% --seed $((v + 1)) \
    --lead-in 10ms --tail 40ms --baseline-offset 2N --baseline-drift 20N/s >/dev/null || fail "synth measured-like $v"
done
measured=("$tmp/m200.csv" --speed 200mm/s "$tmp/m350.csv" --speed 350mm/s "$tmp/m500.csv" --speed 500mm/s)
check_json "$within and all(t['time_offset_fitted'] and abs(t['time_offset_s'] - 0.009) < 2e-4 and
            abs(t['baseline_offset_N'] - 2) < 0.3 and abs(t['baseline_drift_N_per_s'] - 20) < 6 and
            t['baseline_source'] == 'outside-contact' for t in d['traces'])
            and d['quality']['poor'] is False and len(d['quality']['per_trace']) == 3
            and all(q['r_squared'] > 0.999 and 1.5 < q['durbin_watson'] < 2.5 for q in d['quality']['per_trace'])" \
  fit "${start[@]}" "${measured[@]}" --fit pad_stiffness,pad_damping --json
check_json "$within and len(d['baselines']) == 6 and all(abs(b['value'] - (2 if b['quantity'] == 'offset' else 20))
            < 3 * b['std_error'] + 1e-9 for b in d['baselines'])" \
  fit "${start[@]}" "${measured[@]}" --fit pad_stiffness,pad_damping,baseline_offset,baseline_drift --json
if "$exe" fit "${start[@]}" "${measured[@]}" --fit pad_stiffness,pad_damping >"$tmp/out" 2>&1 &&
  grep -q "time offset .* (fitted, started at the onset" "$tmp/out" && grep -q "baseline .* drift" "$tmp/out" &&
  grep -q "^Quality: the model describes every trace" "$tmp/out"; then pass; else fail "alignment in words: $(cat "$tmp/out")"; fi
# --time-offset after a trace fixes its offset
check_json "not d['traces'][0]['time_offset_fitted'] and d['traces'][0]['time_offset_s'] == 0.009 and d['traces'][1]['time_offset_fitted']" \
  fit "${start[@]}" "$tmp/m200.csv" --speed 200mm/s --time-offset 9ms "$tmp/m350.csv" --speed 350mm/s --fit pad_stiffness --json

# Per-trace settings: an impact test (6.5 kg robot) and a drop test (2 kg impactor) fitted together, each
# with its own mass and noise; options before the first trace are every trace's defaults.
check_json "$within and d['traces'][0]['mass_kg'] == 6.5 and d['traces'][1]['mass_kg'] == 2 and
            d['traces'][1]['noise_N'] == 0.5 and d['traces'][1]['noise_source'] == 'given'" \
  fit --pad-stiffness 200 --pad-damping 100 --spring 25 "$tmp/m350.csv" --speed 350mm/s --robot-mass 6.5kg \
  "$tmp/drop.csv" --drop-height 30mm --impactor-mass 2kg --noise 0.5N --fit pad_stiffness,pad_damping --json
expect_error "--robot-mass: given twice for trace" fit "$tmp/i200.csv" --speed 200 --robot-mass 6.5kg --robot-mass 6kg \
  --fit pad_stiffness
expect_error "--noise: given twice before the first trace" fit --noise 1N --noise 2N "$tmp/i200.csv" --speed 200 \
  --robot-mass 6.5kg --fit pad_stiffness
expect_error "--time-offset: given twice for trace" fit "$tmp/i200.csv" --speed 200 --time-offset 1ms --time-offset 2ms \
  --robot-mass 6.5kg --fit pad_stiffness
expect_error "i200.csv: give --robot-mass (the moving mass of its impact or drop test) after it" \
  fit "$tmp/i200.csv" --speed 200 "$tmp/i350.csv" --speed 350 --robot-mass 6.5kg --fit pad_stiffness

# The quality gate: a fit whose model does not describe the traces says so and exits 3.
# A two-mass robot (4 kg drive, 2 kg link, 20 N/mm joint) fitted as a rigid 6 kg impactor:
"$exe" simulate --drive-mass 4kg --link-mass 2kg --joint-stiffness 20N/mm --speed 300mm/s "${pfmd[@]}" --device KOLROBOT \
  --noise 0.5N --trace "$tmp/two.csv" >/dev/null 2>&1 || fail "simulate a two-mass robot"
"$exe" fit "$tmp/two_recorded.csv" --speed 300mm/s --robot-mass 6kg --pad-stiffness 200 --pad-damping 100 --spring 25 \
  --fit pad_stiffness,pad_damping --json >"$tmp/two.json" 2>"$tmp/err"
rc=$?
if [ $rc -eq 3 ] && grep -q "warning: the model does not describe .*two_recorded.csv" "$tmp/err" &&
  python3 -c "import json; d = json.load(open('$tmp/two.json')); assert d['quality']['poor'] and d['quality']['per_trace'][0]['r_squared'] < 0.98 and any('does not describe' in w for w in d['warnings'])"; then
  pass; else fail "two-mass robot as rigid: exit $rc, $(cat "$tmp/err")"; fi
# An impact, a drop and a compression test with a wrong moving mass (3 kg for the 6.5 kg robot):
"$exe" synth --out "$tmp/pad.csv" --compression pad "${pfmd[@]}" --noise 0.2% >/dev/null || fail "synth pad compression"
"$exe" fit --pad-stiffness 200 --pad-damping 100 --spring 25 "$tmp/i350.csv" --speed 350mm/s --robot-mass 3kg \
  "$tmp/drop.csv" --drop-height 30mm --robot-mass 2kg "$tmp/pad.csv" --compression pad \
  --fit pad_stiffness,pad_damping --material-out "$tmp/bad.yaml" --shore-a 70 >"$tmp/out" 2>&1
rc=$?
if [ $rc -eq 3 ] && grep -q "^Quality: POOR" "$tmp/out" && grep -q "warning: the model does not describe .*i350.csv" "$tmp/out" &&
  [ ! -e "$tmp/bad.yaml" ] && grep -q "bad.yaml not written" "$tmp/out"; then pass; else
  fail "wrong mass: exit $rc, $(cat "$tmp/out")"; fi

# A stiff pad (2000 N/mm on 25 N/mm: the bumper chatters): the identifiability verdict is the same for 10
# seeds (before the standard errors were taken at steps re-chosen at the solution it flipped with the seed).
verdicts=""
for seed in 1 2 3 4 5 6 7 8 9 10; do
  for v in 200 350 500; do
    "$exe" synth --out "$tmp/st$v.csv" --speed ${v}mm/s --robot-mass 6.5kg --pad-stiffness 2000 --pad-damping 150 \
      --spring 25 --noise 0.5% --seed $((seed * 10 + v)) >/dev/null || fail "synth stiff pad"
  done
  verdicts+=$("$exe" fit --robot-mass 6.5kg --pad-stiffness 1500 --pad-damping 100 --spring 25 "$tmp/st200.csv" \
    --speed 200mm/s "$tmp/st350.csv" --speed 350mm/s "$tmp/st500.csv" --speed 500mm/s --fit pad_stiffness,pad_damping \
    --json 2>/dev/null | python3 -c "import json, sys; d = json.load(sys.stdin); print('id' if d['identifiable'] and not d['warnings'] else 'warn', end=' ')")
done
if [ "$verdicts" = "$(printf 'id %.0s' 1 2 3 4 5 6 7 8 9 10)" ]; then pass; else fail "stiff pad verdicts over 10 seeds: $verdicts"; fi

# A progressive pad (Hunt-Crossley: F = c (d / 1 mm)^n (1 + alpha d'), c 50 N, n 1.5, alpha 0.8 s/m) from two
# drop tests and a compression test together, written in the materials.yaml form.
hc=(--pad-model hunt-crossley --pad-stiffness 1.5811e6 --pad-damping 1.2649e6 --pad-exponent 1.5 --spring 25)
for h in 30 60; do
  "$exe" synth --out "$tmp/hd$h.csv" --drop-height ${h}mm --robot-mass 2kg "${hc[@]}" --noise 0.5% --seed $h --lead-in 10ms \
    >/dev/null || fail "synth Hunt-Crossley drop"
done
"$exe" synth --out "$tmp/hcpad.csv" --compression pad "${hc[@]}" --max-displacement 5mm --noise 0.3% >/dev/null ||
  fail "synth Hunt-Crossley compression"
if "$exe" fit --pad-model hunt-crossley --pad-stiffness 1e6 --pad-damping 1e6 --pad-exponent 1.3 --spring 25 --robot-mass 2kg \
  "$tmp/hd30.csv" --drop-height 30mm "$tmp/hd60.csv" --drop-height 60mm "$tmp/hcpad.csv" --compression pad \
  --fit pad_stiffness,pad_damping,pad_exponent --material-out "$tmp/hc.yaml" --material-name SH50-fit --shore-a 50 \
  --shore-tolerance 5 >/dev/null 2>&1 &&
  python3 -c "
import re
text = open('$tmp/hc.yaml').read()
keys = dict(re.findall(r'^\s+(\w+): (\S+)$', text, re.M))
assert keys['pad_law'] == 'hunt-crossley' and keys['illustrative'] == 'false', keys
assert abs(float(keys['force_at_1mm_N']) / 50 - 1) < 0.02 and abs(float(keys['exponent']) - 1.5) < 0.01
assert abs(float(keys['damping_s_per_m']) / 0.8 - 1) < 0.06 and keys['shore_A'] == '50', keys
assert 'force_at_1mm_N   c, the static force at 1 mm' in text
"; then
  # a complete materials.yaml entry: a study's cases load it, and simulate runs its pad
  grep -v '^materials:' "$tmp/hc.yaml" | sed 's/^/  /' >>"$tmp/cases/materials.yaml"
  check_json "d['peak_force_N'] > 0" simulate --cases "$tmp/cases" --body-area 8 --pad SH50-fit --json
else fail "Hunt-Crossley material: $(cat "$tmp/hc.yaml" 2>&1)"; fi

# --chart: a PNG of the fit (one column per trace)
if "$exe" fit "${start[@]}" "${measured[@]}" --fit pad_stiffness,pad_damping --chart "$tmp/fit.png" >/dev/null 2>&1 &&
  [ "$(head -c 8 "$tmp/fit.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then pass; else fail "--chart"; fi
# more traces than the chart has columns for: it says which it draws, in words and in the JSON
nine=()
for k in 1 2 3 4 5 6 7 8 9; do nine+=("$tmp/spring.csv" --compression spring); done
check_json "any('draws the first 8 of the 9 traces' in w for w in d['warnings'])" \
  fit "${nine[@]}" --spring 40 --fit spring --chart "$tmp/nine.png" --json

# Unidentifiable: c_D and c_S from one trace with a 1 g bumper act in series; the fit says so.
"$exe" synth --out "$tmp/light.csv" --speed 300mm/s --robot-mass 6.5kg "${pfmd[@]}" --bumper-mass 1g --noise 1% \
  >/dev/null || fail "synth light bumper"
if "$exe" fit "$tmp/light.csv" --speed 300mm/s --robot-mass 6.5kg --bumper-mass 1g --pad-stiffness 250 \
  --pad-damping 150 --spring 30 --fit pad_stiffness,spring >"$tmp/out" 2>"$tmp/err" &&
  grep -q "^warning: pad_stiffness and spring are correlated" "$tmp/out"; then pass; else
  fail "no identifiability warning: $(cat "$tmp/out" "$tmp/err")"; fi
check_json '"pad_stiffness" in d["not_identifiable"] and "spring" in d["not_identifiable"] and not d["identifiable"]' \
  fit "$tmp/light.csv" --speed 300mm/s --robot-mass 6.5kg --bumper-mass 1g --pad-stiffness 250 --pad-damping 150 \
  --spring 30 --fit pad_stiffness,spring --json

# Bad traces exit 2 with a message that says what is wrong.
python3 -c "print('time_s,force_N'); [print('%g,0.1' % (i * 1e-4)) for i in range(200)]" >"$tmp/flat.csv"
expect_error "no contact" fit "$tmp/flat.csv" --speed 300mm/s "${start[@]}" --fit pad_stiffness
"$exe" synth --out "$tmp/sat.csv" --speed 500mm/s --robot-mass 6.5kg "${pfmd[@]}" --range 150N >/dev/null 2>&1
expect_error "saturated" fit "$tmp/sat.csv" --speed 500mm/s "${start[@]}" --fit pad_stiffness
head -n 100 "$tmp/i350.csv" >"$tmp/short.csv"
expect_error "truncated before the peak" fit "$tmp/short.csv" --speed 350mm/s "${start[@]}" --fit pad_stiffness
head -n 400 "$tmp/i350.csv" >"$tmp/cut.csv"
expect_error "truncated before the contact ended" fit "$tmp/cut.csv" --speed 350mm/s "${start[@]}" --fit pad_stiffness
python3 -c "
import csv
rows = list(csv.reader(open('$tmp/i350.csv')))
with open('$tmp/ms.csv', 'w') as f:
    f.write('time_s,force_N\n')
    for t, F in rows[1:]: f.write('%.9g,%s\n' % (float(t) * 1e3, F))
with open('$tmp/kn.csv', 'w') as f:
    f.write('time_s,force_kN\n')
    for t, F in rows[1:]: f.write('%s,%s\n' % (t, F))
"
expect_error "wrong time unit" fit "$tmp/ms.csv" --speed 350mm/s "${start[@]}" --fit pad_stiffness
expect_error "wrong force unit" fit "$tmp/kn.csv" --speed 350mm/s "${start[@]}" --fit pad_stiffness

# Usage errors.
expect_error "unknown parameter 'stiffness'" fit "$tmp/i200.csv" --speed 200 "${start[@]}" --fit stiffness
expect_error "give its test after it" fit "$tmp/i200.csv" "${start[@]}" --fit pad_stiffness
# a test before the first trace serves every trace without its own: one such, not two
expect_error "a test before the first trace is already given" fit --speed 200 --speed 300 "$tmp/i200.csv" "${start[@]}" \
  --fit pad_stiffness
expect_error "--robot-mass" fit "$tmp/i200.csv" --speed 200 --fit pad_stiffness
expect_error "pad_exponent only applies" fit "$tmp/i200.csv" --speed 200 "${start[@]}" --fit pad_exponent
expect_error "give --out" synth --speed 200
expect_error "give one of" synth --out "$tmp/x.csv" --speed 200 --drop-height 10

# A Hunt-Crossley material starts a fit in its own law and values; a tabulated one has nothing to fit.
"$exe" synth --out "$tmp/hc_drop.csv" --drop-height 100mm --robot-mass 2kg --pad-model hunt-crossley \
  --pad-stiffness 2.6e7 --pad-damping 2.1e7 --pad-exponent 1.5 >/dev/null 2>&1 || fail "synth hunt-crossley drop"
# (fitted in the force at 1 mm, 2.6e7 N/m^1.5 x (1 mm)^1.5 = 822.2 N, SH70-HC's is 1652 N)
check_json "abs(d['parameters']['force_at_1mm']['value'] / 822.2 - 1) < 0.01 and d['parameters']['force_at_1mm']['unit'] == 'N' and abs(d['parameters']['force_at_1mm']['initial'] / 1652 - 1) < 1e-9" \
  fit "$tmp/hc_drop.csv" --drop-height 100mm --robot-mass 2kg --material SH70-HC --fit pad_stiffness,pad_damping --json
expect_error "--material: 'SH70-TAB' is a tabulated curve" fit "$tmp/hc_drop.csv" --drop-height 100mm --robot-mass 2kg \
  --material SH70-TAB --fit pad_stiffness

finish
