#!/usr/bin/env bash
# tests/cli_trust_store.sh EXE CASES: results you can trust (issue 14), end to end.
#  1. an edit to the study or to a case file is never answered from the store: the edited parameters are
#     simulated again, exactly the unchanged ones are reused, and the numbers equal a fresh run's;
#  2. a narrower study into the same folder exports, summarises and reports its own scenarios only, and a
#     companion or study name that is a path is refused;
#  6. report.html says the run finished, and when;
#  7. the store, summary.json and report.html record what the numbers come from: the study file and its
#     hash, the cases folder and the hash of its files, the program, the command, every set-up's parameters;
#  8. permissible_speeds.csv marks speeds above the studied range and conversions that are not conservative;
#  9. a second sweep into a folder in use stops at once, naming the process; kill -9 releases the folder;
# 10. a damaged or older store is refused in one line that says what to do; --fresh starts over; after a
#     full disk results.sqlite reads on its own.
set -u
exe=${1:?usage: cli_trust_store.sh PATH/TO/pfmd-explorer CASES}
cases=${2:?usage: cli_trust_store.sh PATH/TO/pfmd-explorer CASES}
tmp=$(mktemp -d)
mounts=()
cleanup() {
  local m
  for m in "${mounts[@]}"; do umount "$m" 2>/dev/null || umount -l "$m" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
source "$(dirname "$0")/lib.sh"

rows() { python3 -c "import csv,sys; print(sum(1 for _ in csv.DictReader(open(sys.argv[1]))))" "$1"; }
# json FILE EXPR: prints EXPR evaluated on the JSON document d
json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"; }
# sql DB QUERY
sql() { sqlite3 -readonly "$1" "$2"; }

# study NAME FILE OPTIONS FREE_MASSES TO_MM_S [BODY_AREAS] [PAYLOAD]: a one-campaign study of the UR10e
study() {
  cat >"$2" <<EOF
name: $1
options: {output: $tmp/unused_$1$3}
campaigns:
  - {robot: UR10e, payloads_kg: [${7:-10.2}], devices: [KOLROBOT], body_areas: [${6:-8}],
     speeds: {from_mm_s: 50, to_mm_s: $5, step_mm_s: 50}, free_masses_kg: [$4]}
EOF
}
sweep() { "$exe" sweep "$@" --threads 2 --quiet --no-charts; }

# ---- 1. Stale results after an edit ---------------------------------------------------------------
study base "$tmp/base.yaml" ", drive: passive" "17.1" 650
# edited NAME SED: the base study edited, run into the base's folder (after the base) and into a fresh one
edited() {
  local name=$1 expr=$2
  sed "$expr" "$tmp/base.yaml" >"$tmp/$name.yaml"
  sweep "$tmp/base.yaml" --output "$tmp/e_$name" >/dev/null 2>&1 || fail "$name: base run"
  sweep "$tmp/$name.yaml" --output "$tmp/e_$name" >"$tmp/e_$name.out" 2>&1 || fail "$name: edited run: $(cat "$tmp/e_$name.out")"
  sweep "$tmp/$name.yaml" --output "$tmp/f_$name" >/dev/null 2>&1 || fail "$name: fresh run"
  check "$name: every scenario simulated again ($(head -1 "$tmp/e_$name.out"))" \
    'grep -q "^26 scenarios (26 simulated now, 0 from the store)" "$tmp/e_$name.out"'
  check "$name: permissible speeds as a fresh run's" 'cmp -s "$tmp/e_$name/permissible_speeds.csv" "$tmp/f_$name/permissible_speeds.csv"'
  check "$name: results as a fresh run's" 'cmp -s "$tmp/e_$name/results.csv" "$tmp/f_$name/results.csv"'
}
edited drive 's/drive: passive/drive: stop/'
# the calibrated stop (issue 16: 8 ms, 17.5 m/s^2 at the 100 N threshold, the trip at the worst phase of
# the controller's cycle) pushes a little before it brakes, so the fixed force is higher than passive
# (344.0 mm/s); was 335.4 with the trip at one fixed phase and 9 ms, 233.3 with issue 9's 10 ms, 5 m/s^2
check "drive: stop gives a lower fixed speed than passive (344.0 -> 335.1 mm/s, the UR10e's cobot stop)" \
  '[[ $(grep ",fixed," "$tmp/e_drive/permissible_speeds.csv" | cut -d, -f7 | cut -c1-5) == 335.0 ]]'
edited onset 's/drive: passive/onset_fraction: 0.02/'
edited trace 's/drive: passive/trace: device/'
edited dt 's/drive: passive/dt_s: 0.000002/'
edited masses 's/free_masses_kg: \[17.1\]}/free_masses_kg: [17.1], masses: kinematics}/'
sweep "$tmp/base.yaml" --output "$tmp/e_drive" >"$tmp/again.out" 2>&1
check "unchanged study: everything from the store" 'grep -q "^26 scenarios (0 simulated now, 26 from the store)" "$tmp/again.out"'
# a value in a case file, through --cases: only what it changes is simulated again
cp -r "$cases" "$tmp/cases_sh70"
sed -i 's/stiffness_N_per_mm: 914 /stiffness_N_per_mm: 900 /' "$tmp/cases_sh70/materials.yaml"
cp -r "$cases" "$tmp/cases_robot"
sed -i 's/link_mass_kg: 15.49 /link_mass_kg: 15.6 /' "$tmp/cases_robot/robots.yaml"
check "the case files were edited" '! cmp -s "$cases/materials.yaml" "$tmp/cases_sh70/materials.yaml" &&
  ! cmp -s "$cases/robots.yaml" "$tmp/cases_robot/robots.yaml"'
study areas "$tmp/areas.yaml" "" "17.1" 650 "8, 10"
sweep "$tmp/areas.yaml" --output "$tmp/c_sh70" --cases "$cases" >/dev/null 2>&1 || fail "areas: base run"
sweep "$tmp/areas.yaml" --output "$tmp/c_sh70" --cases "$tmp/cases_sh70" >"$tmp/c_sh70.out" 2>&1 || fail "SH70 edited"
sweep "$tmp/areas.yaml" --output "$tmp/c_sh70_fresh" --cases "$tmp/cases_sh70" >/dev/null 2>&1 || fail "SH70 fresh"
check "materials.yaml: the sternum's (SH70) 26 scenarios again, the abdomen's (SH10) 26 reused" \
  'grep -q "^52 scenarios (26 simulated now, 26 from the store)" "$tmp/c_sh70.out"'
check "materials.yaml: as a fresh run" 'cmp -s "$tmp/c_sh70/permissible_speeds.csv" "$tmp/c_sh70_fresh/permissible_speeds.csv" &&
  cmp -s "$tmp/c_sh70/results.csv" "$tmp/c_sh70_fresh/results.csv"'
sweep "$tmp/areas.yaml" --output "$tmp/c_sh70" --cases "$tmp/cases_robot" >"$tmp/c_robot.out" 2>&1 || fail "robot edited"
sweep "$tmp/areas.yaml" --output "$tmp/c_robot_fresh" --cases "$tmp/cases_robot" >/dev/null 2>&1 || fail "robot fresh"
check "robots.yaml: every scenario of the UR10e 10.2 kg again" 'grep -q "^52 scenarios (52 simulated now, 0 from the store)" "$tmp/c_robot.out"'
check "robots.yaml: as a fresh run" 'cmp -s "$tmp/c_sh70/permissible_speeds.csv" "$tmp/c_robot_fresh/permissible_speeds.csv"'

# ---- 2. Mixed results after narrowing ----------------------------------------------------------------
study wide "$tmp/wide.yaml" "" "5, 17.1" 900
study narrow "$tmp/narrow.yaml" "" "17.1" 650
sweep "$tmp/wide.yaml" --output "$tmp/n" >"$tmp/wide.out" 2>&1 || fail "wide study"
"$exe" sweep "$tmp/narrow.yaml" --output "$tmp/n" --threads 2 --quiet >"$tmp/narrow.out" 2>&1 || fail "narrow study"
sweep "$tmp/narrow.yaml" --output "$tmp/n_fresh" >/dev/null 2>&1 || fail "narrow fresh"
check "narrowed: results.csv has the study's 26 scenarios" '[[ $(rows "$tmp/n/results.csv") -eq 26 ]]'
check "narrowed: permissible_speeds.csv has its 5 speeds" '[[ $(rows "$tmp/n/permissible_speeds.csv") -eq 5 ]]'
check "narrowed: exports as a fresh run's" 'cmp -s "$tmp/n/results.csv" "$tmp/n_fresh/results.csv" &&
  cmp -s "$tmp/n/permissible_speeds.csv" "$tmp/n_fresh/permissible_speeds.csv"'
check "narrowed: summary.json over its 13 conversions" '[[ $(json "$tmp/n/summary.json" "d[\"momentum\"][\"count\"]") == 13 ]]'
check "narrowed: stdout says of 13 ($(grep "with p " "$tmp/narrow.out"))" 'grep -q "with p .* of 13$" "$tmp/narrow.out"'
check "narrowed: report.html counts 13 scenarios" 'grep -q "<th>with p</th>.*<td class=n>13</td>" "$tmp/n/report.html"'
sweep "$tmp/wide.yaml" --output "$tmp/n" >"$tmp/rewide.out" 2>&1
check "widened again: everything from the store" 'grep -q "^54 scenarios (0 simulated now, 54 from the store)" "$tmp/rewide.out"'
check "widened again: 9 permissible speeds" '[[ $(rows "$tmp/n/permissible_speeds.csv") -eq 9 ]]'
# names are plain names: a companion named "." would write into its study's own store
cp "$tmp/n/results.sqlite" "$tmp/n.bak"
for name in . .. ../elsewhere a/b; do
  printf 'name: "%s"\ncampaigns:\n  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}}\n' "$name" >"$tmp/odd.yaml"
  printf 'name: parent\ncompanions: [odd.yaml]\ncampaigns:\n  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}}\n' >"$tmp/parent.yaml"
  "$exe" sweep "$tmp/parent.yaml" --output "$tmp/n" --quiet >/dev/null 2>"$tmp/err"
  rc=$?
  check "companion named '$name': status 2 ($rc), FILE:LINE:COL ($(cat "$tmp/err"))" \
    '[[ $rc -eq 2 ]] && grep -qE "odd.yaml:1:[0-9]+: .name. must be a plain name" "$tmp/err" && [[ $(wc -l <"$tmp/err") -eq 1 ]]'
  expect_error "must be a plain name" sweep "$tmp/odd.yaml" --output "$tmp/n"
done
check "the parent's store was not touched" 'cmp -s "$tmp/n/results.sqlite" "$tmp/n.bak"'

# ---- 6. report.html: the run's status --------------------------------------------------------------
check "report.html: status finished" 'grep -q "<th>status</th><td>finished</td>" "$tmp/n/report.html"'
check "report.html: finished (UTC) given" 'grep -qE "<th>finished \(UTC\)</th><td>[0-9]{4}-[0-9]{2}-[0-9]{2}T" "$tmp/n/report.html"'
check "summary.json: run finished" '[[ $(json "$tmp/n/summary.json" "d[\"run\"][\"status\"]") == finished ]]'

# ---- 7. Provenance ---------------------------------------------------------------------------------
"$exe" sweep "$tmp/areas.yaml" --output "$tmp/p" --cases "$tmp/cases_robot" --threads 1 --quiet >/dev/null 2>&1 ||
  fail "provenance run"
check "provenance: hashes, folder, program, command in summary.json" 'python3 - "$tmp" "$exe" <<"EOF"
import hashlib, json, os, subprocess, sys
tmp, exe = sys.argv[1], sys.argv[2]
run = json.load(open(tmp + "/p/summary.json"))["run"]
sha = lambda p: "sha256:" + hashlib.sha256(open(p, "rb").read()).hexdigest()
assert run["study_hash"] == sha(tmp + "/areas.yaml"), run
assert run["study_path"] == os.path.realpath(tmp + "/areas.yaml"), run
cases = tmp + "/cases_robot"
text = "".join("%s %s\n" % (f, sha(cases + "/" + f)) for f in ("body_areas.yaml", "materials.yaml", "devices.yaml", "robots.yaml"))
import re  # then the URDF files robots.yaml names (issue 21)
for name in re.findall(r"^\s+urdf:\s*(\S+)", open(cases + "/robots.yaml").read(), re.M):
    text += "%s %s\n" % (os.path.basename(name), sha(cases + "/" + name))
assert run["cases_hash"] == "sha256:" + hashlib.sha256(text.encode()).hexdigest(), run
assert os.path.realpath(run["cases_dir"]) == os.path.realpath(cases), run
version = subprocess.run([exe, "--version"], capture_output=True, text=True).stdout.split()[-1]
assert run["program_version"] == version and run["physics_version"] >= 1, run
assert "--cases " + cases in run["command_line"] and run["command_line"].startswith("pfmd-explorer sweep"), run
EOF'
check "provenance: every set-up's resolved parameters in summary.json" 'python3 - "$tmp" <<"EOF"
import json, sys
configs = json.load(open(sys.argv[1] + "/p/summary.json"))["configurations"]
assert len(configs) == 4, len(configs)
for c in configs:
    p = c["parameters"]
    assert p["link_mass_kg"] == 15.6 and p["drive_mass_kg"] == 12.93 and p["joint_stiffness_N_per_m"] == 246e3, p
    assert p["pad_law"] == "kelvin_voigt" and p["free_mass_kg"] == c["free_mass_kg"], p
    pad = (914e3, 132) if c["body_area"] == 8 else (68.3e3, 9.8)
    assert (p["pad_stiffness_N_per_m"], p["pad_damping_N_s_per_m"]) == pad, p
    assert p["spring_stiffness_N_per_m"] == (25e3 if c["body_area"] == 8 else 10e3), p
    assert "bumper_mass_kg" in p and "guide_friction_N" in p and p["drive"] == "passive", p
    assert (p["guide_friction_N"] > 0) == (c["free_mass_kg"] > 0), p
EOF'
hash=$(sql "$tmp/p/results.sqlite" "select cases_hash from runs")
check "provenance: the store records the cases hash and the parameters" \
  '[[ $hash == $(json "$tmp/p/summary.json" "d[\"run\"][\"cases_hash\"]") ]] &&
   [[ $(sql "$tmp/p/results.sqlite" "select count(*) from configuration_parameters where name = '"'"'link_mass_kg'"'"' and value = 15.6") -eq 4 ]]'
check "provenance: report.html shows hashes, command and parameters" \
  'grep -qF "${hash#sha256:}" "$tmp/p/report.html" && grep -q "Parameters of every configuration" "$tmp/p/report.html" &&
   grep -q "<td class=n>15.6</td>" "$tmp/p/report.html" && grep -qF -- "--cases $tmp/cases_robot" "$tmp/p/report.html"'
check "provenance: another cases folder, another hash" \
  '[[ $(sql "$tmp/c_sh70_fresh/results.sqlite" "select cases_hash from runs") != "$hash" ]]'

# ---- 8. Extrapolated and conservative marks ----------------------------------------------------------
# On the seed's simplified set-up (rigid carrier and mount, 2 N friction: the cases before issue 16's
# calibrated structure, which makes this conversion conservative), where the 17 kg conversion is not.
cp -r "$cases" "$tmp/cases_rigid"
python3 - "$tmp/cases_rigid/devices.yaml" <<"EOF"
import re, sys
t = open(sys.argv[1]).read()
t = re.sub(r"(?m)^    structure:\n(?:      .*\n)*", "", t)
t = re.sub(r"(?m)^    guide_static_friction_N: .*\n", "", t)
open(sys.argv[1], "w").write(re.sub(r"(?m)^(    guide_friction_N: ).*$", r"\g<1>2", t))
EOF
study marks "$tmp/marks.yaml" "" "7, 17" 650 8 3.6   # UR10e 3.6 kg, sternum, 17 kg: a conversion above the free speed
study low "$tmp/low.yaml" "" "7, 17" 200 8 3.6       # the same up to 200 mm/s: most speeds above the range
sweep "$tmp/marks.yaml" --output "$tmp/m" --cases "$tmp/cases_rigid" >/dev/null 2>&1 || fail "marks study"
sweep "$tmp/low.yaml" --output "$tmp/l" --threads 1 --cases "$tmp/cases_rigid" >"$tmp/low.out" 2>&1 || fail "low study"
"$exe" chart "$tmp/l/results.sqlite" --threads 1 >/dev/null 2>&1 || fail "low chart"
check "permissible_speeds.csv: extrapolated and conservative columns, marked as their speeds say" 'python3 - "$tmp" <<"EOF"
import csv, sys
for folder, top in (("m", 650), ("l", 200)):
    rows = list(csv.DictReader(open(sys.argv[1] + "/" + folder + "/permissible_speeds.csv")))
    free = {r["free_mass_kg"]: float(r["permissible_speed_mm_s"]) for r in rows if r["method"] == "free"}
    for r in rows:
        v = float(r["permissible_speed_mm_s"])
        if r["method"] == "iso_annex_a": assert r["extrapolated"] == "" and r["conservative"] == "", r
        else: assert r["extrapolated"] == ("yes" if v > top else "no"), r
        if r["method"].startswith("converted"):
            assert r["conservative"] == ("yes" if v <= free[r["free_mass_kg"]] else "no"), r
        elif r["method"] != "iso_annex_a": assert r["conservative"] == "", r
    if folder == "m":
        assert [r["conservative"] for r in rows if r["method"] == "converted" and r["free_mass_kg"] == "17"] == ["no"], rows
    else:
        assert sum(r["extrapolated"] == "yes" for r in rows) >= 4, rows
EOF'
check "report.html: the extrapolated speeds shaded and starred" \
  'grep -qE "class=\"n extrapolated\" title=\"above the studied speeds \(up to 200 mm/s\)[^>]*>[0-9]+\*<" "$tmp/l/report.html"'
"$exe" chart "$tmp/m/results.sqlite" --threads 1 >/dev/null 2>&1 || fail "marks chart"
check "report.html: the non-conservative conversion marked and counted" \
  'grep -q "notconservative\" title=\"above the free PFMD" "$tmp/m/report.html" && grep -q "1 of 2</span> converted (p) speeds are above the free" "$tmp/m/report.html"'
check "summary.json: counts of both marks" \
  '[[ $(json "$tmp/m/summary.json" "d[\"permissible_speeds\"][\"converted\"][\"not_conservative\"]") -eq 1 &&
     $(json "$tmp/l/summary.json" "d[\"permissible_speeds\"][\"free\"][\"extrapolated\"]") -ge 1 ]]'

# ---- 9. One output folder, one sweep -----------------------------------------------------------------
cat >"$tmp/long.yaml" <<EOF
name: long
campaigns:
  - {robot: UR10e, payloads_kg: [3.6, 6.9, 10.2], devices: [KOLROBOT, PRMS], body_areas: [10, 8, 25],
     speeds: {from_mm_s: 5, to_mm_s: 900, step_mm_s: 5}, free_masses_kg: [7, 17]}
EOF
"$exe" sweep "$tmp/long.yaml" --output "$tmp/busy" --threads 1 --quiet --no-charts >/dev/null 2>&1 &
first=$!
for _ in $(seq 1 200); do [[ -s $tmp/busy/results.lock ]] && break; sleep 0.05; done
start=$(date +%s.%N)
"$exe" sweep "$tmp/long.yaml" --output "$tmp/busy" --threads 1 --quiet --no-charts >/dev/null 2>"$tmp/err"
rc=$?
took=$(python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$(date +%s.%N)")
check "second sweep into a folder in use: status 1 ($rc), at once (${took} s)" '[[ $rc -eq 1 ]] && python3 -c "assert $took < 5"'
check "second sweep names the process that holds the folder ($(cat "$tmp/err"))" \
  'grep -q "in use by another sweep.*process $first" "$tmp/err" && [[ $(wc -l <"$tmp/err") -eq 1 ]]'
check "the first sweep still runs" 'kill -0 $first'
kill -9 $first
wait $first 2>/dev/null
sweep "$tmp/narrow.yaml" --output "$tmp/busy" >"$tmp/after.out" 2>&1
check "after kill -9 the folder is free again" '[[ $? -eq 0 ]] && grep -q "^26 scenarios" "$tmp/after.out"'

# ---- 10. A damaged store, an older store, a full disk ------------------------------------------------
sweep "$tmp/narrow.yaml" --output "$tmp/d" >/dev/null 2>&1 || fail "store to damage"
# 300 bytes of the permissible speeds' page overwritten with the 300 before them: SQLite still reads it
python3 - "$tmp/d/results.sqlite" <<"EOF"
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
page = db.execute("pragma page_size").fetchone()[0]
root = db.execute("select rootpage from sqlite_master where name = 'permissible_speeds'").fetchone()[0]
db.close()
with open(sys.argv[1], "r+b") as f:
    f.seek((root - 1) * page)
    data = bytearray(f.read(page))
    data[page - 300:] = data[page - 600:page - 300]
    f.seek((root - 1) * page)
    f.write(bytes(data))
EOF
cp "$tmp/d/results.sqlite" "$tmp/d.bak"
rm -f "$tmp/d/report.html"
"$exe" chart "$tmp/d/results.sqlite" --threads 1 >/dev/null 2>"$tmp/err"
rc=$?
check "chart of a damaged store refuses ($rc): $(cat "$tmp/err")" \
  '[[ $rc -ne 0 && $(wc -l <"$tmp/err") -eq 1 ]] && grep -q "damaged.*--fresh" "$tmp/err" && [[ ! -e $tmp/d/report.html ]]'
sweep "$tmp/narrow.yaml" --output "$tmp/d" >/dev/null 2>"$tmp/err"
rc=$?
check "sweep of a damaged store refuses with status 1 ($rc): $(cat "$tmp/err")" \
  '[[ $rc -eq 1 && $(wc -l <"$tmp/err") -eq 1 ]] && grep -q "results.sqlite: the results store is damaged.*--fresh" "$tmp/err"'
check "the damaged store was left as it was" 'cmp -s "$tmp/d/results.sqlite" "$tmp/d.bak"'
sweep "$tmp/narrow.yaml" --output "$tmp/d" --fresh >"$tmp/out" 2>&1
check "--fresh replaces a damaged store" '[[ $? -eq 0 ]] && [[ $(sql "$tmp/d/results.sqlite" "pragma integrity_check") == ok ]] &&
  cmp -s "$tmp/d/permissible_speeds.csv" "$tmp/n_fresh/permissible_speeds.csv"'
sqlite3 "$tmp/d/results.sqlite" "pragma user_version = 1"
sweep "$tmp/narrow.yaml" --output "$tmp/d" >/dev/null 2>"$tmp/err"
rc=$?
check "an older store is refused, saying what to do ($rc): $(cat "$tmp/err")" \
  '[[ $rc -eq 1 && $(wc -l <"$tmp/err") -eq 1 ]] && grep -q "schema version 1.*older.*--fresh" "$tmp/err"'
sweep "$tmp/narrow.yaml" --output "$tmp/d" --fresh >/dev/null 2>&1
check "--fresh replaces an older store" '[[ $? -eq 0 && $(sql "$tmp/d/results.sqlite" "pragma user_version") -eq 2 ]]'
# a full disk (root only: tmpfs): whatever fails, results.sqlite alone is a consistent store
if mkdir -p "$tmp/full" && mount -t tmpfs -o size=64k tmpfs "$tmp/full" 2>/dev/null; then
  umount "$tmp/full"
  for size in 64k 96k 128k 140k 156k 200k; do
    d="$tmp/full_$size"
    mkdir -p "$d" && mount -t tmpfs -o "size=$size" tmpfs "$d" || { fail "mount $size"; continue; }
    mounts+=("$d")
    sweep "$tmp/narrow.yaml" --output "$d/out" >/dev/null 2>"$tmp/err"
    mkdir -p "$tmp/alone_$size" && cp "$d/out/results.sqlite" "$tmp/alone_$size/" 2>/dev/null
    check "$size disk: results.sqlite alone reads as a consistent store ($(cat "$tmp/err"))" \
      '[[ ! -s $tmp/alone_$size/results.sqlite ]] || [[ $(sql "$tmp/alone_$size/results.sqlite" "pragma integrity_check; pragma application_id") == "ok
1346784580" ]]'
    check "$size disk: readable in place" '[[ ! -s $d/out/results.sqlite ]] || [[ $(sql "$d/out/results.sqlite" "pragma integrity_check") == ok ]]'
    umount "$d" && mounts=("${mounts[@]:0:${#mounts[@]}-1}")
  done
else
  echo "SKIP: tmpfs mount not permitted (not root?): no full disk"
fi

finish
