#!/usr/bin/env bash
# tests/cli_linear_speed.sh PFMD_EXPLORER CASES_DIR: a sweep whose model is linear in the speed (passive
# drive, Kelvin-Voigt pad, frictionless guides: physics/linearity.h) finds its permissible speeds without
# root finding - no simulation beyond the grid's - and `simulate` at the fixed and free speeds it wrote gives
# the body area's force limit (to 1e-8, never above); with the stop drive the sweep root-finds again, and with
# the guides' friction only the free PFMD does (the fixed one, which has no guide, stays in proportion).
set -u
exe=${1:?usage: cli_linear_speed.sh PATH/TO/pfmd-explorer CASES_DIR}
cases=${2:?usage: cli_linear_speed.sh PATH/TO/pfmd-explorer CASES_DIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"
export PFMD_CASES=$cases

study() { # study DRIVE: the UR10e at 10.2 kg on the KOLROBOT's hand, fixed and free 12 kg, guides without friction
  cat <<YAML
name: linear_$1
options: {drive: $1}
vary:
  guide_friction: [0 N]
  guide_static_friction: [0 N]
campaigns:
  - robot: UR10e
    payloads_kg: [10.2]
    devices: [KOLROBOT]
    body_areas: [25]
    free_masses_kg: [12]
    speeds: {from_mm_s: 100, to_mm_s: 300, step_mm_s: 100}
YAML
}
for drive in passive stop; do
  study $drive >"$tmp/$drive.yaml"
  "$exe" sweep "$tmp/$drive.yaml" --output "$tmp/$drive" --no-charts >"$tmp/$drive.out" 2>&1
  check "the $drive sweep runs" "[[ $? -eq 0 ]]"
done
counts() { sed -nE 's/^([0-9]+) scenarios .*, ([0-9]+) simulations in all.*/\1 \2/p' "$tmp/$1.out"; }
# the stop drive trips at the worst phase of the controller's cycle: every output says what that means
check "stop drive: the caveat in stdout and summary.json (report.html: cli_report.sh)" \
  "grep -q '^caveat: stop drive: the stop trips at the worst phase' '$tmp/stop.out' &&
   python3 -c \"import json,sys; sys.exit(0 if 'worst phase' in json.load(open('$tmp/stop/summary.json'))['model_caveat'] else 1)\""
check "passive drive: no caveat" \
  "! grep -q '^caveat:' '$tmp/passive.out' && python3 -c \"import json,sys; sys.exit('model_caveat' in json.load(open('$tmp/passive/summary.json')))\""
read -r scenarios simulations < <(counts passive)
check "passive: one simulation per scenario, none for the searches ($scenarios scenarios, $simulations simulations)" \
  "[[ -n '$scenarios' && '$scenarios' == '$simulations' ]]"
read -r scenarios simulations < <(counts stop)
check "stop drive: root finding simulates beyond the grid ($scenarios scenarios, $simulations simulations)" \
  "[[ -n '$scenarios' && $simulations -gt $scenarios ]]"

# simulate at the fixed and free permissible speeds: the peak is the limit
limit=$(sqlite3 "$tmp/passive/results.sqlite" "SELECT force_limit_N FROM permissible_speeds WHERE method = 'fixed'")
for method in fixed free; do
  speed=$(python3 -c "import csv; print(next(r['permissible_speed_mm_s'] for r in csv.DictReader(open('$tmp/passive/permissible_speeds.csv')) if r['method'] == '$method'))")
  free=$([[ $method == free ]] && echo "--free-mass 12kg --guide-friction 0N --guide-static-friction 0N")
  "$exe" simulate --robot UR10e --payload 10.2kg --body-area 25 --device KOLROBOT --speed "${speed}mm/s" $free \
    --json >"$tmp/$method.json" 2>"$tmp/$method.err"
  check "$method at its permissible speed $speed mm/s: peak = the limit $limit N to 1e-8, not above" \
    "python3 -c \"import json,sys; p=json.load(open('$tmp/$method.json'))['peak_force_N']; sys.exit(0 if abs(p / $limit - 1) < 1e-8 and p <= $limit else 1)\""
done

# mixed: the guides' own friction (the KOLROBOT's 2 N static, 0.5 N sliding) makes the free PFMD nonlinear
# while the fixed one (no guide) stays linear: the fixed speed in proportion, the free one root-found
study passive | sed '/^vary:/,/guide_static_friction/d' | sed 's/name: linear_passive/name: mixed/' >"$tmp/mixed.yaml"
"$exe" sweep "$tmp/mixed.yaml" --output "$tmp/mixed" --no-charts >"$tmp/mixed.out" 2>&1
check "the mixed sweep runs" "[[ $? -eq 0 ]]"
read -r scenarios simulations < <(counts mixed)
check "mixed: the free search simulates beyond the grid ($scenarios scenarios, $simulations simulations)" \
  "[[ -n '$scenarios' && $simulations -gt $scenarios ]]"
for method in fixed free; do
  speed=$(python3 -c "import csv; print(next(r['permissible_speed_mm_s'] for r in csv.DictReader(open('$tmp/mixed/permissible_speeds.csv')) if r['method'] == '$method'))")
  free=$([[ $method == free ]] && echo "--free-mass 12kg")
  "$exe" simulate --robot UR10e --payload 10.2kg --body-area 25 --device KOLROBOT --speed "${speed}mm/s" $free \
    --json >"$tmp/mixed_$method.json" 2>"$tmp/mixed_$method.err"
  # fixed: exact (1e-8); free: the root finder's 0.5 mm/s below the crossing at most, never above
  tolerance=$([[ $method == fixed ]] && echo 1e-8 || python3 -c "print(2 * 0.5 / $speed)")
  check "mixed, $method at $speed mm/s: peak at most the limit $limit N, within $tolerance of it" \
    "python3 -c \"import json,sys; p=json.load(open('$tmp/mixed_$method.json'))['peak_force_N']; sys.exit(0 if abs(p / $limit - 1) < $tolerance and p <= $limit else 1)\""
done
finish
