#!/usr/bin/env bash
# tests/cli_linear_speed.sh PFMD_EXPLORER CASES_DIR: a sweep whose model is linear in the speed (passive
# drive, Kelvin-Voigt pad, frictionless guides: physics/linearity.h) finds its permissible speeds without
# root finding - no simulation beyond the grid's - and `simulate` at the fixed and free speeds it wrote gives
# the body area's force limit (to 1e-8, never above); with the stop drive the sweep root-finds again.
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
finish
