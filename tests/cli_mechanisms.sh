#!/usr/bin/env bash
# tests/cli_mechanisms.sh EXE [CASES]: the mechanism table (issue 16) in report.html and summary.json.
#
# cases/calibration/mechanisms.csv (calibrate.py ablation) holds the default study's conversion errors with
# each model mechanism alone and all together, with the digests of the study and case files it was computed
# from. Checks:
#   - the default study on the cases as they are: the table appears in report.html and summary.json, current,
#     row for row as the file has it, and its last row ("all together", the calibrated default) equals this
#     run's own mean errors and shares (so the file was computed from these cases);
#   - the same study on a copy of cases/ with one value of devices.yaml changed: both say in words that the
#     table is stale (computed from other case values), and summary.json's `current` is false;
#   - a malformed table is reported, not dropped.
# Prints "N passed, M failed"; exit status 1 on a failure.
set -u
exe="$1"
cases="${2:-$(cd "$(dirname "$0")/../cases" && pwd)}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"

run() { # run NAME CASES: the default study (with its report) into $tmp/NAME
  "$exe" sweep seed_test_plan --cases "$2" --output "$tmp/$1" --quiet --chart-format png --threads 2 >"$tmp/$1.log" 2>&1
}

check "the table file exists" '[[ -f "$cases/calibration/mechanisms.csv" ]]'
check "the default study ran" 'run now "$cases"'
python3 - "$tmp/now" "$cases/calibration/mechanisms.csv" <<'PY' && pass || fail "current table"
import csv, json, sys
out, path = sys.argv[1], sys.argv[2]
rows = [r for r in csv.reader(l for l in open(path) if not l.startswith("#"))][1:]
s = json.load(open(out + "/summary.json"))
m = s["mechanisms"]
assert m["current"] is True, m
assert "current" in m["note"] and "STALE" not in m["note"], m["note"]
assert len(m["rows"]) == len(rows) >= 3, (len(m["rows"]), len(rows))
for r, j in zip(rows, m["rows"]):
    assert j["mechanism"] == r[0], (j, r)
    assert abs(100 * j["p_mean_dx_rel"] - float(r[1])) < 1e-9 and abs(j["p_app_mean_dx_abs_N"] - float(r[5])) < 1e-9
last = m["rows"][-1]   # all together: this run's model
for key, run_key, stat, tol in (("p_mean_dx_rel", "momentum", "mean_dx_rel", 6e-5),
                                ("p_mean_dx_abs_N", "momentum", "mean_dx_abs_N", 6e-3),
                                ("p_share_conservative", "momentum", "share_conservative", 6e-4),
                                ("p_app_mean_dx_rel", "triangle", "mean_dx_rel", 6e-5),
                                ("p_app_mean_dx_abs_N", "triangle", "mean_dx_abs_N", 6e-3)):
    assert abs(last[key] - s[run_key][stat]) <= tol, (key, last[key], s[run_key][stat])
html = open(out + "/report.html", encoding="utf-8").read()
sec = html[html.find("What makes the conversion conservative"):]
sec = sec[:sec.find("</table>")]
assert sec and sec.count("<tr>") == len(rows) + 1, sec[:300]
assert "STALE" not in sec and rows[-1][0] in sec
PY

# one value of the case files changed: the table is stale, in words, in both files
mkdir -p "$tmp/cases" && cp -r "$cases"/. "$tmp/cases/"
sed -i '0,/bumper_mass_kg: 0.1/s//bumper_mass_kg: 0.12/' "$tmp/cases/devices.yaml"
check "the study ran on the changed cases" 'run stale "$tmp/cases"'
check "summary.json: current false and STALE in words" \
  'python3 -c "import json,sys; m=json.load(open(\"$tmp/stale/summary.json\"))[\"mechanisms\"]; sys.exit(0 if m[\"current\"] is False and \"STALE: computed from other case values or another model\" in m[\"note\"] and m[\"rows\"] else 1)"'
check "report.html: STALE in words above the table" \
  'grep -q "<p class=stale style=\"color:#b00000\"><strong>STALE: computed from other case values or another model than this run" "$tmp/stale/report.html"'

# the same cases, but a table from another version of the model's physics: stale too, naming it
cp -r "$cases"/. "$tmp/cases/"
sed -i 's/^# physics_version: .*/# physics_version: 0/' "$tmp/cases/calibration/mechanisms.csv"
check "the study ran with a table of another physics version" 'run physics "$tmp/cases"'
check "summary.json: another physics version is STALE, named" \
  'python3 -c "import json,sys; m=json.load(open(\"$tmp/physics/summary.json\"))[\"mechanisms\"]; sys.exit(0 if m[\"current\"] is False and \"physics version 0\" in m[\"note\"] else 1)"'

# a malformed table: said, not dropped
printf '# study: seed_test_plan\nmechanism,a\n"x",1,2\n' >"$tmp/cases/calibration/mechanisms.csv"
check "the study ran with a malformed table" 'run bad "$tmp/cases"'
check "report.html: the malformed table is reported" \
  'grep -q "Mechanism table not shown: .*mechanisms.csv:3: expected" "$tmp/bad/report.html"'
check "summary.json: the malformed table is reported" \
  'python3 -c "import json,sys; m=json.load(open(\"$tmp/bad/summary.json\"))[\"mechanisms\"]; sys.exit(0 if \"expected\" in m[\"note\"] and \"rows\" not in m else 1)"'
finish
