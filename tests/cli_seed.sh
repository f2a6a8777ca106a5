#!/usr/bin/env bash
# tests/cli_seed.sh EXE [CASES]: the seed's published results as the default cases reproduce them (issue 9).
#
# Runs the default study (the test plan, seed §6) with its companions cases/studies/seed_fig2.yaml (seed §3,
# Fig. 2) and cases/studies/seed_section7.yaml (seed §7, Fig. 10), and pins the reproduced figures of
# cases/calibration/README.md ("seed vs pfmd-explorer"):
#   - regression pins: each reproduced number within a band around the value recorded there (speeds 2 %,
#     gains 2 percentage points, mean errors 1.5 points / 2 N, shares 5 points), so that a change of the
#     physics or of cases/ that moves a published comparison is seen;
#   - the seed's claims the calibration reproduces, within the issue's tolerances (speeds 3 %, gains
#     5 points, share conservative 10 points, mean errors 5 points), and the seed's orderings.
# The targets the calibration does not reach (README.md, "Findings": Fig. 2's fixed speed and converted
# gain, the triangle's §7 speed and mean absolute error) are pinned as regressions only; the table's 9 of 13
# within tolerance is checked.
# It also checks the table the program writes (summary.json "seed_comparison", report.html) against the
# figures computed here from permissible_speeds.csv and the published ones.
# CASES defaults to the cases/ folder beside this script. Prints "N passed, M failed"; exit status 1 on a
# failure.
set -u
exe="$1"
cases="${2:-$(cd "$(dirname "$0")/../cases" && pwd)}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
# The default study runs its companions seed_fig2 and seed_section7 into plan/seed_fig2, plan/seed_section7.
if ! "$exe" sweep seed_test_plan --cases "$cases" --output "$tmp/plan" --quiet --threads 2 >"$tmp/plan.log" 2>&1; then
  echo "FAIL: sweep seed_test_plan: $(cat "$tmp/plan.log")"
  fails=1
fi

python3 - "$tmp" "$fails" <<'EOF'
import csv, json, os, sys

tmp, sweep_failed = sys.argv[1], int(sys.argv[2])
passed = failed = 0

# The reproduced values, as recorded in cases/calibration/README.md ("seed vs pfmd-explorer"). Issue 16
# moved them on purpose: the mechanisms of the seed's set-up (stop drive with the Table 3 thresholds in
# (b) and (c), the structured free body, the guides' friction) calibrated within their plausible bands;
# then the stop's trip at the worst phase of the controller's cycle (reaction 9 -> 8 ms) moved (b) and (c) a little.
FIG2_FIXED, FIG2_FREE7, FIG2_FREE18 = 225.47, 531.57, 404.92          # mm/s (issue 9: 220.81, 489.77, 358.55)
FIG2_CONV7, FIG2_CONV18 = 491.48, 353.56                             # mm/s (issue 9: 485.55, 348.41)
FIG2_GAIN_FREE, FIG2_GAIN_CONV = 0.7959, 0.5681                      # seed: 0.76, 0.74 (issue 9: 0.6238, 0.5779)
S7_FIXED, S7_FREE, S7_CONV, S7_TRI = 335.06, 565.55, 537.54, 501.81  # seed: 340, 553, 544, 535 mm/s (fixed-phase trip: 335.47, 564.92, 540.10, 499.35)
PLAN_P_REL, PLAN_P_ABS, PLAN_P_SHARE = 0.1063, 14.97, 0.8133         # seed: 0.13, 12 N, 0.90 (issue 9: -0.0006, 2.00, 0.431)
PLAN_T_REL, PLAN_T_ABS, PLAN_T_SHARE = 0.1711, 26.45, 0.9067         # seed: 0.15, 13 N, - (issue 9: 0.0835, 15.11, 0.980)


def check(name, ok, detail=""):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAIL: %s %s" % (name, detail))


def speeds(study):
    path = os.path.join(tmp, "plan", study, "permissible_speeds.csv")
    out = {}
    if os.path.exists(path):
        for r in csv.DictReader(open(path)):
            out[(float(r["free_mass_kg"]), r["method"])] = float(r["permissible_speed_mm_s"] or "nan")
    return out


def near_rel(name, value, expected, tol):
    check(name, abs(value / expected - 1) <= tol, "%.2f, expected %.2f +- %.1f %%" % (value, expected, 100 * tol))


def near_abs(name, value, expected, tol, unit=""):
    check(name, abs(value - expected) <= tol, "%.4g%s, expected %.4g +- %.3g%s" % (value, unit, expected, tol, unit))


check("the default study and its companions ran", sweep_failed == 0)
f2, s7 = speeds("seed_fig2"), speeds("seed_section7")
try:
    # ---- Fig. 2: UR10e 6.9 kg, back of the hand (25), limit 280 N -----------------------------------
    fixed = f2[(0.0, "fixed")]
    g_free, g_conv = f2[(18.0, "free")] / fixed - 1, f2[(18.0, "converted")] / fixed - 1
    # regression pins (README.md, reproduced values)
    near_rel("fig2 fixed", fixed, FIG2_FIXED, 0.02)
    near_rel("fig2 free 7 kg", f2[(7.0, "free")], FIG2_FREE7, 0.02)
    near_rel("fig2 free 18 kg", f2[(18.0, "free")], FIG2_FREE18, 0.02)
    near_rel("fig2 converted 7 kg", f2[(7.0, "converted")], FIG2_CONV7, 0.02)
    near_rel("fig2 converted 18 kg", f2[(18.0, "converted")], FIG2_CONV18, 0.02)
    near_abs("fig2 gain free 18 kg", g_free, FIG2_GAIN_FREE, 0.02)
    near_abs("fig2 gain converted 18 kg", g_conv, FIG2_GAIN_CONV, 0.02)
    # the seed's claims reproduced: the 7 kg free curve below the 18 kg one (lower force, higher speed);
    # the conversion slightly conservative (converted gain below the free gain, seed 74 % < 76 %)
    check("fig2: 7 kg free curve below the 18 kg one", f2[(7.0, "free")] > f2[(18.0, "free")])
    check("fig2: converted 7 kg curve below the 7 kg free one", f2[(7.0, "converted")] <= f2[(7.0, "free")])
    check("fig2: conversion conservative at 18 kg (converted gain <= free gain)", g_conv <= g_free)
    # the seed's margin of 2 points is missed since the structured free body lowers the free peak, which the
    # seed's rigid-carrier model of Fig. 2 did not (README.md, Findings 1): a regression pin only
    near_abs("fig2: margin free - converted gain (seed: 2 points)", g_free - g_conv, FIG2_GAIN_FREE - FIG2_GAIN_CONV, 0.02)
    near_abs("fig2 gain free 18 kg vs the seed's 76 % (5 points)", g_free, 0.76, 0.05)

    # ---- Section 7: UR10e 10.2 kg, sternum (8), limit 280 N, m_H 17.1 kg -----------------------------
    fixed7, free7 = s7[(0.0, "fixed")], s7[(17.1, "free")]
    conv7, tri7 = s7[(17.1, "converted")], s7[(17.1, "converted_triangle")]
    near_rel("s7 fixed", fixed7, S7_FIXED, 0.02)
    near_rel("s7 free", free7, S7_FREE, 0.02)
    near_rel("s7 converted", conv7, S7_CONV, 0.02)
    near_rel("s7 converted_triangle", tri7, S7_TRI, 0.02)
    near_rel("s7 fixed vs the seed's 340 mm/s (3 %)", fixed7, 340.0, 0.03)
    near_rel("s7 free vs the seed's 553 mm/s (3 %)", free7, 553.0, 0.03)
    near_rel("s7 converted vs the seed's 544 mm/s (3 %)", conv7, 544.0, 0.03)
    check("s7: ordering triangle <= converted <= free (seed 535 < 544 < 553)", tri7 <= conv7 <= free7 * 1.0005,
          "%.1f, %.1f, %.1f" % (tri7, conv7, free7))
except KeyError as e:
    check("permissible speeds present", False, str(e))

# ---- the test plan (default study): conversion errors against the free simulation -------------------
path = os.path.join(tmp, "plan", "summary.json")
if os.path.exists(path):
    s = json.load(open(path))
    m, t = s["momentum"], s["triangle"]
    check("test plan: 1200 conversions", m["count"] == 1200 and t["count"] == 1200)
    near_abs("plan mean dx_rel with p", m["mean_dx_rel"], PLAN_P_REL, 0.015)
    near_abs("plan mean dx_abs with p [N]", m["mean_dx_abs_N"], PLAN_P_ABS, 2.0, " N")
    near_abs("plan share conservative with p", m["share_conservative"], PLAN_P_SHARE, 0.05)
    near_abs("plan mean dx_rel with p_app", t["mean_dx_rel"], PLAN_T_REL, 0.015)
    near_abs("plan mean dx_abs with p_app [N]", t["mean_dx_abs_N"], PLAN_T_ABS, 2.0, " N")
    near_abs("plan share conservative with p_app", t["share_conservative"], PLAN_T_SHARE, 0.05)
    # the seed's claims reproduced: p_app more conservative than p (§6.2: 15 % / 13 N vs 13 % / 12 N), and
    # the seed's measured conversion errors within the issue's tolerances (p_app's 13 N is out of reach:
    # README.md, Findings 2, pinned as a regression only)
    check("plan: p_app more conservative than p", t["mean_dx_rel"] > m["mean_dx_rel"] and
          t["mean_dx_abs_N"] > m["mean_dx_abs_N"])
    near_abs("plan share conservative with p vs the seed's 90 % (10 points)", m["share_conservative"], 0.90, 0.10)
    near_abs("plan mean dx_rel with p vs the seed's 13 % (5 points)", m["mean_dx_rel"], 0.13, 0.05)
    near_abs("plan mean dx_abs with p vs the seed's 12 N (5 N)", m["mean_dx_abs_N"], 12.0, 5.0, " N")
    near_abs("plan mean dx_rel with p_app vs the seed's 15 % (5 points)", t["mean_dx_rel"], 0.15, 0.05)
else:
    check("test plan summary.json", False)

# ---- the program's own table "seed vs pfmd-explorer" (summary.json, report.html) -------------------------
# Every published figure of the three study files once, with the value computed above from the exports
# and the verdict of the issue's tolerances.
try:
    rows = {(r["study"], r["quantity"], r["method"], r.get("free_mass_kg", 0)): r for r in s["seed_comparison"]}
    check("seed_comparison: 13 published figures", len(rows) == 13 == len(s["seed_comparison"]), str(len(rows)))
    def row(study, quantity, method, mass=0):
        return rows[(study, quantity, method, mass)]
    def agrees(name, r, published, reproduced, tol, within):
        ok = abs(r["published"] - published) < 1e-9 and abs(r["reproduced"] - reproduced) <= 1e-6 * max(1, abs(reproduced)) \
             and abs(r["tolerance"] - tol) < 1e-9 and r["result"] == ("within" if within else "outside")
        check("seed_comparison " + name, ok, str(r))
    agrees("fig2 fixed", row("seed_fig2", "speed_mm_s", "fixed"), 261, fixed, 0.03, abs(fixed / 261 - 1) <= 0.03)
    agrees("fig2 gain free 18", row("seed_fig2", "gain", "free", 18), 0.76, g_free, 0.05, abs(g_free - 0.76) <= 0.05)
    agrees("fig2 gain converted 18", row("seed_fig2", "gain", "converted", 18), 0.74, g_conv, 0.05,
           abs(g_conv - 0.74) <= 0.05)
    r = row("seed_fig2", "faster_than", "free", 7)
    check("seed_comparison fig2 7 kg faster than 18 kg", r["result"] == "within" and r["reproduced"] == 1, str(r))
    for method, mass, pub, val in (("fixed", 0, 340, fixed7), ("free", 17.1, 553, free7), ("converted", 17.1, 544, conv7),
                                   ("converted_triangle", 17.1, 535, tri7)):
        agrees("s7 " + method, row("seed_section7", "speed_mm_s", method, mass), pub, val, 0.03, abs(val / pub - 1) <= 0.03)
    for method, e in (("converted", m), ("converted_triangle", t)):
        pub_rel, pub_abs = (0.13, 12) if method == "converted" else (0.15, 13)
        agrees("plan rel " + method, row("seed_test_plan", "mean_dx_rel", method), pub_rel, e["mean_dx_rel"], 0.05,
               abs(e["mean_dx_rel"] - pub_rel) <= 0.05)
        agrees("plan abs " + method, row("seed_test_plan", "mean_dx_abs_N", method), pub_abs, e["mean_dx_abs_N"], 5,
               abs(e["mean_dx_abs_N"] - pub_abs) <= 5)
    agrees("plan share", row("seed_test_plan", "share_conservative", "converted"), 0.90, m["share_conservative"], 0.10,
           abs(m["share_conservative"] - 0.90) <= 0.10)
    # every figure the calibration misses says why (the study files' `note:`, README.md "Findings")
    unexplained = [r["figure"] for r in s["seed_comparison"] if r["result"] == "outside" and not r.get("remark")]
    check("every figure outside its tolerance has a remark", not unexplained, str(unexplained))
    html = open(os.path.join(tmp, "plan", "report.html"), encoding="utf-8").read()
    table = html[html.find("<h2>Seed vs pfmd-explorer</h2>"):]
    table = table[:table.find("</table>")]
    check("report.html: the table 'seed vs pfmd-explorer' with one row per figure",
          table.count("<tr>") == 14 and table.count(">within<") + table.count(">outside<") == 13)
    check("report.html: the §7 fixed speed as computed", ("%.1f mm/s" % fixed7) in table)
    check("report.html and summary.json: the stop drive's caveat (the worst phase of the controller's cycle)",
          "<b>Model caveat</b>" in html and "worst phase" in s.get("model_caveat", ""))
    within = sum(r["result"] == "within" for r in s["seed_comparison"])
    check("seed_comparison: 9 of 13 published figures within tolerance (README.md)", within == 9, str(within))
except (KeyError, NameError, TypeError) as e:
    check("seed_comparison present and complete", False, repr(e))

print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
EOF
