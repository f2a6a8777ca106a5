#!/usr/bin/env bash
# tests/cli_matrix.sh EXE: the bad-input matrix — malformed files and argument combinations for every
# command (simulate, convert, limits, sweep, init, chart, sensitivity, mass, fit, synth, help and unknown
# commands), each with its expected exit status and a fragment of its one-line message. What
# cli_bad_input.sh, cli_convert.sh, cli_sweep.sh and cli_fit.sh check already is not repeated here;
# file-system faults are cli_faults.sh's.
#
# A row is "STATUS|FRAGMENT|ARGUMENTS": ARGUMENTS split on spaces; @T@ is the scratch folder, @EMPTY@ an
# empty argument, @NONE@ no argument at all. The command must exit with STATUS and print exactly one line
# on stderr containing FRAGMENT (fixed string), and nothing half-written: no *.tmp.* file.
set -u
exe=${1:?usage: cli_matrix.sh PATH/TO/pfmd-explorer}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"

# ---- malformed files ----------------------------------------------------------------------------
T=$tmp
printf 'time_s,force_N\n0,0\n0.001,10\n0.002,20\n0.003,5\n0.004,0\n' >"$T/good.csv"
printf '\xff\xfet\x00i\x00m\x00e\x00\n\x00' >"$T/utf16.csv"
printf 'time_s,force_N\n0,1\n0.001,\x002\n0.002,1\n' >"$T/nul.csv"
printf 'time_s,force_N\r0,1\r0.001,2\r' >"$T/cr.csv"
printf 'time_s,force_N\n0,1\n0.001,2\n0.001,3\n' >"$T/dup.csv"
printf 'time_s,force_N\n0,1\n0.002,2\n0.001,3\n' >"$T/order.csv"
printf 'time_s,force_N\n0,1\n0.001,nan\n' >"$T/nan.csv"
printf 'time_s,force_N\n0,1\n0.001,1e999\n' >"$T/inf.csv"
printf 'time_s,force_N\n0,1\n1.#INF,2\n' >"$T/winf.csv"
printf 'a,b\n0,1\n1,2\n' >"$T/words.csv"
printf '0,1\n0.001,2\n0.002,1\n' >"$T/headerless.csv"
printf '0,1\n0.001,2\n' >"$T/two.csv"
printf 'time [min],force_N\n0,1\n1,2\n' >"$T/badunit.csv"
printf 'time_s,force [lbf]\n0,1\n1,2\n' >"$T/lbf.csv"
printf 'time_s,force_N\n' >"$T/headeronly.csv"
printf '# only a comment\n\n' >"$T/comments.csv"
: >"$T/empty.csv"
printf 'time_s\n0\n1\n' >"$T/onecol.csv"
printf 'time_s,force_N\n0,1\n1\n' >"$T/short.csv"
printf 'time_s,force_N,F2\n0,1,1\n1,2,2\n' >"$T/ambiguous.csv"
printf 'time_s,force_N\n0,0\n0.001,0\n0.002,0\n0.003,0\n' >"$T/zero.csv"
printf 'time_s,force_N\n0,-5\n0.001,-10\n0.002,-3\n' >"$T/negative.csv"
printf 'time_s,force_N\n0,1\n0.001,12.5.3\n' >"$T/twodots.csv"
printf 'time_s;force_N\n0;1\n0,001;1 000\n' >"$T/thousands.csv"
mkdir -p "$T/folder.csv"

campaign='{robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}'
study() { printf '%s\n' "$2" >"$T/$1.yaml"; }
study broken "name: x
campaigns: [ {robot: UR10e"
study twodocs "name: x
campaigns:
  - $campaign}
---
name: y"
study notmap "- a
- b"
study noname "campaigns:
  - $campaign}"
study nocampaigns "name: x
campaigns: []"
study robot "name: x
campaigns:
  - {robot: UR10, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}}"
study payload "name: x
campaigns:
  - {robot: UR10e, payloads_kg: [-5], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}}"
study device "name: x
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}}"
study area "name: x
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [30], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}}"
study twice "name: x
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT, kolrobot], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}}"
study nothing "name: x
campaigns:
  - $campaign, fixed: false, free: false}"
study bumper "name: x
campaigns:
  - $campaign, free_masses_kg: [0.05]}"
study masses "name: x
campaigns:
  - $campaign, masses: guess}"
study onset "name: x
options: {onset_fraction: 0.9}
campaigns:
  - $campaign}"
study dt "name: x
options: {dt_s: -1}
campaigns:
  - $campaign}"
study drive "name: x
options: {drive: go}
campaigns:
  - $campaign}"
study tracekind "name: x
options: {trace: camera}
campaigns:
  - $campaign}"
study speedword "name: x
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: fast, to_mm_s: 100, step_mm_s: 50}}"
study nospeeds "name: x
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8]}"
study toofast "name: x
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 1e300, step_mm_s: 50}}"
study finestep "name: x
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 1, to_mm_s: 100000, step_mm_s: 0.001}}"
study multiline 'name: x
campaigns:
  - {robot: "UR\n10e", payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}}'
printf 'name: x\n\tcampaigns: []\n' >"$T/tab.yaml"
printf 'name: "x\xff"\ncampaigns: []\n' >"$T/latin1.yaml"
: >"$T/empty.yaml"

# cases/ folders: missing, and with a broken or schema-breaking file
mkdir -p "$T/nocases" "$T/badcases" "$T/keycases"
src_cases=$(cd "$(dirname "$0")/.." && pwd)/cases
cp -r "$src_cases/." "$T/badcases/" && printf 'regions: [\n' >"$T/badcases/body_areas.yaml"
cp -r "$src_cases/." "$T/keycases/" && printf 'colour: red\n' >>"$T/keycases/devices.yaml"

# results stores for chart: an empty file, and a real store whose runs were deleted
: >"$T/empty.sqlite"
cat >"$T/tiny.yaml" <<EOF
name: tiny
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8],
     speeds: {from_mm_s: 100, to_mm_s: 200, step_mm_s: 100}, fixed: true, free: false}
EOF
"$exe" sweep "$T/tiny.yaml" --output "$T/norun" --threads 1 --quiet --no-charts >/dev/null 2>&1 &&
  sqlite3 "$T/norun/results.sqlite" "pragma foreign_keys = on; delete from runs" 2>/dev/null || echo "note: no store without runs (sqlite3?)"

# ---- the matrix -----------------------------------------------------------------------------------
rows=(
  # help and unknown commands
  "2|no command given|@NONE@"
  "2|unknown command '--bogus'|--bogus"
  "2|unknown command 'Sweep'|Sweep"
  "2|help: unknown command 'nope'|help nope"

  # simulate (options: cli_bad_input.sh; cases by name: cli_convert.sh)
  "2|--speed: expected a speed such as 300mm/s, not '300mm/s*2' (a number inside the unit|simulate --speed 300mm/s*2"
  "2|a number inside the unit 'mm/s·2'|simulate --speed 300mm/s·2"
  "2|(not a finite decimal number)|simulate --speed 1e400"
  "2|below 100 m/s|simulate --speed 99999m/s"
  "2|(junk after the number)|simulate --speed 300,5mm/s"
  "2|(unknown unit 'blorps')|simulate --speed 3blorps"
  "2|--body-area: expected an ISO/TS 15066 body area ID 1..29, not 'abc'|simulate --body-area abc"
  "2|--trace: empty file name|simulate --trace @EMPTY@"
  "2|--chart: empty file name|simulate --chart @EMPTY@"
  "2|needs more than 1e8 steps|simulate --dt 1e-12"
  "1|cannot open the cases directory|simulate --cases @T@/missing --body-area 8"
  "1|body_areas.yaml: cannot open|simulate --cases @T@/nocases --device PRMS"
  "1|body_areas.yaml:2:1: not valid YAML|simulate --cases @T@/badcases --body-area 8"
  "1|devices.yaml:|simulate --cases @T@/keycases --device PRMS"

  # convert: malformed trace files (cli_convert.sh: missing file, one sample, text cell)
  "2|utf16.csv:1: the file is UTF-16 text|convert @T@/utf16.csv --speed 300 --free-mass 10"
  "2|nul.csv:3: NUL byte in the line|convert @T@/nul.csv --speed 300 --free-mass 10"
  "2|cr.csv:1: carriage return inside the line|convert @T@/cr.csv --speed 300 --free-mass 10"
  "2|dup.csv:4: duplicate time '0.001'|convert @T@/dup.csv --speed 300 --free-mass 10"
  "2|order.csv:4: time not increasing|convert @T@/order.csv --speed 300 --free-mass 10"
  "2|nan.csv:3: 'nan' in column 'force_N' (force) is not a finite number|convert @T@/nan.csv --speed 300 --free-mass 10"
  "2|inf.csv:3: '1e999' in column 'force_N' (force) is not a finite number|convert @T@/inf.csv --speed 300 --free-mass 10"
  "2|winf.csv:3: '1.#INF'|convert @T@/winf.csv --speed 300 --free-mass 10"
  "2|words.csv:1: no time column recognised|convert @T@/words.csv --speed 300 --free-mass 10"
  "2|headerless.csv:1: no header naming the columns|convert @T@/headerless.csv --speed 300 --free-mass 10"
  "2|a trace needs at least 3 samples (got 2)|convert @T@/two.csv --speed 300 --free-mass 10 --time-column 1 --force-column 2"
  "2|badunit.csv:1: unknown time unit 'min'|convert @T@/badunit.csv --speed 300 --free-mass 10"
  "2|lbf.csv:1: unknown force unit 'lbf'|convert @T@/lbf.csv --speed 300 --free-mass 10"
  "2|headeronly.csv:1: no data rows after the header|convert @T@/headeronly.csv --speed 300 --free-mass 10"
  "2|comments.csv:2: empty file: only blank or comment lines|convert @T@/comments.csv --speed 300 --free-mass 10"
  "2|empty.csv:0: empty file|convert @T@/empty.csv --speed 300 --free-mass 10"
  "2|onecol.csv:1: one column only|convert @T@/onecol.csv --speed 300 --free-mass 10"
  "2|short.csv:3: missing cell|convert @T@/short.csv --speed 300 --free-mass 10"
  "2|ambiguous.csv:1: ambiguous header: 2 force columns|convert @T@/ambiguous.csv --speed 300 --free-mass 10"
  "2|twodots.csv:3: not a number in column 'force_N'|convert @T@/twodots.csv --speed 300 --free-mass 10"
  "2|thousands.csv:3: not a number|convert @T@/thousands.csv --speed 300 --free-mass 10"
  "2|the trace has no positive force|convert @T@/zero.csv --speed 300 --free-mass 10"
  "2|the trace has no positive force|convert @T@/negative.csv --speed 300 --free-mass 10"
  "2|folder.csv:0: cannot read: Is a directory|convert @T@/folder.csv --speed 300 --free-mass 10"
  "2|--time-column 0: columns are numbered from 1|convert @T@/good.csv --speed 300 --free-mass 10 --time-column 0"
  "2|--time-column 'nope': no such column in the header|convert @T@/good.csv --speed 300 --free-mass 10 --time-column nope"
  "2|--force-column 9|convert @T@/good.csv --speed 300 --free-mass 10 --force-column 9"
  "2|time and force are the same column|convert @T@/good.csv --speed 300 --free-mass 10 --time-column 1 --force-column 1"
  "2|--speed: must be positive, not '0'|convert @T@/good.csv --speed 0 --free-mass 10"
  "2|--mass-uncertainty: must be zero or positive|convert @T@/good.csv --speed 300 --free-mass 10 --mass-uncertainty -1kg"
  "2|--limit: must be positive|convert @T@/good.csv --speed 300 --free-mass 10 --limit -5N"
  "2|--chart: missing value|convert @T@/good.csv --speed 300 --free-mass 10 --chart"
  "1|body_areas.yaml:2:1: not valid YAML|convert @T@/good.csv --speed 300 --body-area 8 --cases @T@/badcases"

  # limits (cli_convert.sh: unknown robot, --robot without --payload, --body-area 30, --robot-mass 0)
  "2|--payload: must be positive|limits --robot UR10e --payload -1"
  "2|--robot-mass and --robot exclude each other|limits --robot-mass 10 --robot UR10e --payload 10.2"
  "2|unexpected argument 'extra'|limits --body-area 8 extra"
  "2|unknown option '--bogus'|limits --json --bogus"
  "2|--robot-mass: expected a mass|limits --robot-mass 10mm"
  "1|cannot open the cases directory|limits --cases @T@/missing"
  "1|body_areas.yaml:2:1: not valid YAML|limits --cases @T@/badcases"

  # sweep: malformed studies (cli_sweep.sh: unknown key, empty range, step 0, negative mass, no study, --threads 0)
  "2|one study at a time|sweep a.yaml b.yaml"
  "2|--output: missing value|sweep --output"
  "2|unknown option '--bogus'|sweep --bogus"
  "2|--threads: expected a whole number from 1 to 1024, not 'abc'|sweep --threads abc"
  "2|--threads: expected a whole number from 1 to 1024, not '2000'|sweep --threads 2000"
  "2|empty.yaml:1:1: empty file: expected a YAML mapping|sweep @T@/empty.yaml"
  "2|broken.yaml:3:1: not valid YAML|sweep @T@/broken.yaml"
  "2|tab.yaml:2:1: not valid YAML: found a tab character|sweep @T@/tab.yaml"
  "2|latin1.yaml:1:9: not valid YAML: invalid leading UTF-8 octet|sweep @T@/latin1.yaml"
  "2|twodocs.yaml:5:1: a second YAML document|sweep @T@/twodocs.yaml"
  "2|notmap.yaml:1:1: expected a mapping (key: value) for the study file, not a list|sweep @T@/notmap.yaml"
  "2|noname.yaml:1:1: missing key 'name' in the study file|sweep @T@/noname.yaml"
  "2|nocampaigns.yaml:2:12: 'campaigns' must list at least one item|sweep @T@/nocampaigns.yaml"
  "2|robot.yaml:3:13: unknown robot 'UR10'; did you mean|sweep @T@/robot.yaml"
  "2|payload.yaml:3:34: 'payloads_kg' must be >= 0 (got -5)|sweep @T@/payload.yaml"
  "2|device.yaml:3:51: unknown device 'KOLROBT'; did you mean 'KOLROBOT'?|sweep @T@/device.yaml"
  "2|area.yaml:3:75: 'body_areas' must lie in [1, 29] (got 30)|sweep @T@/area.yaml"
  "2|twice.yaml:3:61: device KOLROBOT is listed twice|sweep @T@/twice.yaml"
  "2|nothing.yaml:3:5: the campaign runs nothing|sweep @T@/nothing.yaml"
  "2|free mass 0.05 kg must exceed KOLROBOT's bumper mass|sweep @T@/bumper.yaml"
  "2|unknown masses 'guess' (allowed: table, kinematics)|sweep @T@/masses.yaml"
  "2|onset.yaml:2:27: 'onset_fraction' must lie in [0, 0.5] (got 0.9)|sweep @T@/onset.yaml"
  "2|dt.yaml:2:17: 'dt_s' must be > 0 (got -1)|sweep @T@/dt.yaml"
  "2|unknown drive 'go' (allowed: passive, stop)|sweep @T@/drive.yaml"
  "2|unknown trace 'camera'|sweep @T@/tracekind.yaml"
  "2|expected a number for 'from_mm_s', not 'fast'|sweep @T@/speedword.yaml"
  "2|missing key 'speeds'|sweep @T@/nospeeds.yaml"
  "2|'to_mm_s' must lie in (0, 100000] (got 1e+300)|sweep @T@/toofast.yaml"
  "2|'step_mm_s' (0.001) gives 1e+08 speeds from 1 to 100000 mm/s; at most 1000000 per campaign|sweep @T@/finestep.yaml"
  "2|unknown robot 'UR?10e'|sweep @T@/multiline.yaml"
  "2|folder.csv: cannot read: Is a directory|sweep @T@/folder.csv"
  "2|cannot open the cases directory|sweep --cases @T@/missing"
  "2|body_areas.yaml:2:1: not valid YAML|sweep --cases @T@/badcases"
  "2|devices.yaml:|sweep --cases @T@/keycases"

  # init (cli_sweep.sh: never overwrites)
  "2|expected at most one FILE|init a.yaml b.yaml"
  "2|expected at most one FILE|init --bogus"

  # chart (cli_sweep.sh: a missing store)
  "2|expected one RESULTS.sqlite|chart"
  "2|expected one RESULTS.sqlite|chart a.sqlite b.sqlite"
  "2|--threads: expected a whole number from 1 to 1024, not '0'|chart --threads 0 @T@/x.sqlite"
  "2|--threads: expected a whole number from 1 to 1024, not '2x'|chart --threads 2x @T@/x.sqlite"
  "2|bad option '--bogus'|chart --bogus @T@/x.sqlite"
  "2|good.csv: not an SQLite database (so not a results store)|chart @T@/good.csv"
  "2|empty.sqlite: empty database: no results stored|chart @T@/empty.sqlite"
  "2|records no run, so no study to draw|chart @T@/norun/results.sqlite"
  "2|Is a directory|chart @T@/folder.csv"

  # sensitivity
  "2|--speed: expected MIN,MAX with 0 < MIN < MAX|sensitivity --speed 5,1"
  "2|--human-mass: expected MIN,MAX with 0 < MIN < MAX|sensitivity --human-mass 0,10"
  "2|--speed: expected MIN,MAX|sensitivity --speed abc"
  "2|--momentum: expected MIN,MAX|sensitivity --momentum 1"
  "2|--apparent-mass: expected MIN,MAX|sensitivity --apparent-mass 1kg,3N"
  "2|bad option '--bogus'|sensitivity --bogus"
  "2|unexpected argument 'extra'|sensitivity extra"

  # mass
  "2|--robot is required|mass"
  "2|--payload is required|mass --robot UR10e"
  "2|--robot: no robot 'nope'|mass --robot nope --payload 1"
  "2|--joints: expected 6 comma-separated joint angles|mass --robot UR10e --payload 1 --joints 1,2,3"
  "2|--joints: value 1 'a' does not fit|mass --robot UR10e --payload 1 --joints a,b,c,d,e,f"
  "2|--direction: the zero vector has no direction|mass --robot UR10e --payload 1 --direction 0,0,0"
  "2|--offset: expected 3 comma-separated lengths|mass --robot UR10e --payload 1 --offset 1,2"
  "2|--payload: must be >= 0|mass --robot UR10e --payload -1"
  "1|body_areas.yaml:2:1: not valid YAML|mass --robot UR10e --payload 1 --cases @T@/badcases"

  # fit (cli_fit.sh: trace contents, --fit names, test order)
  "2|no trace given|fit"
  "2|--fit: missing value|fit @T@/good.csv --speed 300 --robot-mass 10 --fit"
  "2|--loss: expected huber, cauchy or none, not 'nope'|fit @T@/good.csv --speed 300 --robot-mass 10 --fit pad_stiffness --loss nope"
  "2|--bound: expected NAME=LO:HI|fit @T@/good.csv --speed 300 --robot-mass 10 --fit pad_stiffness --bound pad_stiffness=5"
  "2|--max-iterations: expected a whole number from 1 to 100000, not '0'|fit @T@/good.csv --speed 300 --robot-mass 10 --fit pad_stiffness --max-iterations 0"
  "2|--difference: expected forward or central|fit @T@/good.csv --speed 300 --robot-mass 10 --fit pad_stiffness --difference sideways"
  "2|--compression: expected pad, spring or stack|fit @T@/good.csv --compression nope --fit spring"
  "2|empty.csv:0: empty file|fit @T@/empty.csv --speed 300 --robot-mass 10 --fit pad_stiffness"
  "2|utf16.csv:1: the file is UTF-16 text|fit @T@/utf16.csv --speed 300 --robot-mass 10 --fit pad_stiffness"
  "2|dup.csv:4: duplicate time|fit @T@/dup.csv --speed 300 --robot-mass 10 --fit pad_stiffness"
  "1|body_areas.yaml:2:1: not valid YAML|fit @T@/good.csv --speed 300 --robot-mass 10 --fit pad_stiffness --material SH70 --cases @T@/badcases"

  # synth (cli_fit.sh: no --out, two tests)
  "2|--points: expected a whole number from 2 to 1e7|synth --out @T@/s.csv --compression pad --points 0"
  "2|--compression: expected pad, spring or stack|synth --out @T@/s.csv --compression nope"
  "2|--noise: must be zero or positive|synth --out @T@/s.csv --speed 200 --noise -1"
  "2|--seed: expected a whole number|synth --out @T@/s.csv --speed 200 --seed abc"
  "2|--drop-height: must be positive|synth --out @T@/s.csv --drop-height -5"
  "2|--pad-exponent: must lie in [1, 3]|synth --out @T@/s.csv --speed 200 --pad-exponent 5 --pad-model hunt-crossley"
  "2|device sample rate must lie in (0, 1e8] Hz|synth --out @T@/s.csv --speed 200 --sample-rate 1e12"
  "1|body_areas.yaml:2:1: not valid YAML|synth --out @T@/s.csv --speed 200 --device PRMS --cases @T@/badcases"
)

commands_seen=()
check_row() {
  local status=${1%%|*} rest=${1#*|}
  local fragment=${rest%%|*} args=${rest#*|}
  local -a argv=()
  if [[ $args != "@NONE@" ]]; then
    read -r -a argv <<<"${args//@T@/$T}"
    local i
    for i in "${!argv[@]}"; do [[ ${argv[i]} == "@EMPTY@" ]] && argv[i]=""; done
  fi
  commands_seen+=("${argv[0]:-(none)}")
  (cd "$T" && "$exe" "${argv[@]}") >"$T/out" 2>"$T/err"
  local rc=$? lines
  lines=$(wc -l <"$T/err")
  if [[ $rc -ne $status ]]; then
    fail "[$args] exit status $rc, expected $status: $(head -c 300 "$T/err")"
  elif [[ $lines -ne 1 ]]; then
    fail "[$args] $lines stderr lines, expected 1: $(head -c 400 "$T/err")"
  elif ! grep -qF -- "$fragment" "$T/err"; then
    fail "[$args] stderr lacks '$fragment': $(cat "$T/err")"
  elif [[ -n $(find "$T" -name '*.tmp.*' | head -1) ]]; then
    fail "[$args] left a temporary file: $(find "$T" -name '*.tmp.*' | head -3)"
  else
    pass
  fi
}
for row in "${rows[@]}"; do check_row "$row"; done

# Every command has --help (exit 0, a usage line on stdout, nothing on stderr), and `help CMD` is the same.
for c in simulate convert limits sweep init chart sensitivity mass fit synth; do
  commands_seen+=("$c")
  if "$exe" "$c" --help >"$T/out" 2>"$T/err" && grep -q "^Usage: pfmd-explorer $c" "$T/out" && [[ ! -s $T/err ]] &&
    "$exe" help "$c" >"$T/out2" 2>/dev/null && cmp -s "$T/out" "$T/out2"; then
    pass
  else
    fail "$c --help / help $c"
  fi
done
# No bad input wrote anything into the scratch folder's outputs: no output/ folder, no stray results.
[[ ! -e $T/output ]] && pass || fail "a bad command line wrote into $T/output: $(ls "$T/output")"

covered=$(printf '%s\n' "${commands_seen[@]}" | sort -u | tr '\n' ' ')
echo "commands covered: $covered"
echo "inputs tried: ${#rows[@]} bad command lines, 10 help screens"
finish
