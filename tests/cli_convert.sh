#!/usr/bin/env bash
# tests/cli_convert.sh EXE SOURCE_DIR: the convert and limits commands end to end, with good and bad input.
set -u
exe="$1"
src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"

trace="$src/cases/traces/kolrobot_sternum_300mm_s.csv"

# The sample trace is a closed-form half sine of 10 kg on 25 N/mm at 0.3 m/s: m_R* = 10 kg and the
# converted peak is 150 N sqrt(17.1 / 27.1).
check_json "abs(d['apparent_mass_kg'] - 10) < 0.1 and abs(d['free_peak_force_N'] - 150*math.sqrt(17.1/27.1)) < 1.0" \
  convert "$trace" --speed 300mm/s --free-mass 17.1kg --json
check_json "d['free_peak_force_triangle_N'] > d['free_peak_force_N'] and d['limit_N'] == 280 and d['human_mass_kg'] == 40" \
  convert "$trace" --speed 0.3m/s --body-area 8 --json
check_json "d['free_peak_force_low_N'] < d['free_peak_force_N'] < d['free_peak_force_high_N']" \
  convert "$trace" --speed 300 --free-mass 17.1 --mass-uncertainty 1kg --speed-uncertainty 10mm/s --json

# A trace written by simulate --trace and read back by convert gives the same peak and p.
for v in 200 300 400; do
  "$exe" simulate --robot-mass 20kg --speed ${v}mm/s --trace "$tmp/t$v.csv" --json >"$tmp/sim$v.json" || fail "simulate $v"
done
"$exe" convert "$tmp/t300.csv" --speed 300 --free-mass 17.1 --json >"$tmp/conv.json" 2>"$tmp/err" || fail "convert t300"
if python3 -c "
import json; s=json.load(open('$tmp/sim300.json')); c=json.load(open('$tmp/conv.json'))
assert abs(c['peak_force_N']/s['peak_force_N']-1) < 1e-6, (c['peak_force_N'], s['peak_force_N'])
assert abs(c['momentum_Ns']/s['momentum_Ns']-1) < 1e-6, (c['momentum_Ns'], s['momentum_Ns'])
assert abs(c['contact_start_s']-s['contact_start_s']) < 1e-9"; then pass; else fail "simulate --trace / convert round trip"; fi

# Several traces: force-speed lines give permissible speeds; the converted one is the faster.
check_json "d['permissible_speed_converted_mm_s'] > d['permissible_speed_fixed_mm_s'] > 0 and len(d['traces']) == 3 and d['permissible_speed_converted_triangle_mm_s'] < d['permissible_speed_converted_mm_s']" \
  convert "$tmp/t200.csv" --speed 200 "$tmp/t300.csv" --speed 300 "$tmp/t400.csv" --speed 400 --free-mass 17.1 --limit 280N --json
# The fixed permissible speed equals the simulated peak's line through the origin (peak ~ v).
check_json "abs(d['permissible_speed_fixed_mm_s'] - 280/json.load(open('$tmp/sim300.json'))['peak_force_N']*300) < 3" \
  convert "$tmp/t200.csv" --speed 200 "$tmp/t300.csv" --speed 300 "$tmp/t400.csv" --speed 400 --free-mass 17.1 --limit 280 --json

# Charts of traces: simulate --chart, convert --chart (FILE.png, FILE_2.png, ... for several traces).
"$exe" simulate --robot-mass 20kg --chart "$tmp/sim.png" >/dev/null 2>&1 || fail "simulate --chart"
"$exe" convert "$tmp/t200.csv" --speed 200 "$tmp/t300.csv" --speed 300 --free-mass 17.1 --chart "$tmp/conv.png" \
  >/dev/null 2>&1 || fail "convert --chart"
for f in sim.png conv.png conv_2.png; do
  if [[ $(head -c 4 "$tmp/$f" | od -An -c | tr -d ' ') == "211PNG" && $(stat -c %s "$tmp/$f") -gt 20000 ]]; then pass
  else fail "chart $f missing, blank or not a PNG"; fi
done

# The same charts as SVG when the name ends in .svg: a valid document with its text as text (the title, the
# p and p_app labels), the second trace's chart FILE_2.svg; another extension is refused before any work.
"$exe" simulate --robot-mass 20kg --chart "$tmp/sim.svg" >/dev/null 2>&1 || fail "simulate --chart FILE.svg"
"$exe" convert "$tmp/t200.csv" --speed 200 "$tmp/t300.csv" --speed 300 --free-mass 17.1 --chart "$tmp/conv.svg" \
  >/dev/null 2>&1 || fail "convert --chart FILE.svg"
for f in sim.svg:mm/s conv.svg:t200.csv conv_2.svg:t300.csv; do
  if python3 - "$tmp/${f%%:*}" "${f#*:}" <<'PY'; then pass; else fail "chart ${f%%:*} missing or not the trace's SVG"; fi
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
ns = "{http://www.w3.org/2000/svg}"
text = " ".join("".join(t.itertext()) for t in root.iter(ns + "text"))
traces = [p for p in root.iter(ns + "polyline") if len(p.get("points", "").split()) > 50]
assert root.tag == ns + "svg" and root.get("width") == "1600", root.tag
assert "p = area from t" in text and "triangle p" in text and sys.argv[2] in text, text[:300]
assert traces, "no force trace drawn"
PY
done
expect_error "--chart: expected a file name ending in .png or .svg, not" simulate --robot-mass 20kg --chart "$tmp/sim.pdf"
expect_error "--chart: expected a file name ending in .png or .svg, not" convert "$tmp/t200.csv" --speed 200 \
  --free-mass 17.1 --chart "$tmp/conv.jpg"
[[ ! -e "$tmp/sim.pdf" && ! -e "$tmp/conv.jpg" ]] && pass || fail "a refused chart name left a file"

# Bad input: status 2, one line naming the problem.
printf 'time_s,force_N\n0,1\n' >"$tmp/one.csv"
printf 'time_s,force_N\n0,1\n0.001,abc\n' >"$tmp/text.csv"
expect_error "no trace given" convert --speed 300 --free-mass 10
expect_error "no --speed for this trace" convert "$trace" --free-mass 10
expect_error "give --free-mass or --body-area" convert "$trace" --speed 300
expect_error "missing.csv" convert "$tmp/missing.csv" --speed 300 --free-mass 10
expect_error "one.csv:2:" convert "$tmp/one.csv" --speed 300 --free-mass 10
expect_error "text.csv:3:" convert "$tmp/text.csv" --speed 300 --free-mass 10
expect_error "--speed: expected a speed" convert "$trace" --speed 3kg --free-mass 10
expect_error "--free-mass: must be positive" convert "$trace" --speed 300 --free-mass -1
expect_error "--body-area: expected an ISO/TS 15066 body area ID" convert "$trace" --speed 300 --body-area 0
expect_error "--onset-fraction" convert "$trace" --speed 300 --free-mass 10 --onset-fraction 0.9
expect_error "has a speed already" convert "$trace" --speed 300 --speed 200 --free-mass 10
expect_error "unknown option" convert "$trace" --speed 300 --free-mass 10 --frobnicate

# limits: Annex A v = F / sqrt(mu k) for the sternum (280 N, 25 N/mm, 40 kg) and m_R = 20 kg.
check_json "abs(d['body_areas'][0]['permissible_speed_mm_s'] - 280/math.sqrt(25000*20*40/60)*1000) < 1e-6" \
  limits --body-area 8 --robot-mass 20kg --json
check_json "len(d['body_areas']) == 29 and d['body_areas'][0]['permissible_speed_mm_s'] is None and abs(d['robot_mass_kg'] - (29.10/2 + 10)) < 1e-9" \
  limits --robot UR10e --payload 10kg --json
expect_error "no robot 'nope'" limits --robot nope --payload 1
expect_error "--robot needs --payload" limits --robot ur10e
expect_error "--body-area: expected" limits --body-area 30
expect_error "--robot-mass: must be positive" limits --robot-mass 0

# simulate with cases: robot payloads, body areas and devices by name.
check_json "d['sampled_peak_force_N'] > 0" simulate --robot UR10e --payload 10.2kg --body-area 8 --device KOLROBOT --json
expect_error "--payload: a payload must be >= 0 kg, not -5 kg" simulate --robot ur10e --payload -5kg
expect_error "--robot: needs --payload" simulate --robot ur10e
expect_error "no device 'FOO'" simulate --device FOO

finish
