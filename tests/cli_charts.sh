#!/usr/bin/env bash
# tests/cli_charts.sh EXE SOURCE_DIR: the charts and report.html of the default study as a reader gets them —
# every chart as PNG and as valid SVG (--chart-format both; SVG alone by default) (xmllint, else python3's parser) with its text as text; what the
# charts must say (extrapolated speeds marked and listed, histogram marks, map samples, the limit in no
# series colour); --chart-format png|svg and a wrong value; then report.html in headless Chromium
# (tests/browser_report.py: images load, no console error, not blank, A4 PDF <= 30 pages and <= 8 MB).
set -u
exe="$1"
src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"

out="$tmp/sweep"
"$exe" sweep --output "$out" --quiet --chart-format both >"$tmp/log" 2>&1
check "the default sweep runs (--chart-format both)" '[[ $? -eq 0 ]]'
charts="$out/charts"
png=$(ls "$charts"/*.png | wc -l)
svg=$(ls "$charts"/*.svg | wc -l)
check "one SVG per PNG ($png PNG, $svg SVG)" '[[ $png -gt 100 && $png -eq $svg ]]'

# valid XML: xmllint when installed (libxml2-utils), python3's parser in any case
if command -v xmllint >/dev/null; then
  check "xmllint accepts every SVG" 'xmllint --noout "$charts"/*.svg "$out"/seed_*/charts/*.svg 2>"$tmp/xmllint"'
fi
python3 - "$out" >"$tmp/svgcheck" 2>&1 <<'EOF'
import csv, glob, os, re, sys
import xml.etree.ElementTree as ET
out = sys.argv[1]
NS = "{http://www.w3.org/2000/svg}"
bad = []
def texts(path):
    root = ET.parse(path).getroot()
    assert root.tag == NS + "svg", path
    return root, [("".join(t.itertext())) for t in root.iter(NS + "text")]
for path in glob.glob(out + "/charts/*.svg"):
    root, words = texts(path)
    if len(words) < 10:
        bad.append(f"{path}: only {len(words)} text elements")
# the extrapolated permissible speeds of a free configuration are listed with "*" in its chart, not drawn
rows = list(csv.DictReader(open(out + "/permissible_speeds.csv")))
checked = 0
for r in rows:
    if r["free_mass_kg"] == "0" or r["extrapolated"] != "yes" or r["method"] == "fixed":
        continue
    name = f"{out}/charts/force_speed_{r['robot']}_{float(r['payload_kg']):g}kg_{r['device']}_area{r['body_area']}_free{float(r['free_mass_kg']):g}kg.svg"
    if not os.path.exists(name):
        continue
    words = " ".join(texts(name)[1])
    speed = f"{float(r['permissible_speed_mm_s']):.0f}*"
    if "extrapolated" not in words or speed not in words:
        bad.append(f"{name}: extrapolated {r['method']} {speed} not marked")
    checked += 1
if checked < 10:
    bad.append(f"only {checked} extrapolated speeds found to check")
# within the range, every permissible speed is named with its value in the legend
root, words = texts(glob.glob(out + "/charts/force_speed_UR10e_3.6kg_KOLROBOT_area8_free17kg.svg")[0])
joined = " ".join(words)
for label in ("permissible, fixed:", "permissible, free:", "transient limit 280 N"):
    if label not in joined:
        bad.append(f"UR10e 3.6 kg area 8 17 kg: no '{label}'")
# the limit line is black dash-dot; no data series (a polyline of more than 2 points) is black
for path in glob.glob(out + "/charts/force_speed_*.svg"):
    root = ET.parse(path).getroot()
    for p in root.iter(NS + "polyline"):
        if p.get("stroke") == "#000000" and len(p.get("points").split()) > 2:
            bad.append(f"{path}: a black series (the limit's colour)"); break
# histograms: exact and mean named; maps: the samples shown, one colour bar range for both panels
_, words = texts(out + "/charts/error_histograms.svg")
joined = " ".join(words)
for label in ("exact (0)", "mean", "% conservative"):
    if label not in joined:
        bad.append(f"error_histograms: no '{label}'")
for path in glob.glob(out + "/charts/conservativeness_*.svg"):
    _, words = texts(path)
    if "simulated sample (one cell each)" not in " ".join(words):
        bad.append(f"{path}: samples not shown")
for b in bad[:20]:
    print("FAIL:", b)
print(f"checked {checked} extrapolated speeds; {len(bad)} problems")
sys.exit(1 if bad else 0)
EOF
check "the SVGs say what the charts mean ($(tail -1 "$tmp/svgcheck"))" '[[ $? -eq 0 ]] || { cat "$tmp/svgcheck"; false; }'

# the report links every figure to its file, SVG first
check "report.html shows the SVGs" 'grep -q "<img src=\"charts/force_speed_UR10e_3.6kg_KOLROBOT_area8.svg\"" "$out/report.html"'
check "the summary comes first" '[[ $(grep -n "Summary: permissible speeds" "$out/report.html" | cut -d: -f1) -lt $(grep -n "Provenance of this run" "$out/report.html" | cut -d: -f1) ]]'

# formats
"$exe" chart "$out/results.sqlite" --chart-format png >"$tmp/log" 2>&1
check "chart --chart-format png runs" '[[ $? -eq 0 ]]'
check "chart --chart-format png leaves no older SVG for report.html to show" \
  '[[ $(ls "$out/charts" | grep -c "\.svg$") -eq 0 ]] && grep -q "<img src=\"charts/force_speed_UR10e_3.6kg_KOLROBOT_area8.png\"" "$out/report.html"'
"$exe" chart "$out/results.sqlite" --chart-format both >/dev/null 2>&1 || fail "chart (both formats again, for the browser test)"
rm -rf "$tmp/only_svg"
"$exe" sweep --output "$tmp/only_svg" --quiet >"$tmp/log" 2>&1
check "sweep writes SVG only by default (no PNG)" '[[ $? -eq 0 && $(ls "$tmp/only_svg/charts" | grep -c "\.png$") -eq 0 && $(ls "$tmp/only_svg/charts" | grep -c "\.svg$") -gt 100 ]]'
expect_error "--chart-format: expected png, svg or both, not 'jpg'" sweep --output "$tmp/x" --chart-format jpg
expect_error "--chart-format: expected png, svg or both, not 'PNG'" chart "$out/results.sqlite" --chart-format PNG

# the report in a real browser
if command -v chromium >/dev/null; then
  python3 "$src/tests/browser_report.py" "$out/report.html" --max-pages 30 --max-mb 8 >"$tmp/browser" 2>&1
  check "report.html in headless Chromium ($(grep PDF "$tmp/browser"))" '[[ $? -eq 0 ]] || { cat "$tmp/browser"; false; }'
else
  echo "chromium not installed: browser check skipped"
fi
finish
