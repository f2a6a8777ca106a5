#!/usr/bin/env python3
"""cases/calibration/calibrate.py: calibrate the default two-mass robot and pad parameters of cases/ against
the seed's published results (issue 9), by running the pfmd-explorer binary itself. README.md beside this
file documents the procedure and its results.

Python 3 standard library only. Every evaluation copies cases/ into a scratch folder, writes the trial
parameters into that copy (robots.yaml: link_mass_kg, drive_mass_kg, joint_stiffness_N_per_mm of every
payload; materials.yaml: SH70 and SH10 stiffness and damping), runs `pfmd-explorer sweep` on the seed
studies with --cases pointing at the copy, and reads permissible_speeds.csv and summary.json. The search
is Nelder-Mead in the logarithms of the parameters, inside a box of physically plausible values (BOUNDS;
README.md, "Procedure").

  calibrate.py BIN evaluate [--cases DIR]      the (a), (b) targets with the parameters now in cases/
  calibrate.py BIN try a m_D c_T c_D d_D       the same with these parameters (scratch copy only)
  calibrate.py BIN plan [a m_D c_T c_D d_D] [--guide-friction N]
                                               the test plan's conversion errors, target (c)
  calibrate.py BIN onset-force [a m_D c_T c_D d_D] [--thresholds 0,5,20]
                                               target (c) with t0 at an absolute force trigger
  calibrate.py BIN fit [--start a,m_D,c_T,c_D,d_D] [--iterations N] [--targets s7|all|PREFIX,...]
                       [--bounds lo:hi,lo:hi,lo:hi,lo:hi,lo:hi]
                                               the search; prints every improvement and the best
  calibrate.py BIN write a m_D c_T c_D d_D     writes them into cases/ (only value lines and `basis:` texts
                                               change; UR3e, M0607 and SH10 follow by derived())
Issue 16 (mechanisms.py; README.md, step 7 and "Mechanisms"):
  calibrate.py BIN score [--robot a,m_D,c_T,c_D,d_D] [--set k=v,...] [--on structure,mount,stop,friction,pads=-HC]
                                               the 13 published figures of the three seed studies at once
  calibrate.py BIN ratios [same options]        score, and p_app / p of the test plan's fixed traces per robot
                                               and body area with their share of the p_app - p gap (Findings 2)
  calibrate.py BIN scan --grid "k=v:v:v;k=v:v" [same options]     a coarse grid, one line per point
  calibrate.py BIN refit --free k,k,... [--iterations N] [--step S] [--weight-fig2 W] [--weights 8=3,13=3]
                                               Nelder-Mead inside the plausible bands (mechanisms.BANDS);
                                               --weights: the cost's weight of figures by their row number
score, ratios, scan and refit take --study-options too (applied after the mechanisms).
  calibrate.py BIN write-mechanisms [--set ...]  mechanisms.CHOSEN into cases/ (devices, robots, studies)
  calibrate.py BIN ablation                    the mechanism table into mechanisms.csv with the digests
Every command takes --cases DIR (default: the cases/ folder above this one); try, plan, onset-force and fit
take --study-options "study.key=value;..." to change a study's option in the scratch copy, e.g.
"seed_section7.drive=stop" or "seed_test_plan.onset_fraction=0.2".

Parameters: a = the UR10e arm share of m_L [kg] (m_L = a + payload, the same a for every payload),
m_D [kg], c_T [N/mm] (the same for every payload), SH70 c_D [N/mm] and d_D [N s/m].
"""
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = os.path.dirname(HERE)

# The seed's published numbers (seed §3 Fig. 2, §7 Fig. 10) and the tolerances.
TARGETS = [
    # key, seed value, kind ('speed': relative, 3 %; 'gain': absolute, 5 percentage points)
    ("fig2_fixed_mm_s", 261.0, "speed"),
    ("fig2_gain_free18", 0.76, "gain"),
    ("fig2_gain_converted18", 0.74, "gain"),
    ("fig2_margin18", 0.02, "gain"),   # free gain - converted gain: > 0 means the conversion is conservative
    ("s7_fixed_mm_s", 340.0, "speed"),
    ("s7_free_mm_s", 553.0, "speed"),
    ("s7_converted_mm_s", 544.0, "speed"),
    ("s7_converted_triangle_mm_s", 535.0, "speed"),
]
TOLERANCE = {"speed": 0.03, "gain": 0.05}

# Plausibility box (README.md, "Bounds"): a, m_D, c_T, c_D, d_D.
BOUNDS = [(4.0, 6.5), (0.5, 22.0), (20.0, 5000.0), (100.0, 3000.0), (10.0, 5000.0)]
NAMES = ["a_kg", "m_D_kg", "c_T_N_per_mm", "c_D_N_per_mm", "d_D_N_s_per_m"]
UR10E_PAYLOADS = [3.6, 6.9, 10.2]
NUMBER = r"[-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?"


# ----------------------------------------------------------------------------------------------------
# Line-based edits of the cases files: only the value of a key changes, spacing and comments stay.

def _block(lines, start, indent):
    """Index after the block that starts at `start` and holds lines indented deeper than `indent`."""
    i = start + 1
    while i < len(lines):
        s = lines[i]
        if s.strip() and not s.lstrip().startswith("#") and len(s) - len(s.lstrip()) <= indent:
            break
        i += 1
    return i


def _set_value(lines, lo, hi, key, value):
    pat = re.compile(r"^(\s*" + re.escape(key) + r":\s*)(" + NUMBER + r")(.*)$")
    for i in range(lo, hi):
        m = pat.match(lines[i])
        if m:
            old = m.group(2)
            new = fmt(value)
            rest = m.group(3)
            # keep a trailing comment's column where the number was padded
            if rest.startswith(" ") and len(new) != len(old):
                pad = len(rest) - len(rest.lstrip(" "))
                rest = " " * max(1, pad + len(old) - len(new)) + rest.lstrip(" ")
            lines[i] = m.group(1) + new + rest
            return
    raise ValueError("key %s not found" % key)


def _set_folded(lines, lo, hi, key, text, width=104):
    """Replaces the folded scalar `key: >-` in lines[lo:hi] by `text`, wrapped."""
    pat = re.compile(r"^(\s*)" + re.escape(key) + r":\s*>-\s*$")
    for i in range(lo, hi):
        m = pat.match(lines[i])
        if m:
            ind = len(m.group(1)) + 2
            end = _block(lines, i, len(m.group(1)))
            words, out, cur = text.split(), [], ""
            for w in words:
                if cur and len(cur) + 1 + len(w) + ind > width:
                    out.append(" " * ind + cur)
                    cur = w
                else:
                    cur = (cur + " " + w) if cur else w
            if cur:
                out.append(" " * ind + cur)
            lines[i + 1:end] = out
            return
    raise ValueError("folded key %s not found" % key)


def fmt(x):
    s = "%.4g" % x
    if "e" in s:
        s = "%.6f" % x
    return s


def set_robot_payload(text, robot, payload, link, drive, stiffness, basis=None, comments=None):
    """robots.yaml text with the two-mass values of one payload of one robot replaced."""
    lines = text.split("\n")
    r = next(i for i, s in enumerate(lines) if re.match(r"^\s*- name:\s*" + re.escape(robot) + r"\s*$", s))
    r_end = _block(lines, r, len(lines[r]) - len(lines[r].lstrip()))
    p = next(i for i in range(r, r_end)
             if re.match(r"^\s*- mass_kg:\s*" + NUMBER, lines[i])
             and abs(float(re.search(NUMBER, lines[i].split(":", 1)[1]).group(0)) - payload) < 1e-9)
    ind = len(lines[p]) - len(lines[p].lstrip())
    p_end = _block(lines, p, ind)
    _set_value(lines, p, p_end, "link_mass_kg", link)
    _set_value(lines, p, p_end, "drive_mass_kg", drive)
    _set_value(lines, p, p_end, "joint_stiffness_N_per_mm", stiffness)
    if comments:
        for i in range(p, p_end):
            for key, c in comments.items():
                if re.match(r"^\s*" + key + r":", lines[i]) and "#" in lines[i]:
                    lines[i] = lines[i][:lines[i].index("#")] + "# " + c
    if basis is not None:
        _set_folded(lines, p, p_end, "basis", basis)
    return "\n".join(lines)


def set_material(text, name, stiffness, damping):
    lines = text.split("\n")
    m = next(i for i, s in enumerate(lines) if re.match(r"^\s*- name:\s*" + re.escape(name) + r"\s*$", s))
    m_end = _block(lines, m, len(lines[m]) - len(lines[m].lstrip()))
    _set_value(lines, m, m_end, "stiffness_N_per_mm", stiffness)
    _set_value(lines, m, m_end, "damping_N_s_per_m", damping)
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------------------
# Running the binary

def run_study(binary, cases, study, out):
    """Runs one study; returns {(payload, area, free_mass, method): speed_mm_s} and the summary text."""
    if os.path.isdir(out):
        shutil.rmtree(out)
    cmd = [binary, "sweep", study, "--cases", cases, "--output", out, "--no-charts", "--quiet", "--fresh",
           "--threads", "1"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError("%s failed (%d): %s" % (" ".join(cmd), res.returncode, res.stderr.strip()))
    speeds = {}
    with open(os.path.join(out, "permissible_speeds.csv")) as f:
        for row in csv.DictReader(f):
            v = row["permissible_speed_mm_s"]
            key = (float(row["payload_kg"]), int(row["body_area"]), float(row["free_mass_kg"]), row["method"])
            speeds[key] = float(v) if v not in ("", "nan") else float("nan")
    with open(os.path.join(out, "summary.json")) as f:
        summary = f.read()
    return speeds, summary


def figures(binary, cases, scratch):
    """The reproduced numbers of Fig. 2 and Section 7 with the cases in `cases`."""
    f2, _ = run_study(binary, cases, os.path.join(cases, "studies", "seed_fig2.yaml"), os.path.join(scratch, "f2"))
    s7, _ = run_study(binary, cases, os.path.join(cases, "studies", "seed_section7.yaml"),
                      os.path.join(scratch, "s7"))
    fixed2 = f2[(6.9, 25, 0.0, "fixed")]
    fixed7 = s7[(10.2, 8, 0.0, "fixed")]
    return {
        "fig2_fixed_mm_s": fixed2,
        "fig2_gain_free18": f2[(6.9, 25, 18.0, "free")] / fixed2 - 1,
        "fig2_gain_converted18": f2[(6.9, 25, 18.0, "converted")] / fixed2 - 1,
        "fig2_margin18": (f2[(6.9, 25, 18.0, "free")] - f2[(6.9, 25, 18.0, "converted")]) / fixed2,
        "fig2_free7_mm_s": f2[(6.9, 25, 7.0, "free")],
        "fig2_free18_mm_s": f2[(6.9, 25, 18.0, "free")],
        "fig2_converted7_mm_s": f2[(6.9, 25, 7.0, "converted")],
        "fig2_converted18_mm_s": f2[(6.9, 25, 18.0, "converted")],
        "s7_fixed_mm_s": fixed7,
        "s7_free_mm_s": s7[(10.2, 8, 17.1, "free")],
        "s7_converted_mm_s": s7[(10.2, 8, 17.1, "converted")],
        "s7_converted_triangle_mm_s": s7[(10.2, 8, 17.1, "converted_triangle")],
    }


def deviation(key, value, seed, kind):
    return (value / seed - 1) if kind == "speed" else (value - seed)


def cost(fig, keys):
    c = 0.0
    for key, seed, kind in TARGETS:
        if key in keys:
            d = deviation(key, fig[key], seed, kind) / TOLERANCE[kind]
            c += d * d if math.isfinite(d) else 1e6
    return c


def table(fig):
    rows = []
    for key, seed, kind in TARGETS:
        v = fig[key]
        d = deviation(key, v, seed, kind)
        ok = abs(d) <= TOLERANCE[kind]
        if kind == "speed":
            rows.append("%-28s seed %7.1f  model %7.1f  dev %+6.1f %%   %s" % (key, seed, v, 100 * d,
                                                                         "pass" if ok else "FAIL"))
        else:
            rows.append("%-28s seed %6.0f %%  model %6.1f %%  dev %+5.1f pts  %s" % (key, 100 * seed, 100 * v,
                                                                              100 * d, "pass" if ok else "FAIL"))
    rows.append("fig2 free 7 kg below 18 kg: %s (%.1f < %.1f mm/s is the 7 kg speed higher: force lower)" % (
        "yes" if fig["fig2_free7_mm_s"] > fig["fig2_free18_mm_s"] else "NO", fig["fig2_free18_mm_s"],
        fig["fig2_free7_mm_s"]))
    return "\n".join(rows)


def _scratch_ignore(folder, names):
    """What a scratch copy leaves out: the traces, and every study but the seed's three, which a trial's
    mechanisms could make invalid (a what-if study varying the stiffness of a pad a variant makes
    Hunt-Crossley) while the loader checks every study of the folder."""
    if os.path.basename(folder) == "studies":
        return [n for n in names if n.endswith(".yaml") and not n.startswith("seed_")]
    return [n for n in names if n == "traces"]


class Trial:
    """A scratch copy of cases/ to write trial parameters into."""

    def __init__(self, cases):
        self.dir = tempfile.mkdtemp(prefix="pfmd_calib_")
        self.cases = os.path.join(self.dir, "cases")
        shutil.copytree(cases, self.cases, ignore=_scratch_ignore)
        with open(os.path.join(self.cases, "robots.yaml")) as f:
            self.robots = f.read()
        with open(os.path.join(self.cases, "materials.yaml")) as f:
            self.materials = f.read()

    def set_study_options(self, spec):
        """spec: 'study.key=value;study.key=value' rewrites option lines of the copies of the studies."""
        for item in filter(None, spec.split(";")):
            name, kv = item.split(".", 1)
            key, value = kv.split("=", 1)
            path = os.path.join(self.cases, "studies", name + ".yaml")
            with open(path) as f:
                text = f.read()
            text, n = re.subn(r"(?m)^(\s+" + re.escape(key) + r":\s*)\S+", lambda m: m.group(1) + value, text, 1)
            if n == 0:
                text = text.replace("options:\n", "options:\n  %s: %s\n" % (key, value), 1)
            with open(path, "w") as f:
                f.write(text)

    def apply(self, p):
        write_params(self.robots, self.materials, p, self.cases)

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)


# Parameters set by the same reasoning as the UR10e's, not fitted (README.md, "Other robots and SH10").
# Khatib's apparent mass along the tool axis at the seed's Table 2 pose (`pfmd-explorer mass --robot R
# --payload P --json`, robots.yaml's mass properties and tool offset): link-side arm share a = m_L - payload,
# and m_D with the rotor inertias of robots.yaml multiplied by ROTOR_SCALE, the factor at which the UR10e's
# Khatib m_D equals its calibrated m_D (12.8-13.3 kg at 5.4 for the three payloads, 12.93 kg fitted;
# 2.7-3.0 kg at the assumed values).
ROTOR_SCALE = 5.4
KHATIB = {  # robot: (a [kg] at scale 1, m_D [kg] at ROTOR_SCALE, moving mass M [kg])
    "UR3e": (2.76, 3.48, 8.80),
    "M0607": (6.92, 44.0, 24.2),
}
# c_T relative to the UR10e's: joint torsional stiffness K scales about like the rated joint torque, the
# contact-point stiffness like K / r^2 with the reach r (README.md).
C_T_RATIO = {"UR3e": 0.52, "M0607": 1.0}
# Shore A -> Young's modulus (Gent 1958): E [MPa] = 0.0981 (56 + 7.62336 S) / (0.137505 (254 - 2.54 S)).
def gent_modulus_MPa(shore):
    return 0.0981 * (56 + 7.62336 * shore) / (0.137505 * (254 - 2.54 * shore))
SH10_RATIO = gent_modulus_MPa(10) / gent_modulus_MPa(70)   # 0.0748: same pad geometry and loss factor


def derived(p):
    """The parameters that follow from the fitted five: {robot: (payload, m_L, m_D, c_T)}, SH10 (c_D, d_D)."""
    a, md, ct, cd, dd = p
    robots = {"UR10e": [(pay, a + pay, md, ct) for pay in UR10E_PAYLOADS]}
    payload = {"UR3e": 2.1, "M0607": 0.6}
    for r, (ar, mdr, mass) in KHATIB.items():
        robots[r] = [(payload[r], ar + payload[r], min(mdr, mass - ar), ct * C_T_RATIO[r])]
    return robots, (cd * SH10_RATIO, dd * SH10_RATIO)


def basis_text(p):
    """The `basis:` text of each payload for the parameters p (README.md explains each step)."""
    a, md, ct = p[0], p[1], p[2]
    rob, _ = derived(p)

    def text(name, pay):
        if name == "UR10e":
            return ("calibrated (cases/calibration/README.md): m_L = payload + %.2f kg arm share, the same for every "
                    "payload (Khatib's link-side apparent mass along the tool axis at the Table 2 pose, `pfmd-explorer "
                    "mass`: 4.9-5.4 kg); m_D = %.2f kg for every payload (Khatib with robots.yaml's rotor inertias x %.1f: "
                    "12.8-13.3 kg); c_T = %.0f N/mm (harmonic-drive joint stiffness on the tool axis: about 140-260 "
                    "N/mm); a, m_D, c_T fitted with the SH70 pad to the seed's Section 7 speeds (Nelder-Mead, "
                    "calibrate.py); m_L + m_D <= 29.1 kg, the moving mass" % (a, md, ROTOR_SCALE, ct))
        ml, mdr, ctr = rob[name][0][1:]
        if name == "UR3e":
            return ("set by the UR10e's reasoning, no published target (cases/calibration/README.md): m_L = payload + "
                    "%.2f kg (Khatib link side, tool axis); m_D = %.2f kg (Khatib with the rotor inertias x %.1f, the "
                    "UR10e's calibrated factor); c_T = %.2f x the UR10e's = %.0f N/mm (harmonic-drive stiffness on the "
                    "tool axis: about 73-135 vs 141-260 N/mm)" % (ml - pay, mdr, ROTOR_SCALE, C_T_RATIO[name], ctr))
        return ("set by the UR10e's reasoning, no published target, M0609 stand-in data (cases/calibration/README.md): "
                "m_L = payload + %.2f kg (Khatib link side, tool axis); m_D = %.2f kg = moving mass 24.2 kg - %.2f kg, "
                "the bound (Khatib with the rotor inertias x %.1f gives %.0f kg, more than the arm moves); c_T = the "
                "UR10e's %.0f N/mm (joint torques about half, reach 0.9 vs 1.3 m; uncertain by a factor 2)" % (
                    ml - pay, mdr, ml - pay, ROTOR_SCALE, KHATIB["M0607"][1], ctr))
    return text


COMMENTS = {"link_mass_kg": "m_L, calibrated", "drive_mass_kg": "m_D, calibrated",
            "joint_stiffness_N_per_mm": "c_T, calibrated"}


def write_params(robots, materials, p, cases, basis=None, only_ur10e=False):
    rob, sh10 = derived(p)
    for name, rows in rob.items():
        if only_ur10e and name != "UR10e":
            continue
        for pay, ml, md, ct in rows:
            robots = set_robot_payload(robots, name, pay, round(ml, 2), round(md, 2), round(ct, 0),
                                       basis=basis(name, pay) if basis else None,
                                       comments=COMMENTS if basis else None)
    materials = set_material(materials, "SH70", round(p[3], 0), round(p[4], 0))
    materials = set_material(materials, "SH10", round(sh10[0], 1), round(sh10[1], 1))
    for name, text in (("robots.yaml", robots), ("materials.yaml", materials)):
        tmp = os.path.join(cases, name + ".tmp")
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, os.path.join(cases, name))


def nelder_mead(f, x0, step, iterations):
    n = len(x0)
    pts = [list(x0)] + [[x0[j] + (step if j == i else 0) for j in range(n)] for i in range(n)]
    vals = [f(p) for p in pts]
    for _ in range(iterations):
        order = sorted(range(n + 1), key=lambda i: vals[i])
        pts, vals = [pts[i] for i in order], [vals[i] for i in order]
        if vals[-1] - vals[0] < 1e-4 * (1 + abs(vals[0])):
            break
        c = [sum(p[j] for p in pts[:-1]) / n for j in range(n)]
        xr = [c[j] + (c[j] - pts[-1][j]) for j in range(n)]
        fr = f(xr)
        if fr < vals[0]:
            xe = [c[j] + 2 * (c[j] - pts[-1][j]) for j in range(n)]
            fe = f(xe)
            pts[-1], vals[-1] = (xe, fe) if fe < fr else (xr, fr)
        elif fr < vals[-2]:
            pts[-1], vals[-1] = xr, fr
        else:
            xc = [c[j] + 0.5 * (pts[-1][j] - c[j]) for j in range(n)]
            fc = f(xc)
            if fc < vals[-1]:
                pts[-1], vals[-1] = xc, fc
            else:
                for i in range(1, n + 1):
                    pts[i] = [pts[0][j] + 0.5 * (pts[i][j] - pts[0][j]) for j in range(n)]
                    vals[i] = f(pts[i])
    i = min(range(n + 1), key=lambda k: vals[k])
    return pts[i], vals[i]


# ---- the recalibration (issue 16, item 5): robot, pad and mechanism parameters against (a)(b)(c) at once ----

ROBOT_NOW = [5.29, 12.93, 245.6, 913.6, 131.6]   # a, m_D, c_T, c_D, d_D in cases/ before issue 16


def _values(opts):
    """(robot parameters p5, mechanism values, mechanisms on) from --robot, --set and --on."""
    import mechanisms as mech
    p5 = [float(x) for x in opts["robot"].split(",")] if "robot" in opts else list(mech.CHOSEN_ROBOT)
    v = dict(mech.CHOSEN)
    for item in filter(None, opts.get("set", "").split(",")):
        k, x = item.split("=")
        if k not in v:
            raise SystemExit("calibrate.py: unknown mechanism parameter %s (one of %s)" % (k, ", ".join(v)))
        v[k] = float(x)
    on = dict(mech.CHOSEN_ON)
    if "on" in opts:
        on = dict(mech.NONE)
        for item in filter(None, opts["on"].split(",")):
            if item == "stop":
                on["drive"] = "stop"
            elif item.startswith("pads="):
                on["pads"] = item[5:]
            else:
                on[item] = True
    return p5, v, on


def score(binary, t, p5, v, on, study_options=""):
    """The 13 figures with these values in the scratch copy t: (rows, test plan summary text, the line of
    p_app / p of the fixed traces, the test plan's and Section 7's results.csv rows)."""
    import mechanisms as mech
    t.apply(p5)
    mech.apply(t.cases, v, on)
    t.set_study_options(study_options)
    if on["pads"]:  # other studies vary a Kelvin-Voigt pad's stiffness, which the loader refuses for these pads
        studies = os.path.join(t.cases, "studies")
        for name in os.listdir(studies):
            if name not in ("seed_fig2.yaml", "seed_section7.yaml", "seed_test_plan.yaml"):
                os.remove(os.path.join(studies, name))
    out = os.path.join(t.dir, "out")
    fig = figures(binary, t.cases, out)
    _, summary = run_study(binary, t.cases, os.path.join(t.cases, "studies", "seed_test_plan.yaml"), out + "_c")
    with open(os.path.join(out, "s7", "results.csv")) as f:
        s7_rows = list(csv.DictReader(f))
    with open(os.path.join(out + "_c", "results.csv")) as f:
        plan_rows = list(csv.DictReader(f))
    return (mech.figures13(fig, mech.plan_stats(summary)), summary,
            mech.ratio_line(s7_rows, fig["s7_fixed_mm_s"], plan_rows), plan_rows, s7_rows)


def print_ratios(plan_rows, s7_rows):
    """The test plan's p_app / p per robot and body area, with its share of the gap, and the p_app / p that
    Section 7's fixed traces near the seed's triangle speed would need (Findings 2)."""
    import mechanisms as mech
    for r in s7_rows:
        v = float(r["speed_mm_s"])
        if float(r["free_mass_kg"]) == 0 and 450 <= v <= 600:
            f, p, pa = float(r["peak_force_N"]), float(r["momentum_Ns"]), float(r["momentum_triangle_Ns"])
            print("(b) fixed trace at %g mm/s: peak %.0f N, p_app/p %.3f; for the triangle's permissible speed to be "
                  "%g mm/s p_app/p would have to be %.3f" % (v, f, pa / p, v, mech.needed_ratio(f, p, v / 1000)))
    g = mech.ratio_groups(plan_rows)
    total = g[("all", "")][0] * g[("all", "")][2]
    for key in sorted(g):
        n, q, gap, dabs, peak = g[key]
        print("%-6s area %-3s n %4d  p_app/p %.3f  gap %+6.2f N (%5.1f %% of the total)  dx_abs(p) %+6.2f N  "
              "fixed peak %4.0f N" % (key[0], key[1], n, q, gap, 100 * n * gap / total, dabs, peak))


ROBOT_KEYS = {"a": 0, "m_D": 1, "c_T": 2, "c_D": 3, "d_D": 4}


def recalibrate(binary, cases, cmd, opts):
    """score: the 13 figures; scan --grid "k=v:v:v;k=v:v"; refit --free k,k [--iterations N]."""
    import itertools
    import mechanisms as mech
    p5, v, on = _values(opts)
    wa = float(opts.get("weight-fig2", "0.1"))
    weights = {int(k): float(w) for k, w in (x.split("=") for x in filter(None, opts.get("weights", "").split(",")))}
    so = opts.get("study-options", "")
    t = Trial(cases)
    try:
        if cmd in ("score", "ratios"):
            rows, _, line, plan_rows, s7_rows = score(binary, t, p5, v, on, so)
            mech.print13(rows)
            print(line)
            if cmd == "ratios":
                print_ratios(plan_rows, s7_rows)
            return 0
        if cmd == "scan":
            grid = [(k, [float(x) for x in xs.split(":")]) for k, xs in
                    (g.split("=") for g in opts["grid"].split(";"))]
            for combo in itertools.product(*[xs for _, xs in grid]):
                pp, vv = list(p5), dict(v)
                for (k, _), x in zip(grid, combo):
                    if k in ROBOT_KEYS:
                        pp[ROBOT_KEYS[k]] = x
                    else:
                        vv[k] = x
                rows, _, line, _, _ = score(binary, t, pp, vv, on, so)
                print("%s  cost %8.2f  pass %2d  %s" % (" ".join("%s=%s" % (k, fmt(x)) for (k, _), x in zip(grid, combo)),
                      mech.cost13(rows, wa, weights), sum(r[5] for r in rows),
                      " ".join("%+.3f" % r[3] for r in rows[4:])), flush=True)
                print("    " + line, flush=True)
            return 0
        free = opts["free"].split(",")
        best, evals = [float("inf"), None], [0]

        def bounds(k):
            return mech.BANDS[k][:2]

        def f(x):
            pp, vv, outside = list(p5), dict(v), 0.0
            for k, xi in zip(free, x):
                lo, hi = bounds(k)
                val = min(max(math.exp(xi), lo), hi)
                outside += math.log(math.exp(xi) / val) ** 2
                if k in ROBOT_KEYS:
                    pp[ROBOT_KEYS[k]] = val
                else:
                    vv[k] = val
            rows, _, line, _, _ = score(binary, t, pp, vv, on, so)
            c = mech.cost13(rows, wa, weights) + 1e3 * outside
            evals[0] += 1
            if c < best[0]:
                best[0], best[1] = c, (pp, vv, rows, line)
                print("eval %d cost %.3f pass %d  %s  |%s" % (evals[0], c, sum(r[5] for r in rows), " ".join(
                    "%s=%s" % (k, fmt(pp[ROBOT_KEYS[k]] if k in ROBOT_KEYS else vv[k])) for k in free),
                    " ".join("%+.3f" % r[3] for r in rows[4:])), flush=True)
            return c

        start = [math.log(pp) for pp in ((p5[ROBOT_KEYS[k]] if k in ROBOT_KEYS else v[k]) for k in free)]
        nelder_mead(f, start, float(opts.get("step", "0.2")), int(opts.get("iterations", "20")))
        pp, vv, rows, line = best[1]
        print("evaluations:", evals[0])
        print("best robot:", ",".join(fmt(x) for x in pp))
        print("best set:", ",".join("%s=%s" % (k, fmt(vv[k])) for k in free if k not in ROBOT_KEYS))
        mech.print13(rows)
        print(line)
        return 0
    finally:
        t.close()


def ablation_file(binary, cases, opts):
    """The mechanism table: the default study with no mechanism, each alone, all (the real cases/ as they are);
    written to mechanisms.csv with the real run's study and cases digests."""
    import json
    import mechanisms as mech
    p5, v, on = _values(opts)
    rows = []
    study = os.path.join(cases, "studies", "seed_test_plan.yaml")
    for name, variant in mech.ablation_variants(on):
        if variant == on:  # all together: the cases as they are, whose digests the file records
            out = tempfile.mkdtemp(prefix="pfmd_calib_")
            try:
                _, summary = run_study(binary, cases, study, os.path.join(out, "o"))
            finally:
                shutil.rmtree(out, ignore_errors=True)
            run = json.loads(summary)["run"]
        else:
            t = Trial(cases)
            try:
                t.apply(p5)
                mech.apply(t.cases, v, variant)
                _, summary = run_study(binary, t.cases, os.path.join(t.cases, "studies", "seed_test_plan.yaml"),
                                       os.path.join(t.dir, "out"))
            finally:
                t.close()
        rows.append(mech.table_row(name, summary))
        print(rows[-1], flush=True)
    path = opts.get("output", os.path.join(HERE, "mechanisms.csv"))
    mech.write_table(path, "seed_test_plan", run["study_hash"], run["cases_hash"], run["physics_version"], rows)
    print("wrote", path)
    return 0


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    binary, cmd, rest = argv[1], argv[2], argv[3:]
    cases = CASES
    opts = {}
    pos = []
    i = 0
    while i < len(rest):
        if rest[i].startswith("--"):
            opts[rest[i][2:]] = rest[i + 1]
            i += 2
        else:
            pos.append(rest[i])
            i += 1
    cases = opts.get("cases", cases)
    if cmd == "evaluate":
        scratch = tempfile.mkdtemp(prefix="pfmd_calib_")
        try:
            print(table(figures(binary, cases, scratch)))
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
        return 0
    if cmd in ("try", "write"):
        p = [float(x) for x in pos[:5]]
        if cmd == "write":
            with open(os.path.join(cases, "robots.yaml")) as f:
                robots = f.read()
            with open(os.path.join(cases, "materials.yaml")) as f:
                materials = f.read()
            write_params(robots, materials, p, cases, basis=basis_text(p))
            print("wrote", ", ".join("%s=%s" % (n, fmt(v)) for n, v in zip(NAMES, p)))
            return 0
        t = Trial(cases)
        t.set_study_options(opts.get("study-options", ""))
        try:
            t.apply(p)
            print(table(figures(binary, t.cases, os.path.join(t.dir, "out"))))
        finally:
            t.close()
        return 0
    if cmd == "plan":
        # the test plan's conversion statistics (target (c)), with study options changed in a scratch copy
        import json
        t = Trial(cases)
        t.set_study_options(opts.get("study-options", ""))
        if "guide-friction" in opts:
            path = os.path.join(t.cases, "devices.yaml")
            with open(path) as f:
                text = f.read()
            with open(path, "w") as f:
                f.write(re.sub(r"(?m)^(\s*guide_friction_N:\s*)\S+", lambda m: m.group(1) + opts["guide-friction"], text))
        try:
            if pos:
                t.apply([float(x) for x in pos[:5]])
            _, summary = run_study(binary, t.cases, os.path.join(t.cases, "studies", "seed_test_plan.yaml"),
                                   os.path.join(t.dir, "out"))
        finally:
            t.close()
        s = json.loads(summary)
        for key, label in (("momentum", "with p    "), ("triangle", "with p_app")):
            m = s[key]
            print("%s  mean dx_rel %+6.1f %%  mean dx_abs %+6.1f N  conservative %5.1f %%  (n = %d)" % (
                label, 100 * m["mean_dx_rel"], m["mean_dx_abs_N"], 100 * m["share_conservative"], m["count"]))
        return 0
    if cmd == "write-mechanisms":
        # the chosen mechanism values (mechanisms.CHOSEN, or --set) into cases/ itself
        import mechanisms as mech
        p5, v, on = _values(opts)
        mech.apply(cases, v, on)
        print("wrote", ", ".join("%s=%s" % (k, fmt(x)) for k, x in v.items()), "drive", on["drive"])
        return 0
    if cmd in ("score", "ratios", "scan", "refit"):
        return recalibrate(binary, cases, cmd, opts)
    if cmd == "ablation":
        return ablation_file(binary, cases, opts)
    if cmd == "onset-force":
        # The seed's hypothesis (§6.1): a late t0. The study option onset_fraction sets t0 relative to the
        # peak; a measurement triggers at an absolute force. Re-analyse every fixed trace of the test plan
        # with t0 at an absolute threshold F_th (p from there to t_max, Eq. 2.2; p_app likewise) and
        # convert against the free forces of the same sweep.
        t = Trial(cases)
        t.set_study_options(opts.get("study-options", ""))
        try:
            if pos:
                t.apply([float(x) for x in pos[:5]])
            out = os.path.join(t.dir, "out")
            run_study(binary, t.cases, os.path.join(t.cases, "studies", "seed_test_plan.yaml"), out)
            with open(os.path.join(out, "results.csv")) as f:
                rows = list(csv.DictReader(f))
            thresholds = [float(x) for x in opts.get("thresholds", "0,2,5,10,20").split(",")]
            traces = {}
            for r in rows:
                if float(r["free_mass_kg"]) != 0:
                    continue
                key = (r["robot"], r["payload_kg"], r["device"], r["body_area"], r["speed_mm_s"])
                path = os.path.join(t.dir, "trace.csv")
                subprocess.run([binary, "simulate", "--cases", t.cases, "--robot", r["robot"], "--payload",
                                r["payload_kg"] + "kg", "--body-area", r["body_area"], "--device", r["device"],
                                "--speed", r["speed_mm_s"] + "mm/s", "--trace", path], check=True,
                               capture_output=True)
                with open(path) as f:
                    tr = [(float(a), float(b)) for a, b in list(csv.reader(f))[1:]]
                traces[key] = tr
            for th in thresholds:
                d, a, dt, at = [], [], [], []
                for r in rows:
                    mh = float(r["free_mass_kg"])
                    if mh == 0 or not r["free_force_N"]:
                        continue
                    tr = traces[(r["robot"], r["payload_kg"], r["device"], r["body_area"], r["speed_mm_s"])]
                    peak_i = max(range(len(tr)), key=lambda i: tr[i][1])
                    fpk, tpk = tr[peak_i][1], tr[peak_i][0]
                    lim = max(th, 0.01 * fpk)
                    if lim >= fpk:  # the trigger never fires: no conversion (counted as missing)
                        continue
                    i0 = next(i for i in range(1, peak_i + 1) if tr[i][1] >= lim)
                    t0 = tr[i0 - 1][0] + (lim - tr[i0 - 1][1]) / (tr[i0][1] - tr[i0 - 1][1]) * (tr[i0][0] - tr[i0 - 1][0])
                    p = (tr[i0][0] - t0) * 0.5 * (lim + tr[i0][1]) + sum(
                        0.5 * (tr[i][1] + tr[i + 1][1]) * (tr[i + 1][0] - tr[i][0]) for i in range(i0, peak_i))
                    pa = 0.5 * (tpk - t0) * fpk
                    v = float(r["speed_mm_s"]) / 1000
                    ff, fx = float(r["free_force_N"]), float(r["fixed_peak_force_N"])
                    for mom, dl, al in ((p, d, a), (pa, dt, at)):
                        fc = fx * math.sqrt(mh / (mh + mom / v))
                        dl.append(fc / ff - 1)
                        al.append(fc - ff)
                n = len(d)
                print("(%d of the conversions) " % n, end="")
                print("t0 at max(%g N, 1 %% of peak): with p %+5.1f %% %+5.1f N %5.1f %% conservative;"
                      " with p_app %+5.1f %% %+5.1f N %5.1f %%" % (
                          th, 100 * sum(d) / n, sum(a) / n, 100 * sum(x >= 0 for x in a) / n,
                          100 * sum(dt) / n, sum(at) / n, 100 * sum(x >= 0 for x in at) / n))
        finally:
            t.close()
        return 0
    if cmd == "fit":
        start = [float(x) for x in opts.get("start", "5.2,8,100,500,300").split(",")]
        which = opts.get("targets", "s7")
        if "bounds" in opts:  # lo:hi,lo:hi,... for a, m_D, c_T, c_D, d_D
            BOUNDS[:] = [tuple(float(x) for x in b.split(":")) for b in opts["bounds"].split(",")]
        keys = [k for k, _, _ in TARGETS if which == "all" or any(k.startswith(w) for w in which.split(","))]
        t = Trial(cases)
        t.set_study_options(opts.get("study-options", ""))
        best = [float("inf"), None]

        def f(x):
            p = [min(max(math.exp(v), lo), hi) for v, (lo, hi) in zip(x, BOUNDS)]
            outside = sum((math.log(math.exp(v) / min(max(math.exp(v), lo), hi))) ** 2 for v, (lo, hi) in
                          zip(x, BOUNDS))
            t.apply(p)
            try:
                fig = figures(binary, t.cases, os.path.join(t.dir, "out"))
            except (RuntimeError, KeyError) as e:
                print("failed:", e, file=sys.stderr)
                return 1e6
            c = cost(fig, keys) + 1e3 * outside
            if c < best[0]:
                best[0], best[1] = c, (p, fig)
                print("cost %.3f  %s" % (c, "  ".join("%s=%s" % (n, fmt(v)) for n, v in zip(NAMES, p))),
                      flush=True)
            return c

        try:
            nelder_mead(f, [math.log(v) for v in start], 0.25, int(opts.get("iterations", "150")))
        finally:
            t.close()
        p, fig = best[1]
        print("best:", " ".join(fmt(v) for v in p))
        print(table(fig))
        return 0
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
