#!/usr/bin/env bash
# tests/cli_uncertainty.sh PFMD_EXPLORER CASES_DIR: Monte Carlo over tolerances (issue 17, item 3). A study's
# `uncertainty:` writes uncertainty.csv with ordered percentiles and P(conservative) in [0, 1]; with every
# tolerance zero-width the samples are the deterministic scenario (P 0 or 1 as its conservative flag, the
# percentiles its speed); the same seed gives byte-identical files with 1 and 2 threads and after a kill -9
# and a resume; another seed other samples; bad blocks are errors naming file and key; with `sobol: true`
# sobol.csv, summary.json's sobol and a chart per set-up (item 4), a zero-width tolerance's indices 0;
# p_conservative_map.csv (P(conservative) per set-up, free mass and speed) as a hand count of results.csv's
# conversions of samples 1..n, the deterministic dx_abs >= 0 with zero-width tolerances, its chart beside
# sample 1's Δx_rel map in report.html.
set -u
exe=${1:?usage: cli_uncertainty.sh PATH/TO/pfmd-explorer CASES_DIR}
cases=${2:?usage: cli_uncertainty.sh PATH/TO/pfmd-explorer CASES_DIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"
export PFMD_CASES=$cases

campaign='campaigns:
  - robot: UR10e
    payloads_kg: [10.2]
    devices: [KOLROBOT]
    body_areas: [8, 25]
    free_masses_kg: [6, 17]
    speeds: {from_mm_s: 100, to_mm_s: 600, step_mm_s: 100}'
cat >"$tmp/mc.yaml" <<YAML
name: mc
uncertainty:
  samples: 24
  seed: 7
  parameters:
    guide_friction: {uniform: [0 N, 5 N]}
    pad_stiffness: {normal_relative: 0.1}
    joint_stiffness: {uniform_relative: 0.3}
    drive_mass: {lognormal_relative: 0.2}
$campaign
YAML
"$exe" sweep "$tmp/mc.yaml" --threads 2 --quiet --output "$tmp/a" >"$tmp/a.out" 2>&1
check "an uncertainty study runs" "[[ $? -eq 0 ]]"
python3 - "$tmp/a" >"$tmp/check.out" 2>&1 <<'PY'
import csv, json, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(out + "/uncertainty.csv")))
head = open(out + "/uncertainty.csv").readline().strip()
assert head == ("robot,payload_kg,device,body_area,free_mass_kg,method,samples,samples_without_speed,"
                "samples_extrapolated,speed_p05_mm_s,speed_p50_mm_s,speed_p95_mm_s,p_conservative,"
                "p_conservative_samples"), head
assert len(rows) == 2 * (1 + 2 * 4), len(rows)  # per area: fixed, and 4 methods per free mass
for r in rows:
    assert int(r["samples"]) == 24, r
    p05, p50, p95 = (float(r[k]) for k in ("speed_p05_mm_s", "speed_p50_mm_s", "speed_p95_mm_s"))
    assert p05 <= p50 <= p95, r
    if r["method"] in ("converted", "converted_triangle"):
        assert 0 <= float(r["p_conservative"]) <= 1, r
    else:
        assert r["p_conservative"] == "", r
# the spread is real: the fixed PFMD's speed varies with c_D, m_D, c_T
fixed = [r for r in rows if r["method"] == "fixed"]
assert all(float(r["speed_p95_mm_s"]) > float(r["speed_p05_mm_s"]) for r in fixed), fixed
# P(conservative) per set-up from permissible_speeds.csv's own flags, sample by sample
speeds = list(csv.DictReader(open(out + "/permissible_speeds.csv")))
for r in rows:
    if r["method"] not in ("converted", "converted_triangle"):
        continue
    flags = [s["conservative"] for s in speeds if s["method"] == r["method"] and s["body_area"] == r["body_area"]
             and s["free_mass_kg"] == r["free_mass_kg"]]
    assert len(flags) == 24 and abs(flags.count("yes") / 24 - float(r["p_conservative"])) < 1e-12, (r, flags)
    assert r["p_conservative_samples"] == "24", r
# the percentiles recomputed from the samples' own speeds (GSL's linear interpolation between order
# statistics), and the counts of what they leave out or extrapolate
def quantile(v, f):
    v = sorted(v); d = (len(v) - 1) * f; i = int(d)
    return v[i] if i + 1 == len(v) else (1 - (d - i)) * v[i] + (d - i) * v[i + 1]
for r in rows:
    group = [s for s in speeds if s["method"] == r["method"] and s["body_area"] == r["body_area"]
             and s["free_mass_kg"] == r["free_mass_kg"]]
    have = [float(s["permissible_speed_mm_s"]) for s in group if s["permissible_speed_mm_s"] != ""]
    assert int(r["samples"]) == len(have) and int(r["samples_without_speed"]) == 24 - len(have), r
    assert int(r["samples_extrapolated"]) == sum(s["extrapolated"] == "yes" for s in group), r
    for key, f in (("speed_p05_mm_s", 0.05), ("speed_p50_mm_s", 0.5), ("speed_p95_mm_s", 0.95)):
        assert abs(float(r[key]) - quantile(have, f)) < 1e-9 * quantile(have, f), (key, r)
u = json.load(open(out + "/summary.json"))["uncertainty"]
assert u["samples"] == 24 and u["seed"] == 7 and set(u["p_conservative"]) == {"converted", "converted_triangle"}
assert all(0 <= v <= 1 for v in u["p_conservative"].values()), u
# every sample's drawn values are columns of permissible_speeds.csv; friction 0-5 N on the free PFMD only
free = [float(s["sample_guide_friction_N"]) for s in speeds if s["free_mass_kg"] != "0"]
assert 0 <= min(free) and max(free) <= 5 and max(free) - min(free) > 4, (min(free), max(free))
assert all(float(s["sample_guide_friction_N"]) == 0 for s in speeds if s["free_mass_kg"] == "0")
print("ok")
PY
check "percentiles ordered, P(conservative) in [0, 1] and as the samples' flags, summary.json" \
  "grep -qx ok '$tmp/check.out' || { cat '$tmp/check.out'; false; }"
check "report.html has the uncertainty table" "grep -q '<h2>Uncertainty: 24 samples</h2>' '$tmp/a/report.html'"

# P(conservative) over speed x free mass (p_conservative_map.csv): in [0, 1], counted as a hand count of
# results.csv's own conversions (dx_abs >= 0) of samples 0..n-1; the listed samples_* from the file sum up
map_check='
import csv, sys
def hand(out, samples):
    res = list(csv.DictReader(open(out + "/results.csv")))
    rows = list(csv.DictReader(open(out + "/p_conservative_map.csv")))
    assert open(out + "/p_conservative_map.csv").readline().strip() == ("robot,payload_kg,device,body_area,"
        "free_mass_kg,speed_mm_s,method,samples_compared,samples_force_conservative,p_force_conservative")
    speeds = sorted({float(r["speed_mm_s"]) for r in res})
    masses = sorted({r["free_mass_kg"] for r in res if r["free_mass_kg"] != "0"})
    areas = sorted({r["body_area"] for r in res})
    assert len(rows) == len(areas) * len(masses) * len(speeds) * 2, len(rows)
    for r in rows:
        col = "dx_abs_N" if r["method"] == "converted" else "dx_abs_triangle_N"
        cells = [x for x in res if x["body_area"] == r["body_area"] and x["free_mass_kg"] == r["free_mass_kg"]
                 and float(x["speed_mm_s"]) == float(r["speed_mm_s"]) and int(x["sample_index"]) < samples
                 and x[col] != ""]
        yes = sum(float(x[col]) >= 0 for x in cells)
        assert int(r["samples_compared"]) == len(cells) and int(r["samples_force_conservative"]) == yes, (r, len(cells), yes)
        p = float(r["p_force_conservative"])
        assert 0 <= p <= 1 and abs(p - yes / len(cells)) < 1e-15, r
    return rows
'
python3 - "$tmp/a" >"$tmp/map.out" 2>&1 <<PY
$map_check
rows = hand(sys.argv[1], 24)
assert all(r["samples_compared"] == "24" for r in rows)
print("ok", len(rows))
PY
check "p_conservative_map.csv: P(conservative) per cell in [0, 1], as a hand count from results.csv" \
  "grep -q '^ok 48' '$tmp/map.out' || { cat '$tmp/map.out'; false; }"
check "report.html: sample 1's Δx_rel map beside the P(conservative) map, per set-up" \
  "for a in 8 25; do [[ -s $tmp/a/charts/p_conservative_UR10e_10.2kg_KOLROBOT_area\$a.svg && -s $tmp/a/charts/conservativeness_UR10e_10.2kg_KOLROBOT_area\$a.svg ]] &&
     grep -A3 '<div class=pair>' $tmp/a/report.html | grep -q \"p_conservative_UR10e_10.2kg_KOLROBOT_area\$a\" || exit 1; done;
   grep -q 'sample 1 of 24' $tmp/a/charts/conservativeness_UR10e_10.2kg_KOLROBOT_area8.svg &&
   grep -q 'P(conservative) \[-\] (share of samples, n = 24)' $tmp/a/charts/p_conservative_UR10e_10.2kg_KOLROBOT_area8.svg"

# the same seed: byte-identical files with 1 thread, and after a kill -9 and a resume
"$exe" sweep "$tmp/mc.yaml" --threads 1 --quiet --no-charts --output "$tmp/b" >/dev/null 2>&1
for f in uncertainty.csv permissible_speeds.csv results.csv; do
  check "$f: 1 and 2 threads give the same bytes" "cmp -s '$tmp/a/$f' '$tmp/b/$f'"
done
"$exe" sweep "$tmp/mc.yaml" --threads 1 --quiet --no-charts --output "$tmp/c" >/dev/null 2>&1 &
pid=$!
if wait_stored "$tmp/c" 200 $pid; then
  kill -9 $pid
  wait $pid 2>/dev/null
  n=$(stored "$tmp/c")
  check "killed part-way ($n of 1248 stored)" "[[ $n -ge 200 && $n -lt 1248 ]]"
  "$exe" sweep "$tmp/mc.yaml" --threads 2 --quiet --no-charts --output "$tmp/c" >"$tmp/c.out" 2>&1
  check "the resume reuses the stored samples" "grep -q 'from the store' '$tmp/c.out'"
  for f in uncertainty.csv permissible_speeds.csv results.csv; do
    check "$f: the same bytes after a kill and a resume" "cmp -s '$tmp/a/$f' '$tmp/c/$f'"
  done
else
  fail "the sweep ended before it could be killed"
fi
sed 's/seed: 7/seed: 8/' "$tmp/mc.yaml" >"$tmp/mc8.yaml"
"$exe" sweep "$tmp/mc8.yaml" --quiet --no-charts --output "$tmp/d" >/dev/null 2>&1
check "another seed draws other samples" "! cmp -s '$tmp/a/uncertainty.csv' '$tmp/d/uncertainty.csv'"

# zero-width tolerances: every sample is the deterministic scenario at guide friction 3 N
cat >"$tmp/zero.yaml" <<YAML
name: zero
uncertainty:
  samples: 5
  parameters:
    guide_friction: {uniform: [3 N, 3 N]}
    pad_stiffness: {normal_relative: 0}
    joint_stiffness: {uniform_relative: 0}
$campaign
YAML
cat >"$tmp/det.yaml" <<YAML
name: det
vary:
  guide_friction: [3 N]
$campaign
YAML
"$exe" sweep "$tmp/zero.yaml" --quiet --no-charts --output "$tmp/z" >/dev/null 2>&1
"$exe" sweep "$tmp/det.yaml" --quiet --no-charts --output "$tmp/det" >/dev/null 2>&1
python3 - "$tmp/z" "$tmp/det" >"$tmp/zero.out" 2>&1 <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/uncertainty.csv")))
det = list(csv.DictReader(open(sys.argv[2] + "/permissible_speeds.csv")))
seen = set()
for r in rows:
    d = [s for s in det if s["method"] == r["method"] and s["body_area"] == r["body_area"]
         and s["free_mass_kg"] == r["free_mass_kg"]]
    assert len(d) == 1, (r, d)
    v = float(d[0]["permissible_speed_mm_s"])
    for k in ("speed_p05_mm_s", "speed_p50_mm_s", "speed_p95_mm_s"):
        assert abs(float(r[k]) - v) <= 1e-9 * v, (r, v)
    if r["method"] in ("converted", "converted_triangle"):
        want = 1.0 if d[0]["conservative"] == "yes" else 0.0
        assert float(r["p_conservative"]) == want, (r, d[0])
        seen.add(want)
print("ok", sorted(seen))
PY
check "zero-width tolerances give the deterministic speeds and P(conservative) 0 or 1" \
  "grep -q '^ok' '$tmp/zero.out' || { cat '$tmp/zero.out'; false; }"
python3 - "$tmp/z" "$tmp/det" >"$tmp/zmap.out" 2>&1 <<PY
$map_check
rows = hand(sys.argv[1], 5)
det = list(csv.DictReader(open(sys.argv[2] + "/results.csv")))
seen = set()
for r in rows:
    col = "dx_abs_N" if r["method"] == "converted" else "dx_abs_triangle_N"
    d = [x for x in det if x["body_area"] == r["body_area"] and x["free_mass_kg"] == r["free_mass_kg"]
         and float(x["speed_mm_s"]) == float(r["speed_mm_s"])]
    assert len(d) == 1 and r["samples_compared"] == "5", (r, d)
    want = 1.0 if float(d[0][col]) >= 0 else 0.0
    assert float(r["p_force_conservative"]) == want, (r, d[0][col])
    seen.add(want)
print("ok", sorted(seen))
PY
check "zero-width tolerances: the map is the deterministic study's dx_abs >= 0, 0 or 1 at every cell" \
  "grep -q '^ok' '$tmp/zmap.out' || { cat '$tmp/zmap.out'; false; }"

# bad blocks: status 2, the file and the key
bad() { # $1: what, $2: the block's parameters line, $3: expected text
  printf 'name: bad\nuncertainty:\n  samples: 4\n  parameters:\n    %s\n%s\n' "$2" "$campaign" >"$tmp/bad.yaml"
  "$exe" sweep "$tmp/bad.yaml" --quiet --output "$tmp/bad" >"$tmp/bad.out" 2>&1
  local rc=$?
  printf '%s\n' "$3" >"$tmp/want"
  check "$1: status 2 and the message" "[[ $rc -eq 2 ]] && grep -qF -f '$tmp/want' '$tmp/bad.out' && grep -qF 'bad.yaml:5:' '$tmp/bad.out' || { cat '$tmp/bad.out'; false; }"
}
bad "an unknown distribution" "pad_stiffness: {gauss: 0.1}" "give one distribution"
bad "a relative spread too wide" "pad_stiffness: {uniform_relative: 1.5}" "uniform_relative"
bad "lo above hi" "guide_friction: {uniform: [5 N, 1 N]}" "uniform needs lo <= hi"
bad "a normal reaching zero" "spring: {normal: [25 N/mm, 10 N/mm]}" "must stay positive"
bad "a value of the wrong kind" "guide_friction: {uniform: [0 N, 5 kg]}" "guide_friction: expected a force"
bad "pad_exponent on a Kelvin-Voigt pad" "pad_exponent: {normal_relative: 0.1}" "pad_exponent makes no sense"
# Sobol' indices (item 4): the Saltelli design's extra samples; a zero-width parameter explains nothing
cat >"$tmp/sobol.yaml" <<YAML
name: sobol
uncertainty:
  samples: 12
  seed: 2
  sobol: true
  parameters:
    joint_stiffness: {uniform_relative: 0.3}
    guide_friction: {uniform: [0 N, 5 N]}
    spring: {uniform_relative: 0}
$campaign
YAML
"$exe" sweep "$tmp/sobol.yaml" --quiet --output "$tmp/s" >"$tmp/s.out" 2>&1
check "a Sobol' study runs: 12 x (3 + 2) samples per set-up, 2160 scenarios" "grep -q '^2160 scenarios' '$tmp/s.out' || { cat '$tmp/s.out'; false; }"
python3 - "$tmp/s" >"$tmp/sobol.out" 2>&1 <<'PY'
import csv, json, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(out + "/sobol.csv")))
assert open(out + "/sobol.csv").readline().strip() == ("robot,payload_kg,device,body_area,free_mass_kg,method,output,"
                                                       "rows_used,variance,parameter,first_order,total")
assert len(rows) == 2 * 2 * 2 * 3, len(rows)  # areas x free masses x conversions x parameters
for r in rows:
    assert int(r["rows_used"]) == 12 and float(r["variance"]) > 0, r
    if r["parameter"] == "spring_N_per_m":  # zero width: f(AB_i) = f(A) exactly
        assert float(r["first_order"]) == 0 and float(r["total"]) == 0, r
    else:  # Jansen's total is a mean of squares; a first order from 12 samples may stray (summary says so)
        assert float(r["total"]) >= 0 and abs(float(r["first_order"])) < 5, r
# the two real tolerances share the variance: their totals are not both negligible
for area in ("8", "25"):
    tot = sum(float(r["total"]) for r in rows if r["body_area"] == area and r["parameter"] != "spring_N_per_m"
              and r["method"] == "converted" and r["free_mass_kg"] == "17")
    assert tot > 0.5, (area, tot)
s = json.load(open(out + "/summary.json"))["sobol"]
assert s["design_rows"] == 60 and len(s["indices"]) == 8, s
assert "estimates from 12 samples" in s["precision"] and "(0.29 here)" in s["precision"], s["precision"]
assert json.load(open(out + "/summary.json"))["uncertainty"]["samples"] == 12
print("ok")
PY
check "sobol.csv and summary.json: indices in range, zero for a zero-width tolerance" \
  "grep -qx ok '$tmp/sobol.out' || { cat '$tmp/sobol.out'; false; }"
python3 - "$tmp/s" >"$tmp/smap.out" 2>&1 <<PY
$map_check
rows = hand(sys.argv[1], 12)  # the design's A rows only, not Saltelli's 48 others
assert all(r["samples_compared"] == "12" for r in rows)
print("ok")
PY
check "p_conservative_map.csv of a Sobol' design counts samples 1..n only" \
  "grep -qx ok '$tmp/smap.out' || { cat '$tmp/smap.out'; false; }"
check "a Sobol' chart per set-up, shown in report.html" \
  "[[ -s '$tmp/s/charts/sobol_UR10e_10.2kg_KOLROBOT_area8.svg' && -s '$tmp/s/charts/sobol_UR10e_10.2kg_KOLROBOT_area25.svg' ]] &&
   grep -q 'sobol_UR10e_10.2kg_KOLROBOT_area25' '$tmp/s/report.html'"
# a relative tolerance around kinematic masses (`masses: kinematics`) is drawn once, around them
kin='campaigns:
  - {robot: UR10e, payloads_kg: [5], devices: [KOLROBOT], body_areas: [8], masses: kinematics, free: false,
     speeds: {from_mm_s: 100, to_mm_s: 300, step_mm_s: 100}}'
printf 'name: kin\nuncertainty:\n  samples: 3\n  parameters:\n    drive_mass: {uniform_relative: 0.2}\n    pad_stiffness: {uniform_relative: 0.5}\n%s\n' "$kin" >"$tmp/kin.yaml"
printf 'name: kin0\n%s\n' "$kin" >"$tmp/kin0.yaml"
"$exe" sweep "$tmp/kin.yaml" --quiet --no-charts --output "$tmp/kin" >/dev/null 2>&1
"$exe" sweep "$tmp/kin0.yaml" --quiet --no-charts --output "$tmp/kin0" >/dev/null 2>&1
check "each sample drawn once, around the kinematic m_D and the pad's c_D" "python3 - '$tmp' <<'PY'
import csv, json, sys
nominal = json.load(open(sys.argv[1] + '/kin0/summary.json'))['configurations'][0]['parameters']
rows = list(csv.DictReader(open(sys.argv[1] + '/kin/permissible_speeds.csv')))
for column, name, f in (('sample_drive_mass_kg', 'drive_mass_kg', 0.2), ('sample_pad_stiffness_N_per_m', 'pad_stiffness_N_per_m', 0.5)):
    r = sorted(float(x[column]) / nominal[name] - 1 for x in rows)
    # Latin hypercube: one sample in each third of the band [-f, f]
    assert len(r) == 3 and all(-f + 2 * f * k / 3 <= r[k] < -f + 2 * f * (k + 1) / 3 for k in range(3)), (column, r)
PY"
finish
