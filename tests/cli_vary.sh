#!/usr/bin/env bash
# tests/cli_vary.sh PFMD_EXPLORER CASES_DIR: any model parameter as a grid dimension (issue 17, item 2).
# A study's `vary:` (top level and per campaign) puts each varied parameter into results.csv and
# permissible_speeds.csv as a column with its SI unit, changes the physics the expected way (a stiffer pad:
# a higher fixed peak, a lower permissible speed; another bumper mass, another peak), names the charts; a
# study's own materials file is used by `pad:` and its own robots file by `robot:`; a value that makes no
# sense is an error naming file and key.
set -u
exe=${1:?usage: cli_vary.sh PATH/TO/pfmd-explorer CASES_DIR}
cases=${2:?usage: cli_vary.sh PATH/TO/pfmd-explorer CASES_DIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"
export PFMD_CASES=$cases

mkdir -p "$tmp/studies/pads"
# a material file as `fit --material-out` writes one, beside the study (relative path)
cat >"$tmp/studies/pads/fitted.yaml" <<'YAML'
materials:
  - name: SH70-fitted
    shore_A: 70
    shore_tolerance_A: 5
    pad_law: kelvin-voigt
    stiffness_N_per_mm: 1234
    damping_N_s_per_m: 150
    illustrative: false
YAML
cat >"$tmp/studies/vary.yaml" <<'YAML'
name: vary_test
materials: [pads/fitted.yaml]
vary:
  pad_stiffness: [300 N/mm, 3000]     # a bare number is in N/mm, the option's unit
campaigns:
  - robot: UR10e
    payloads_kg: [10.2]
    devices: [KOLROBOT]
    body_areas: [8]
    free_masses_kg: [12]
    speeds: {from_mm_s: 100, to_mm_s: 600, step_mm_s: 100}
  - robot: UR10e
    payloads_kg: [10.2]
    devices: [KOLROBOT]
    body_areas: [25]
    pad: SH70-fitted
    fixed: true
    free: false
    vary:
      bumper_mass: [0.5 kg, 2 kg]     # the campaign's own: replaces nothing, adds a dimension
    speeds: {from_mm_s: 100, to_mm_s: 600, step_mm_s: 100}
YAML
"$exe" sweep "$tmp/studies/vary.yaml" --quiet --output "$tmp/out" >"$tmp/sweep.out" 2>&1
check "a study with vary: runs" "[[ $? -eq 0 ]]" "$(cat "$tmp/sweep.out")"
check "results.csv has the varied columns after free_mass_kg" \
  "head -1 '$tmp/out/results.csv' | grep -q '^robot,payload_kg,device,body_area,free_mass_kg,pad_stiffness_N_per_m,bumper_mass_kg,speed_mm_s,'"
check "permissible_speeds.csv too" \
  "head -1 '$tmp/out/permissible_speeds.csv' | grep -q '^robot,payload_kg,device,body_area,free_mass_kg,pad_stiffness_N_per_m,bumper_mass_kg,method,'"
python3 - "$tmp/out" >"$tmp/check.out" 2>&1 <<'PY'
import csv, json, sys
out = sys.argv[1]
speeds = list(csv.DictReader(open(out + "/permissible_speeds.csv")))
results = list(csv.DictReader(open(out + "/results.csv")))
def speed(area, method, k, mass="0", bumper=""):
    rows = [r for r in speeds if r["body_area"] == area and r["method"] == method and r["free_mass_kg"] == mass
            and r["pad_stiffness_N_per_m"] == k and r["bumper_mass_kg"] == bumper]
    assert len(rows) == 1, (area, method, k, rows)
    return float(rows[0]["permissible_speed_mm_s"])
def peak(area, speed_mm_s, k, bumper=""):
    rows = [r for r in results if r["body_area"] == area and r["free_mass_kg"] == "0" and abs(float(r["speed_mm_s"]) - float(speed_mm_s)) < 1e-6
            and r["pad_stiffness_N_per_m"] == k and r["bumper_mass_kg"] == bumper]
    assert len(rows) == 1, rows
    return float(rows[0]["peak_force_N"])
# the stiffer pad: higher fixed peak at every speed, lower fixed permissible speed
for v in ("100", "300", "600"):
    assert peak("8", v, "3000000") > peak("8", v, "300000"), v
assert speed("8", "fixed", "3000000") < speed("8", "fixed", "300000")
# each varied point has its free counterpart converted from its own fixed one
assert speed("8", "converted", "3000000", "12") != speed("8", "converted", "300000", "12")
# a grid point's columns are empty where a campaign does not vary the parameter
assert all(r["bumper_mass_kg"] == "" for r in speeds if r["body_area"] == "8")
# the campaign's own bumper_mass under the study's pad_stiffness: another bumper, another peak
for k in ("300000", "3000000"):
    assert abs(peak("25", "300", k, "2") / peak("25", "300", k, "0.5") - 1) > 1e-3, k
# the study's own material (d_D 150 N s/m) is what area 25 ran with, in the store's parameters too
conf = [c for c in json.load(open(out + "/summary.json"))["configurations"] if c["body_area"] == 25]
assert len(conf) == 4 and all(c["parameters"]["pad_damping_N_s_per_m"] == 150 for c in conf), conf
assert sorted(c["parameters"]["vary:bumper_mass_kg"] for c in conf) == [0.5, 0.5, 2, 2]
assert all(c["parameters"]["pad_damping_N_s_per_m"] == 132 for c in json.load(open(out + "/summary.json"))["configurations"]
           if c["body_area"] == 8), "area 8 keeps SH70"
print("ok")
PY
check "the varied values change the physics as expected and the study's material is used" \
  "grep -qx ok '$tmp/check.out' || { cat '$tmp/check.out'; false; }"
check "the charts are named by the grid point" \
  "ls '$tmp/out/charts' | grep -q '^force_speed_UR10e_10.2kg_KOLROBOT_area8_pad_stiffness_N_per_m3e06_free12kg.svg$'"
check "report.html names the grid point in each set-up's heading, in the option's unit as the study gives it" \
  "grep -q '<h3>UR10e 10.2 kg, KOLROBOT, sternum (area 8: 25 N/mm + SH70); pad_stiffness 3000 N/mm</h3>' '$tmp/out/report.html' &&
   grep -q 'pad_stiffness 300 N/mm, bumper_mass 0.5 kg</h3>' '$tmp/out/report.html'"
check "a chart's title names the grid point in N/mm" \
  "grep -q 'pad_stiffness 300 N/mm' '$tmp/out/charts/force_speed_UR10e_10.2kg_KOLROBOT_area8_pad_stiffness_N_per_m300000_free12kg.svg' &&
   ! grep -q 'N/m<' '$tmp/out/charts/force_speed_UR10e_10.2kg_KOLROBOT_area8_pad_stiffness_N_per_m300000_free12kg.svg'"
# the same study again: every result comes from the store (the identities are stable)
"$exe" sweep "$tmp/studies/vary.yaml" --quiet --output "$tmp/out" >"$tmp/again.out" 2>&1
check "a rerun takes every scenario from the store" "grep -q '(0 simulated now' '$tmp/again.out'" "$(cat "$tmp/again.out")"

# values that make no sense: clear errors with the file, line and key, status 2
bad() { # $1: what, $2: vary line, $3: extra campaign lines, $4: expected text
  printf 'name: bad\nvary:\n  %s\ncampaigns:\n  - robot: UR10e\n    payloads_kg: [10.2]\n    devices: [KOLROBOT]\n    body_areas: [8]\n    speeds: {from_mm_s: 100, to_mm_s: 200, step_mm_s: 100}\n%s' \
    "$2" "$3" >"$tmp/bad.yaml"
  "$exe" sweep "$tmp/bad.yaml" --quiet --output "$tmp/bad" >"$tmp/bad.out" 2>&1
  local rc=$?
  printf '%s\n' "$4" >"$tmp/want"
  check "$1: status 2 and the message" "[[ $rc -eq 2 ]] && grep -qF -f '$tmp/want' '$tmp/bad.out' && grep -qF 'bad.yaml:3:' '$tmp/bad.out'"
}
bad "guide friction on a fixed PFMD only" "guide_friction: [0 N, 5 N]" "    free: false
" "vary: guide_friction makes no sense here: the campaign runs only a fixed PFMD"
bad "pad_exponent on a Kelvin-Voigt pad" "pad_exponent: [1.5]" "" "pad_exponent makes no sense here: body area 8's pad SH70 is Kelvin-Voigt"
bad "a value of the wrong kind" "pad_stiffness: [3 kg]" "" "vary: pad_stiffness: expected a stiffness"
bad "a misspelt name" "pad_stifness: [900]" "" "did you mean 'pad_stiffness'"
bad "a negative value" "spring: [-25]" "" "vary: spring: must be greater than zero"
bad "a value listed twice" "spring: [25, 25 N/mm]" "" "is listed twice"
bad "the stop's parameters with a passive drive" "reaction_time: [10 ms]" "" "the study's drive is passive"

# a study's own robots file (`robots:`, relative to the study): a robot of its own beside the case files'
# ones - here the UR10e with a stiffer joint under another name
awk '/^  - name: UR10e$/{on=1} /^  - name: M0607/{on=0} on' "$cases/robots.yaml" |
  sed 's/name: UR10e$/name: UR10e-stiff/; /aliases:/d; s/joint_stiffness_N_per_mm: 246 /joint_stiffness_N_per_mm: 600 /' \
  >"$tmp/ur10e.yaml"
mkdir -p "$tmp/studies/robots"
{ echo "robots:"; cat "$tmp/ur10e.yaml"; } >"$tmp/studies/robots/stiff.yaml"
campaign() { # $1: robot
  printf '  - robot: %s\n    payloads_kg: [10.2]\n    devices: [KOLROBOT]\n    body_areas: [8]\n    free_masses_kg: [17.1]\n    speeds: {from_mm_s: 100, to_mm_s: 600, step_mm_s: 100}\n' "$1"
}
{ printf 'name: robots_test\nrobots: robots/stiff.yaml\ncampaigns:\n'; campaign UR10e-stiff; campaign UR10e; } \
  >"$tmp/studies/robots.yaml"
"$exe" sweep "$tmp/studies/robots.yaml" --quiet --no-charts --output "$tmp/robots" >"$tmp/robots.out" 2>&1
check "a study with its own robots file runs" "[[ $? -eq 0 ]]" "$(cat "$tmp/robots.out")"
python3 - "$tmp/robots" >"$tmp/robots.check" 2>&1 <<'PY'
import csv, json, sys
out = sys.argv[1]
conf = {(c["robot"], c["free_mass_kg"]): c["parameters"] for c in json.load(open(out + "/summary.json"))["configurations"]}
assert conf[("UR10e-stiff", 0)]["joint_stiffness_N_per_m"] == 600000, conf
assert conf[("UR10e", 0)]["joint_stiffness_N_per_m"] == 246000, conf
assert conf[("UR10e-stiff", 0)]["link_mass_kg"] == conf[("UR10e", 0)]["link_mass_kg"]
speed = {(r["robot"], r["method"]): float(r["permissible_speed_mm_s"])
         for r in csv.DictReader(open(out + "/permissible_speeds.csv"))}
# the stiffer joint couples the drive mass harder: a higher fixed peak, a lower permissible speed
assert speed[("UR10e-stiff", "fixed")] < speed[("UR10e", "fixed")], speed
print("ok")
PY
check "the study's robot is the one that ran (c_T 600 N/mm), the case files' UR10e beside it" \
  "grep -qx ok '$tmp/robots.check' || { cat '$tmp/robots.check'; false; }"
masses=$(python3 -c "print(', '.join(str(3 + i / 2) for i in range(65)))")
{ printf 'name: big\ncampaigns:\n'; campaign UR10e | sed "s/free_masses_kg: \[17.1\]/free_masses_kg: [$masses]/"; } \
  >"$tmp/studies/big.yaml"
"$exe" sweep "$tmp/studies/big.yaml" --quiet --output "$tmp/big" >"$tmp/big.out" 2>&1
check "65 free masses: status 2, at most 64 (the charts and maps hold that many)" \
  "[[ $? -eq 2 ]] && grep -q 'big.yaml:7:.*at most 64 free masses (got 65)' '$tmp/big.out'" "$(cat "$tmp/big.out")"
{ printf 'name: r\nrobots: robots/missing.yaml\ncampaigns:\n'; campaign UR10e; } >"$tmp/studies/missing.yaml"
"$exe" sweep "$tmp/studies/missing.yaml" --quiet --output "$tmp/missing" >"$tmp/missing.out" 2>&1
check "a robots file that does not exist: status 2 naming it" \
  "[[ $? -eq 2 ]] && grep -q 'robots/missing.yaml' '$tmp/missing.out'" "$(cat "$tmp/missing.out")"
sed 's/robots: robots\/missing.yaml/robots: robots\/stiff.yaml/; s/robot: UR10e$/robot: UR10e-stif/' \
  "$tmp/studies/missing.yaml" >"$tmp/studies/misspelt.yaml"
"$exe" sweep "$tmp/studies/misspelt.yaml" --quiet --output "$tmp/misspelt" >"$tmp/misspelt.out" 2>&1
check "a misspelt robot of the study's own file: the suggestion names it" \
  "[[ $? -eq 2 ]] && grep -qF \"did you mean 'UR10e-stiff'\" '$tmp/misspelt.out'" "$(cat "$tmp/misspelt.out")"
finish
