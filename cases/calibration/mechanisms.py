"""cases/calibration/mechanisms.py: the recalibration of issue 16, item 5, and the mechanism table of item 6.

The mechanisms' parameters (free-body front and coupling, fixed mount, stop drive reaction and braking, guide
friction) live in devices.yaml and robots.yaml; this module writes trial values into a scratch copy of cases/
(calibrate.Trial), scores the 13 published figures of the three seed studies at once (their `published:`
blocks: Fig. 2, Section 7, the test plan), searches inside each parameter's documented plausible band
(BANDS), and writes the ablation table with the digests of the cases and study it was computed from
(mechanisms.csv, read by the report layer). Python 3 standard library only; README.md, "Recalibration".
"""
import json
import math
import os
import re

# Plausible bands, each with its source (the basis texts of devices.yaml and robots.yaml say the same).
# name: (low, high, file, what)
BANDS = {
    "a": (4.9, 5.5, "robots.yaml", "UR10e arm share of m_L: Khatib's link side at the Table 2 pose 4.90-5.43 kg"),
    "m_D": (2.7, 13.6, "robots.yaml", "Khatib with the assumed rotor inertias (2.7 kg) up to the moving mass "
            "29.1 kg - m_L at 10.2 kg"),
    "c_T": (141.0, 260.0, "robots.yaml", "harmonic-drive joint stiffness on the tool axis (README step 3)"),
    "c_D": (370.0, 3000.0, "materials.yaml", "SH70 under the 50 mm face: flat punch 370 N/mm, E A / t for t >= 3.6 mm"),
    "d_D": (30.0, 400.0, "materials.yaml", "not identified by the seed's figures (README, Parameters)"),
    "front_kg": (1.0, 3.0, "devices.yaml", "front mass: PFMD housing, bumper and load cell (seed §4)"),
    "coupling_N_per_mm": (20.0, 200.0, "devices.yaml", "bolted PFMD on a carrier plate with clamped weights"),
    "coupling_damping_N_s_per_m": (5.0, 200.0, "devices.yaml", "structural loss factor 0.02-0.2 of that joint"),
    "mount_kg": (10.0, 40.0, "devices.yaml", "guides and ground plate on the holding industrial robot"),
    "mount_N_per_mm": (1000.0, 10000.0, "devices.yaml", "large robots' flange stiffness 1-10 N/um"),
    "mount_damping_N_s_per_m": (50.0, 2000.0, "devices.yaml", "structural loss factor 0.02-0.2"),
    "reaction_ms": (2.0, 250.0, "robots.yaml", "filtering of the force estimate; UR's 250 ms worst case"),
    "brake_m_s2": (2.0, 20.0, "robots.yaml", "a stop ramp of 0.1-0.3 s from the test speeds"),
    "guide_static_N": (1.0, 3.0, "devices.yaml", "seed §4: static friction approximately 2 N"),
    "guide_sliding_N": (0.2, 2.0, "devices.yaml", "sliding below static on low-friction guides"),
}
# No mechanism: a rigid carrier and mount, the passive drive, Kelvin-Voigt pads (the seed's simple model).
NONE = {"structure": False, "mount": False, "drive": "passive", "pads": "", "friction": False}
TODAY_GUIDE_N = 2.0   # without the friction mechanism: static = sliding = the seed's "approximately 2 N" (§4)


def _read(path):
    with open(path) as f:
        return f.read()


def _write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def _set_key(text, key, value, count=0):
    """Every (or the first `count`) `key: number` line with the value replaced, comments kept."""
    return re.sub(r"(?m)^(\s*" + re.escape(key) + r":\s*)[-+0-9.eE]+", lambda m: m.group(1) + fmt(value), text,
                  count)


def fmt(x):
    return ("%.4g" % x) if abs(x) >= 1e-3 or x == 0 else ("%.6f" % x)


STRUCTURE_BASIS = (
    "calibrated within the plausible bands above against the seed's three targets at once (cases/calibration/"
    "README.md, Recalibration): the seed's free set-up (§4), the PFMD on a carrier with added weights on guides "
    "held by a large industrial robot; for the fixed tests the carrier connected to the ground plate. Front: "
    "the housing, bumper and load cell (band 1-3 kg); coupling 20-200 N/mm, its damping 5-200 N s/m; mount "
    "10-40 kg on 1000-10000 N/mm, 50-2000 N s/m (the mount: the middle of its band, the figures hardly fix it)")


def structure_block(v, free=True, mount=True):
    """devices.yaml's `structure:` mapping for the values v (None when neither part is asked for)."""
    lines = []
    if free:
        lines += ["      front_mass_kg: %s" % fmt(v["front_kg"]),
                  "      coupling_stiffness_N_per_mm: %s" % fmt(v["coupling_N_per_mm"]),
                  "      coupling_damping_N_s_per_m: %s" % fmt(v["coupling_damping_N_s_per_m"])]
    if mount:
        lines += ["      mount_mass_kg: %s" % fmt(v["mount_kg"]),
                  "      mount_stiffness_N_per_mm: %s" % fmt(v["mount_N_per_mm"]),
                  "      mount_damping_N_s_per_m: %s" % fmt(v["mount_damping_N_s_per_m"])]
    if not lines:
        return None
    import textwrap
    basis = textwrap.fill(STRUCTURE_BASIS, 104, initial_indent=" " * 8, subsequent_indent=" " * 8)
    return "    structure:\n" + "\n".join(lines) + "\n      basis: >-\n" + basis + "\n"


def set_devices(text, v, free=True, mount=True, friction=True):
    """devices.yaml with every device's guide friction and structure set (an old `structure:` replaced)."""
    text = re.sub(r"(?m)^    structure:\n(?:      .*\n|        .*\n)*", "", text)
    text = re.sub(r"(?m)^    guide_static_friction_N: .*\n", "", text)
    text = _set_key(text, "guide_friction_N", v["guide_sliding_N"] if friction else TODAY_GUIDE_N)
    block = structure_block(v, free, mount) or ""
    static = ("    guide_static_friction_N: %s\n" % fmt(v["guide_static_N"])) if friction else ""
    return re.sub(r"(?m)^(    guide_friction_N: .*\n)", lambda m: m.group(1) + static + block, text)


def set_robots(text, v):
    """robots.yaml with every robot's stop-drive reaction time and braking deceleration set."""
    text = _set_key(text, "reaction_time_ms", v["reaction_ms"])
    return _set_key(text, "brake_deceleration_m_per_s2", v["brake_m_s2"])


def set_drive(cases, study, drive):
    path = os.path.join(cases, "studies", study + ".yaml")
    _write(path, re.sub(r"(?m)^(  drive:\s*)\S+", lambda m: m.group(1) + drive, _read(path), 1))


def apply(cases, v, on):
    """Writes the mechanism values v into the cases folder `cases`, with the mechanisms of `on` switched on
    ({"structure", "mount": bool, "drive": passive|stop for the measured studies, "pads": "" | "-HC" | "-TAB"})."""
    dev = os.path.join(cases, "devices.yaml")
    _write(dev, set_devices(_read(dev), v, on["structure"], on["mount"], on["friction"]))
    rob = os.path.join(cases, "robots.yaml")
    _write(rob, set_robots(_read(rob), v))
    for study in ("seed_test_plan", "seed_section7"):
        set_drive(cases, study, on["drive"])
    if on["pads"]:
        body = os.path.join(cases, "body_areas.yaml")
        _write(body, re.sub(r"pad: (SH10|SH70)(-HC|-TAB)?\b", r"pad: \1" + on["pads"], _read(body)))


# ---- the 13 published figures at once ----

PLAN_FIGURES = [  # (c): key in summary.json, statistic, seed value, tolerance, kind
    ("momentum", "share_conservative", 0.90, 0.10, "share"),
    ("momentum", "mean_dx_rel", 0.13, 0.05, "rel"),
    ("momentum", "mean_dx_abs_N", 12.0, 5.0, "abs"),
    ("triangle", "mean_dx_rel", 0.15, 0.05, "rel"),
    ("triangle", "mean_dx_abs_N", 13.0, 5.0, "abs"),
]


def plan_stats(summary_text):
    s = json.loads(summary_text)
    return {(k, stat): s[k][stat] for k, stat, _, _, _ in PLAN_FIGURES}


def figures13(fig, plan):
    """[(label, seed, model, deviation, tolerance, pass)] of the 13 figures; fig from calibrate.figures()."""
    rows = [("(a) Fig. 2 fixed [mm/s]", 261.0, fig["fig2_fixed_mm_s"], fig["fig2_fixed_mm_s"] / 261.0 - 1, 0.03),
            ("(a) Fig. 2 free 18 kg gain", 0.76, fig["fig2_gain_free18"], fig["fig2_gain_free18"] - 0.76, 0.05),
            ("(a) Fig. 2 converted 18 kg gain", 0.74, fig["fig2_gain_converted18"],
             fig["fig2_gain_converted18"] - 0.74, 0.05),
            ("(a) Fig. 2 7 kg free above 18 kg", 1.0, float(fig["fig2_free7_mm_s"] > fig["fig2_free18_mm_s"]),
             0.0 if fig["fig2_free7_mm_s"] > fig["fig2_free18_mm_s"] else 1.0, 0.5)]
    for key, seed in (("s7_fixed_mm_s", 340.0), ("s7_free_mm_s", 553.0), ("s7_converted_mm_s", 544.0),
                      ("s7_converted_triangle_mm_s", 535.0)):
        rows.append(("(b) " + key[3:], seed, fig[key], fig[key] / seed - 1, 0.03))
    for k, stat, seed, tol, _ in PLAN_FIGURES:
        rows.append(("(c) %s %s" % ("p" if k == "momentum" else "p_app", stat), seed, plan[(k, stat)],
                     plan[(k, stat)] - seed, tol))
    return [r + (math.isfinite(r[3]) and abs(r[3]) <= r[4],) for r in rows]


def cost13(rows, weight_a=0.1, weights=None):
    """Sum of (deviation / tolerance)^2, Fig. 2's three numbers weighted by weight_a (Findings 1: out of
    reach of a plausible robot; full weight would pull every other parameter to the edge of its band);
    weights {row number from 1: w} (as print13 numbers them) override, e.g. to weigh the failing ones."""
    c = 0.0
    for i, (label, _, _, d, tol, _) in enumerate(rows):
        w = weight_a if label.startswith("(a) Fig. 2 f") or label.startswith("(a) Fig. 2 c") else 1.0
        w = (weights or {}).get(i + 1, w)
        c += w * (d / tol) ** 2 if math.isfinite(d) else 1e6
    return c


def print13(rows):
    for i, (label, seed, model, d, tol, ok) in enumerate(rows):
        print("%2d %-36s seed %8.3f  model %8.3f  dev %+8.3f  tol %6.3f  %s" % (
            i + 1, label, seed, model, d, tol, "pass" if ok else "FAIL"))
    print("within tolerance: %d of %d" % (sum(r[5] for r in rows), len(rows)), flush=True)


# ---- the shape of the fixed traces: p_app / p (Findings 2) ----

def fixed_ratios(results_rows):
    """{(robot, payload, device, area, speed): p_app / p} of the fixed traces of a study's results.csv rows."""
    return {(r["robot"], r["payload_kg"], r["device"], r["body_area"], float(r["speed_mm_s"])):
            float(r["momentum_triangle_Ns"]) / float(r["momentum_Ns"])
            for r in results_rows if float(r["free_mass_kg"]) == 0 and r["momentum_Ns"]}


def ratio_groups(results_rows):
    """Per (robot, body area) of the conversions: (count, mean p_app / p of their fixed traces, mean gap
    dx_abs(p_app) - dx_abs(p) [N], mean dx_abs(p) [N], mean fixed peak [N]); key ("all", "") for all of them.
    The gap depends on the fixed traces only (the same free force is subtracted from both conversions)."""
    ratio = fixed_ratios(results_rows)
    groups = {}
    for r in results_rows:
        if float(r["free_mass_kg"]) == 0 or not r["dx_abs_N"] or not r["dx_abs_triangle_N"]:
            continue
        q = ratio[(r["robot"], r["payload_kg"], r["device"], r["body_area"], float(r["speed_mm_s"]))]
        item = (q, float(r["dx_abs_triangle_N"]) - float(r["dx_abs_N"]), float(r["dx_abs_N"]),
                float(r["fixed_peak_force_N"]))
        for key in ((r["robot"], r["body_area"]), ("all", "")):
            groups.setdefault(key, []).append(item)
    return {k: (len(v),) + tuple(sum(x[j] for x in v) / len(v) for j in range(4)) for k, v in groups.items()}


def ratio_line(s7_rows, s7_fixed_mm_s, plan_rows):
    """One line: p_app / p of Section 7's fixed trace nearest its permissible speed, and of the test plan."""
    s7 = fixed_ratios(s7_rows)
    near = min(s7, key=lambda k: abs(k[4] - s7_fixed_mm_s)) if s7 else None
    g = ratio_groups(plan_rows).get(("all", ""))
    return "p_app/p of the fixed traces: (b) %s; (c) mean %s, gap dx_abs(p_app) - dx_abs(p) %s" % (
        "%.3f at %g mm/s" % (s7[near], near[4]) if near else "-", "%.3f" % g[1] if g else "-",
        "%+.1f N" % g[2] if g else "-")


def needed_ratio(peak_N, p_Ns, speed_m_s, m_H=17.1, limit_N=280.0):
    """The p_app / p at which the triangle's converted force of this fixed trace (peak, p at speed) equals the
    limit: m_R* = p_app / v with peak sqrt(m_H / (m_H + m_R*)) = limit (seed Eqs. 6.8, 7.1, 7.2; Section 7)."""
    return ((peak_N / limit_N) ** 2 - 1) * m_H * speed_m_s / p_Ns


def clamp_band(name, x):
    lo, hi = BANDS[name][0], BANDS[name][1]
    return min(max(x, lo), hi)


# ---- the mechanism table (item 6) ----

HEADER = ("mechanism,p_mean_dx_rel_percent,p_mean_dx_abs_N,p_share_conservative_percent,"
          "p_app_mean_dx_rel_percent,p_app_mean_dx_abs_N,p_app_share_conservative_percent")


def ablation_variants(on_all):
    """(name, mechanisms switched on) of the table: none, each alone, all (the calibrated default)."""
    none = dict(NONE)
    rows = [("none: rigid carrier and mount, passive drive, Kelvin-Voigt pads", none)]
    if on_all["pads"]:
        rows.append(("progressive pads (%s) alone" % on_all["pads"], dict(none, pads=on_all["pads"])))
    else:
        rows.append(("progressive pads (-HC, Hunt-Crossley n 1.5) alone", dict(none, pads="-HC")))
    rows.append(("compliant free body alone", dict(none, structure=True)))
    rows.append(("compliant fixed mount alone", dict(none, mount=True)))
    rows.append(("guide friction: static above sliding alone", dict(none, friction=True)))
    rows.append(("cobot stop drive alone", dict(none, drive="stop")))
    rows.append(("all together: the calibrated default", dict(on_all)))
    return rows


def table_row(name, summary_text):
    s = json.loads(summary_text)
    p, a = s["momentum"], s["triangle"]
    return '"%s",%.2f,%.2f,%.1f,%.2f,%.2f,%.1f' % (
        name, 100 * p["mean_dx_rel"], p["mean_dx_abs_N"], 100 * p["share_conservative"],
        100 * a["mean_dx_rel"], a["mean_dx_abs_N"], 100 * a["share_conservative"])


def write_table(path, study, study_hash, cases_hash, physics_version, rows):
    """mechanisms.csv: '#' comment lines (what, study, its digests, the model's version), the header, one row
    per variant."""
    text = ("# cases/calibration/mechanisms.csv: the default study's conversion errors with each mechanism alone\n"
            "# and all together (issue 16); written by `calibrate.py BIN ablation`, read by report.html and\n"
            "# summary.json, which call it stale when this run's study or case files hash otherwise or its model's\n"
            "# physics version differs.\n"
            "# study: %s\n# study_hash: %s\n# cases_hash: %s\n# physics_version: %s\n%s\n%s\n"
            % (study, study_hash, cases_hash, physics_version, HEADER, "\n".join(rows)))
    _write(path, text)


# The chosen values (README.md, Recalibration): what `write-mechanisms` writes and `ablation` starts from.
CHOSEN_ROBOT = [5.29, 12.93, 245.6, 913.6, 131.6]
CHOSEN = {"front_kg": 1.0, "coupling_N_per_mm": 180.0, "coupling_damping_N_s_per_m": 20.0, "mount_kg": 20.0,
          "mount_N_per_mm": 2000.0, "mount_damping_N_s_per_m": 200.0, "reaction_ms": 8.0, "brake_m_s2": 17.5,
          "guide_static_N": 2.0, "guide_sliding_N": 0.5}
CHOSEN_ON = {"structure": True, "mount": True, "drive": "stop", "pads": "", "friction": True}
