#!/usr/bin/env bash
# tests/cli_sweep.sh EXE: the main job end to end — counts, determinism, resume after kill -9 and Ctrl-C,
# rejected scenarios, malformed studies, --fresh and init.
set -u
exe="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"

rows() { python3 -c "import csv,sys; print(sum(1 for _ in csv.DictReader(open(sys.argv[1]))))" "$1"; }
# 1. The seed's test plan: 1500 scenarios, 24 fixed + 96 free configurations, 1200 conversions.
"$exe" sweep --output "$tmp/a" --threads 2 --quiet --chart-format both >"$tmp/a.out" 2>&1 || fail "default study: $(cat "$tmp/a.out")"
check "1500 scenarios" '[[ $(rows "$tmp/a/results.csv") -eq 1500 ]]'
check "24 fixed + 96 x 4 permissible speeds" '[[ $(rows "$tmp/a/permissible_speeds.csv") -eq 408 ]]'
check "summary over 1200 conversions" \
  'python3 -c "import json; d=json.load(open(\"$tmp/a/summary.json\")); assert d[\"conversions\"] == 1200 and 0 <= d[\"momentum\"][\"share_conservative\"] <= 1"'
check "permissible speeds header" \
  '[[ $(head -1 "$tmp/a/permissible_speeds.csv") == "robot,payload_kg,device,body_area,free_mass_kg,method,permissible_speed_mm_s,extrapolated,conservative" ]]'
# every method appears with a speed where the body area allows transient contact
check "five methods" '[[ $(cut -d, -f6 "$tmp/a/permissible_speeds.csv" | sort -u | grep -vc method) -eq 5 ]]'

# Charts and report (--chart-format both): every chart of the default study is there, is a PNG and is not blank (a blank
# 1600 x 1000 chart compresses to a few kB); the report shows only files that exist.
check "121 study charts + 24 set-up overviews + 2 sensitivity maps" '[[ $(ls "$tmp/a/charts"/*.png | wc -l) -eq 147 ]]'
# the companion studies (seed Fig. 2, seed §7) ran into their own folders, with their charts
check "companion seed_fig2: 1 overview + 2 force-speed + 1 map + histograms + 2 sensitivity" \
  '[[ $(ls "$tmp/a/seed_fig2/charts"/*.png | wc -l) -eq 7 && -s "$tmp/a/seed_fig2/report.html" ]]'
check "companion seed_section7: no map for one free mass" \
  '[[ $(ls "$tmp/a/seed_section7/charts"/*.png | wc -l) -eq 5 && ! -e "$tmp/a/seed_section7/charts/conservativeness_UR10e_10.2kg_KOLROBOT_area8.png" ]]'
check "sweep output says where the companions are" 'grep -q "companion studies in seed_fig2/, seed_section7/" "$tmp/a.out"'

check "charts are non-blank PNGs" 'python3 - "$tmp/a/charts" <<"EOF"
import os, sys
d = sys.argv[1]
for f in os.listdir(d):
    if not f.endswith(".png"):
        continue  # the SVG beside each: tests/cli_charts.sh
    b = open(os.path.join(d, f), "rb").read()
    assert b[:8] == b"\x89PNG\r\n\x1a\n" and len(b) > 20000, (f, len(b))
EOF'
check "report.html refers to existing charts only" 'python3 - "$tmp/a" <<"EOF"
import os, re, sys
d = sys.argv[1]
html = open(os.path.join(d, "report.html")).read()
srcs = re.findall(r"<img src=\"([^\"]+)\"", html)
assert len(srcs) >= 150, len(srcs)
assert any(s.startswith("seed_fig2/charts/") for s in srcs) and any(s.startswith("seed_section7/charts/") for s in srcs)
missing = [s for s in srcs if not os.path.exists(os.path.join(d, s))]
assert not missing, missing
EOF'
"$exe" chart "$tmp/missing.sqlite" >/dev/null 2>"$tmp/err"
check "chart of a missing store: status 2" '[[ $? -eq 2 ]]'

# 2. Determinism: one thread gives the same numbers to the last digit.
"$exe" sweep --output "$tmp/b" --threads 1 --quiet --chart-format both >/dev/null 2>&1 || fail "one thread"
check "1 vs 2 threads: results.csv identical" 'cmp -s "$tmp/a/results.csv" "$tmp/b/results.csv"'
check "1 vs 2 threads: permissible_speeds.csv identical" 'cmp -s "$tmp/a/permissible_speeds.csv" "$tmp/b/permissible_speeds.csv"'
"$exe" chart "$tmp/a/results.sqlite" --threads 1 --chart-format both >/dev/null 2>"$tmp/chart.err" || fail "chart: $(cat "$tmp/chart.err")"
check "chart redraws, from the store, the charts a one-thread sweep drew" \
  'cmp -s "$tmp/a/charts/error_histograms.png" "$tmp/b/charts/error_histograms.png" &&
   cmp -s "$tmp/a/charts/force_speed_UR10e_10.2kg_PRMS_area8_free15kg.png" "$tmp/b/charts/force_speed_UR10e_10.2kg_PRMS_area8_free15kg.png"'

# 3. kill -9 in the middle, then run again: the same rows, none twice.
"$exe" sweep --output "$tmp/c" --threads 2 --quiet --no-charts >/dev/null 2>&1 &
pid=$!
if wait_stored "$tmp/c" 100 $pid; then
  kill -9 $pid
  wait $pid 2>/dev/null
  n=$(stored "$tmp/c")
  check "killed part-way ($n stored)" '[[ $n -ge 100 && $n -lt 1500 ]]'
  check "no export after a kill" '[[ ! -e "$tmp/c/results.csv" ]]'
  "$exe" sweep --output "$tmp/c" --threads 2 --quiet --no-charts >"$tmp/c.out" 2>&1 || fail "resume: $(cat "$tmp/c.out")"
  check "resume simulates only what is missing (the 65 companion scenarios were stored)" \
    'grep -q "$((1500 - n)) simulated now, $((n + 65)) from the store" "$tmp/c.out"'
  check "resumed results identical" 'cmp -s "$tmp/a/results.csv" "$tmp/c/results.csv"'
  check "resumed speeds identical" 'cmp -s "$tmp/a/permissible_speeds.csv" "$tmp/c/permissible_speeds.csv"'
  check "no scenario twice" '[[ $(python3 -c "import sqlite3; c=sqlite3.connect(\"$tmp/c/results.sqlite\"); print(c.execute(\"select count(*) - count(distinct key) from scenarios\").fetchone()[0])") -eq 0 ]]'
else
  wait $pid
  fail "the sweep ended before it could be killed"
fi

# 4. Ctrl-C: stops after storing what has finished, exit status 130, run marked interrupted.
"$exe" sweep --output "$tmp/d" --threads 2 --quiet --no-charts >/dev/null 2>"$tmp/d.err" &
pid=$!
if wait_stored "$tmp/d" 100 $pid; then
  kill -INT $pid
  wait $pid
  rc=$?
  check "Ctrl-C exits 130 (got $rc)" '[[ $rc -eq 130 ]]'
  check "Ctrl-C says how to continue" 'grep -q "run the same command again" "$tmp/d.err"'
  check "run marked interrupted" '[[ $(python3 -c "import sqlite3; print(sqlite3.connect(\"$tmp/d/results.sqlite\").execute(\"select status from runs\").fetchone()[0])") == interrupted ]]'
else
  wait $pid
  fail "the sweep ended before Ctrl-C"
fi

# 5. --fresh starts over.
"$exe" sweep --output "$tmp/a" --threads 2 --quiet --fresh --no-charts >"$tmp/f.out" 2>&1 || fail "--fresh"
check "--fresh recomputes everything" 'grep -q "1565 simulated now, 0 from the store" "$tmp/f.out"'
"$exe" sweep --output "$tmp/a" --threads 2 --quiet --no-charts >"$tmp/g.out" 2>&1 || fail "rerun"
check "a finished study reruns from the store" 'grep -q "0 simulated now, 1565 from the store" "$tmp/g.out"'

# 6. A scenario the physics rejects (dt too coarse for the stiff sternum pad) is stored with its reason
#    and the sweep goes on.
cat >"$tmp/coarse.yaml" <<EOF
name: coarse
options: {dt_s: 0.001, output: $tmp/coarse}
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8, 10],
     speeds: {from_mm_s: 100, to_mm_s: 300, step_mm_s: 100}, free_masses_kg: [17.1]}
EOF
"$exe" sweep "$tmp/coarse.yaml" --quiet --no-charts >"$tmp/coarse.out" 2>&1
check "rejected scenarios do not stop the sweep" '[[ $? -eq 0 ]] && grep -q "6 scenarios were rejected" "$tmp/coarse.out"'
check "rejected scenarios stored with the reason" '[[ $(grep -c "rejected: time step" "$tmp/coarse/results.csv") -eq 6 ]]'
check "abdomen still gets its speeds" 'grep -q "^UR10e,10.2,KOLROBOT,10,17.1,free,[0-9]" "$tmp/coarse/permissible_speeds.csv"'

# 6b. masses: kinematics takes m_L and m_D from the robot's kinematics (Khatib): the conversion then
#     recovers the apparent mass that `mass` computes at the same pose.
cat >"$tmp/kin.yaml" <<EOF
name: kin
options: {output: $tmp/kin}
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8],
     speeds: {from_mm_s: 100, to_mm_s: 300, step_mm_s: 100}, free_masses_kg: [17.1], masses: kinematics}
EOF
"$exe" sweep "$tmp/kin.yaml" --quiet --no-charts >/dev/null 2>&1 || fail "kinematic masses study"
"$exe" mass --robot UR10e --payload 10.2kg --json >"$tmp/mass.json" || fail "mass"
check "kinematic masses: m_R* of the conversion = mass's m_R within 2 %" 'python3 - "$tmp" <<"EOF"
import csv, json, sys
d = sys.argv[1]
want = json.load(open(d + "/mass.json"))["apparent_mass_kg"]
got = [float(r["apparent_mass_kg"]) for r in csv.DictReader(open(d + "/kin/results.csv")) if r["apparent_mass_kg"]]
assert got and all(abs(g / want - 1) < 0.02 for g in got), (want, got)
EOF'

# 6c. run_until: features (the default) stops each impact once its features are certain: the same peaks,
#     t0, p and p_app as running the whole contact; a fixed PFMD's impact takes fewer steps and has no
#     contact duration (a free one separates before its features are certain).
for until in features separation; do
  sed -e "s#name: kin#name: until_$until#" -e "s#output: $tmp/kin#output: $tmp/u_$until, run_until: $until#" \
    "$tmp/kin.yaml" >"$tmp/u_$until.yaml"
  "$exe" sweep "$tmp/u_$until.yaml" --quiet --no-charts >/dev/null 2>&1 || fail "run_until: $until"
done
check "run_until: features = separation in every feature, with fewer steps and no contact duration" \
  'python3 - "$tmp" <<"EOF"
import csv, sys
d = sys.argv[1]
a = list(csv.DictReader(open(d + "/u_features/results.csv")))
b = list(csv.DictReader(open(d + "/u_separation/results.csv")))
assert len(a) == len(b) == 6
same = ["peak_force_N", "peak_time_s", "contact_start_s", "momentum_Ns", "momentum_triangle_Ns", "converted_force_N"]
for x, y in zip(a, b):
    assert all(x[k] == y[k] for k in same), (x, y)
    assert int(x["steps"]) <= int(y["steps"]) and float(y["contact_duration_s"]) > 0
    assert x["contact_duration_s"] in ("", y["contact_duration_s"]), (x, y)
    if float(x["free_mass_kg"]) == 0:  # the rebound of a fixed PFMD is what the rule skips
        assert int(x["steps"]) < int(y["steps"]) and x["contact_duration_s"] == "", (x, y)
EOF'
check "run_until: a wrong word names the choices" \
  'sed "s#run_until: features#run_until: later#" "$tmp/u_features.yaml" >"$tmp/u_bad.yaml";
   "$exe" sweep "$tmp/u_bad.yaml" --quiet --no-charts 2>"$tmp/err"; [[ $? -eq 2 ]] && grep -q "features" "$tmp/err"'

# 7. Malformed studies: exit 2, FILE:LINE:COLUMN.
bad() {
  local name="$1" fragment="$2"
  "$exe" sweep "$tmp/$name.yaml" --output "$tmp/bad" --quiet >/dev/null 2>"$tmp/err"
  local rc=$?
  if [[ $rc -eq 2 ]] && grep -qE "$name.yaml:[0-9]+:[0-9]+: .*$fragment" "$tmp/err"; then pass; else fail "$name: status $rc: $(cat "$tmp/err")"; fi
}
head='name: bad
campaigns:'
printf '%s\n  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}, colour: red}\n' "$head" >"$tmp/unknown_axis.yaml"
printf '%s\n  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 300, to_mm_s: 100, step_mm_s: 50}}\n' "$head" >"$tmp/empty_range.yaml"
printf '%s\n  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 0}}\n' "$head" >"$tmp/step_zero.yaml"
printf '%s\n  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}, free_masses_kg: [-3]}\n' "$head" >"$tmp/negative_mass.yaml"
bad unknown_axis "unknown key 'colour'"
bad empty_range "to_mm_s"
bad step_zero "step_mm_s"
bad negative_mass "free_masses_kg|positive|mass"
"$exe" sweep no_such_study --quiet >/dev/null 2>"$tmp/err"
check "unknown study: status 2" '[[ $? -eq 2 ]] && grep -q "no study file" "$tmp/err"'
"$exe" sweep --threads 0 >/dev/null 2>"$tmp/err"
check "--threads 0: status 2" '[[ $? -eq 2 ]] && grep -q -- "--threads" "$tmp/err"'

# 8. init writes a template that sweep runs, and never overwrites.
(cd "$tmp" && "$exe" init mine.yaml >/dev/null) || fail "init"
sed -i "s|output: output/my_study|output: $tmp/mine|" "$tmp/mine.yaml"
"$exe" sweep "$tmp/mine.yaml" --quiet >"$tmp/mine.out" 2>&1 || fail "sweep of the template: $(cat "$tmp/mine.out")"
check "template study runs" '[[ $(rows "$tmp/mine/results.csv") -eq 26 ]]'
(cd "$tmp" && "$exe" init mine.yaml >/dev/null 2>&1)
check "init never overwrites" '[[ $? -eq 2 ]]'

finish
