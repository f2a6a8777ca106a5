#!/usr/bin/env bash
# tests/cli_payload.sh PFMD_EXPLORER CASES_DIR: any payload (issue 17, item 1). For a payload robots.yaml
# does not pin (UR10e 5 kg) `mass`, `simulate --robot` and `sweep` agree on m_L, m_D and c_T and say they
# come from the kinematics; a pinned payload (6.9 kg) keeps the table's values in all three; a payload above
# the rated one is computed and flagged; a c_T given on the command line is said to be; negative payloads exit 2.
set -u
exe=${1:?usage: cli_payload.sh PATH/TO/pfmd-explorer CASES_DIR}
cases=${2:?usage: cli_payload.sh PATH/TO/pfmd-explorer CASES_DIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"
export PFMD_CASES=$cases

# m_L, m_D [kg] and c_T [N/mm] as "m_L m_D c_T source" from each command
from_mass() { "$exe" mass --robot UR10e --payload "$1" --json | python3 -c "import json,sys
t=json.load(sys.stdin)['two_mass']; print(t['link_mass_kg'], t['drive_mass_kg'], t['joint_stiffness_N_per_mm'], t['masses_source'])"; }
from_simulate() { "$exe" simulate --robot UR10e --payload "$1" --speed 200mm/s --json 2>/dev/null | python3 -c "import json,sys
d=json.load(sys.stdin); print(d['link_mass_kg'], d['drive_mass_kg'], d['joint_stiffness_N_per_mm'], d['masses_source'])"; }
from_sweep() { python3 -c "import json,sys
d=json.load(open('$tmp/sweep/summary.json'))
c=[c for c in d['configurations'] if c['payload_kg']==$1][0]['parameters']
p=[p for p in d.get('computed_payloads', []) if p['payload_kg']==$1]
print(c['link_mass_kg'], c['drive_mass_kg'], c['joint_stiffness_N_per_m']/1e3, 'kinematics' if p else 'pinned')"; }

cat >"$tmp/study.yaml" <<'YAML'
name: any_payload
campaigns:
  - robot: UR10e
    payloads_kg: [5, 6.9, 12.5]
    devices: [KOLROBOT]
    body_areas: [8]
    fixed: true
    free: false
    speeds: {from_mm_s: 100, to_mm_s: 200, step_mm_s: 100}
YAML
"$exe" sweep "$tmp/study.yaml" --no-charts --quiet --output "$tmp/sweep" >"$tmp/sweep.out" 2>&1
check "a study with payloads_kg [5, 6.9, 12.5] on a UR10e runs" "[[ $? -eq 0 ]]"
check "the sweep says which payloads come from the kinematics" \
  "grep -q 'note: 2 payloads of UR10e are not pinned in robots.yaml' '$tmp/sweep.out'"
check "the sweep warns above the rated payload" \
  "grep -q 'warning: 1 computed payloads of UR10e exceed its rated payload of 10 kg (up to 12.5 kg, 125 %)' '$tmp/sweep.out'"
check "summary.json lists the computed payloads, 12.5 kg above the rated one" \
  "python3 -c \"import json; d=json.load(open('$tmp/sweep/summary.json')); \
assert [(p['payload_kg'], p['above_rated_payload']) for p in d['computed_payloads']] == [(5, False), (12.5, True)]\""

for payload in 5 6.9 12.5; do
  m=$(from_mass $payload) s=$(from_simulate $payload) w=$(from_sweep $payload)
  same=$(python3 -c "
a, b, c = ('$m'.split(), '$s'.split(), '$w'.split())
print(int(all(abs(float(x) - float(y)) <= 1e-9 * max(1.0, abs(float(x))) for x, y in zip(a[:3] + a[:3], b[:3] + c[:3]))
          and a[3] == b[3] == c[3]))")
  check "mass, simulate and sweep agree at $payload kg (mass: $m; simulate: $s; sweep: $w)" "[[ $same == 1 ]]"
done
check "5 kg is computed from the kinematics" "[[ '$(from_mass 5)' == *kinematics ]]"
check "6.9 kg keeps the pinned 12.19 kg, 12.93 kg, 246 N/mm" "[[ '$(from_mass 6.9)' == '12.19 12.93 246 pinned' ]]"
# mass says in words which m_D the sweep uses beside Khatib's pure one
"$exe" mass --robot UR10e --payload 5 >"$tmp/mass.txt"
check "mass prints Khatib's pure m_D and the calibrated one the sweep uses" \
  "grep -q 'rotor inertias x 5.383, the calibrated factor' '$tmp/mass.txt' && grep -q 'with them as given' '$tmp/mass.txt'"
check_json "d['two_mass']['payload_above_rated'] and d['two_mass']['masses_source'] == 'kinematics'" \
  mass --robot UR10e --payload 12.5 --json
"$exe" simulate --robot UR10e --payload 12.5 --speed 200mm/s >/dev/null 2>"$tmp/err"
check "simulate warns above the rated payload" "grep -q 'exceeds UR10e.s rated payload of 10 kg (125 %)' '$tmp/err'"
check_json "d['masses_source'] == 'pinned; c_T from --joint-stiffness' and d['joint_stiffness_N_per_mm'] == 100" \
  simulate --robot UR10e --payload 6.9 --speed 200mm/s --joint-stiffness 100 --json
expect_error "--robot: takes m_L and m_D from cases/robots.yaml" simulate --robot UR10e --payload 6.9 --link-mass 3
expect_error "--payload: a payload must be >= 0 kg, not -1 kg" simulate --robot UR10e --payload -1kg
expect_error "--payload: must be >= 0" mass --robot UR10e --payload -1
finish
