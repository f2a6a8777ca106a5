#!/usr/bin/env bash
# tests/cli_urdf.sh PFMD_EXPLORER SOURCE_DIR: `pfmd-explorer mass --urdf` end to end (issue 21). Bad URDFs and
# bad option sets exit 2 with one stderr line saying what is wrong; the UR10e's URDF gives the DH robot's
# masses (rotors aside); the Panda's flange is where Franka's DH table puts it.
set -u
exe=${1:?usage: cli_urdf.sh PATH/TO/pfmd-explorer SOURCE_DIR}
src=${2:?usage: cli_urdf.sh PATH/TO/pfmd-explorer SOURCE_DIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"

ur10e=$src/tests/urdf/ur10e.urdf
panda=$src/cases/robots/panda.urdf
ready=0,-45,0,-135,0,90,45deg
seed=-90,-120,-126,67,90,0deg

# a URDF around one link t hanging from base b by joint j; $1 goes into t's <inertial>, $2 replaces the joint
urdf() {
  local inertial=${1:-<mass value=\'1\'/><inertia ixx=\'1\' iyy=\'1\' izz=\'1\' ixy=\'0\' ixz=\'0\' iyz=\'0\'/>}
  local joint=${2:-"<joint name='j' type='revolute'><parent link='b'/><child link='t'/></joint>"}
  echo "<robot name='r'><link name='b'/><link name='t'><inertial>$inertial</inertial></link>$joint</robot>"
}
printf 'not <xml' >"$tmp/not_xml.urdf"
urdf "<inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/>" >"$tmp/no_mass.urdf"
urdf "<mass value='1'/><inertia ixx='-1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/>" >"$tmp/negative.urdf"
urdf "<mass value='1'/><inertia ixx='1' iyy='1' izz='1' ixy='5' ixz='0' iyz='0'/>" >"$tmp/not_pd.urdf"
urdf "<mass value='2 kg'/><inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/>" >"$tmp/units.urdf"
urdf "" "<joint name='j' type='floating'><parent link='b'/><child link='t'/></joint>" >"$tmp/floating.urdf"
urdf "" "<joint name='j' type='revolute'><parent link='b'/><child link='t'/><mimic joint='k'/></joint>" >"$tmp/mimic.urdf"
urdf "" "<joint name='j' type='revolute'><parent link='b'/><child link='t'/></joint><joint name='k' type='fixed'><parent link='b'/><child link='t'/></joint>" >"$tmp/closed.urdf"

expect_error "not well-formed XML" mass --urdf "$tmp/not_xml.urdf" --base b --tool t --joints 0
expect_error "link 't': <inertial> has no <mass>" mass --urdf "$tmp/no_mass.urdf" --base b --tool t --joints 0
expect_error "the inertia tensor is not a rigid body's" mass --urdf "$tmp/negative.urdf" --base b --tool t --joints 0
expect_error "positive semi-definite" mass --urdf "$tmp/not_pd.urdf" --base b --tool t --joints 0
expect_error "without units" mass --urdf "$tmp/units.urdf" --base b --tool t --joints 0
expect_error "floating joints are not supported" mass --urdf "$tmp/floating.urdf" --base b --tool t --joints 0
expect_error "<mimic> joints are not supported" mass --urdf "$tmp/mimic.urdf" --base b --tool t --joints 0
expect_error "a closed chain" mass --urdf "$tmp/closed.urdf" --base b --tool t --joints 0
expect_error "tool link 'panda_link0' is not below base link 'panda_link8'" \
  mass --urdf "$panda" --base panda_link8 --tool panda_link0 --joints $ready
expect_error "no link 'hand' (the tool link)" mass --urdf "$panda" --base panda_link0 --tool hand --joints $ready
expect_error "cannot open" mass --urdf "$tmp/missing.urdf" --base b --tool t --joints 0
expect_error "not a regular file" mass --urdf /dev/zero --base b --tool t --joints 0
expect_error "outside its URDF limits" mass --urdf "$panda" --base panda_link0 --tool panda_link8 --joints 0,0,0,0,0,0,0
expect_error "--joints: expected 7 comma-separated" mass --urdf "$panda" --base panda_link0 --tool panda_link8 --joints $seed
expect_error "--urdf needs --base LINK and --tool LINK" mass --urdf "$panda" --joints $ready
expect_error "--urdf needs --joints" mass --urdf "$panda" --base panda_link0 --tool panda_link8
expect_error "give --robot NAME or --urdf FILE, not both" mass --robot UR10e --urdf "$panda" --base a --tool b --joints 0
expect_error "--base and --tool go with --urdf" mass --robot UR10e --payload 1 --base panda_link0

# The UR10e from its URDF: the DH robot's m_L (no rotors in a URDF: m_R = m_L, m_D = 0) and contact point.
"$exe" mass --robot UR10e --payload 3.6 --json >"$tmp/dh.json" 2>"$tmp/err" || fail "mass --robot UR10e: $(cat "$tmp/err")"
if "$exe" mass --urdf "$ur10e" --base base_link --tool flange --joints $seed --payload 3.6 --offset 0,0,50mm --json \
  >"$tmp/urdf.json" 2>"$tmp/err"; then
  if python3 -c '
import json, sys
dh, u = (json.load(open(p)) for p in sys.argv[1:])
assert abs(u["link_mass_kg"] / dh["link_mass_kg"] - 1) < 1e-9, (u["link_mass_kg"], dh["link_mass_kg"])
assert u["drive_mass_kg"] == 0 and u["apparent_mass_kg"] == u["link_mass_kg"], u
assert all(abs(a - b) < 1e-12 for a, b in zip(u["contact_point_m"], dh["contact_point_m"])), u
assert u["joint_names"] == ["joint%d" % i for i in range(1, 7)] and u["merged_links"] == 2, u
assert abs(u["moving_mass_kg"] - 29.104) < 1e-9 and u["rotor_inertia_basis"] is None, u
' "$tmp/dh.json" "$tmp/urdf.json"; then pass; else fail "UR10e URDF vs DH: $(cat "$tmp/urdf.json")"; fi
else
  fail "mass --urdf ur10e: $(cat "$tmp/err")"
fi

# The Panda with joint 4 at -0.0698 rad (its upper limit), the others 0: the flange turns about joint 4's axis
# (base -y, through (0.0825, 0, 0.649) m) from (0.088, 0, 0.926) m, the point Franka's DH table gives at 0.
check_json '(lambda p, t: abs(d["contact_point_m"][0] - 0.0825 - 0.0055 * math.cos(p) - 0.277 * math.sin(p)) < 1e-12 and abs(d["contact_point_m"][2] - 0.649 + 0.0055 * math.sin(p) - 0.277 * math.cos(p)) < 1e-12 and abs(t[2] + math.cos(p)) < 1e-12)(0.0698, d["tool_axis"])' \
  mass --urdf "$panda" --base panda_link0 --tool panda_link8 --joints 0,0,0,-0.0698,0,0,0rad --json
# The robots.yaml Panda (its URDF, rotor inertias none) gives the same m_L as mass --urdf with its offset.
check_json 'abs(d["link_mass_kg"] - 4.3332) < 1e-3 and d["robot"] == "Panda" and len(d["joints_deg"]) == 7' \
  mass --robot Panda --payload 1 --json --cases "$src/cases"
# The table says where the robot comes from and that a URDF holds no rotor inertias.
if "$exe" mass --urdf "$panda" --base panda_link0 --tool panda_link8 --joints $ready >"$tmp/out" 2>&1; then
  check "table names the URDF chain" 'grep -q "7 joints from panda_link0 to panda_link8" "$tmp/out"'
  check "table says m_D = 0 for a URDF" 'grep -q "a URDF holds none: m_D = 0" "$tmp/out"'
else
  fail "mass --urdf panda: $(cat "$tmp/out")"
fi

finish
