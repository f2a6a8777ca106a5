#!/usr/bin/env bash
# tests/cli_bad_input.sh PFMD_EXPLORER: the command line of `pfmd-explorer simulate`.
# Every bad argument set must exit with status 2 and one stderr line naming what is wrong; good runs must
# give parseable JSON, the closed-form peak v*sqrt(k*m), and a trace file.
set -u
exe=${1:?usage: cli_bad_input.sh PATH/TO/pfmd-explorer}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"

# Bad argument sets: expected stderr fragment | arguments (split on spaces).
bad_cases=(
  "--robot-mass: must be greater than zero|simulate --robot-mass -10kg"
  "--robot-mass: must be greater than zero|simulate --robot-mass 0"
  "--link-mass: must be greater than zero|simulate --link-mass 0kg"
  "--speed: expected a speed such as 300mm/s|simulate --speed nan"
  "--speed: expected a speed such as 300mm/s|simulate --speed inf"
  "unknown or ambiguous option '--bogus'|simulate --bogus 3"
  "--speed: missing value|simulate --speed"
  "--speed: missing value|simulate --speed --json"
  "--speed: expected a speed such as 300mm/s, not '3kg'|simulate --speed 3kg"
  "--spring: expected a stiffness|simulate --spring 25N"
  "--speed: expected a speed|simulate --speed 1.5.3mm/s"
  "--device: no device 'FOO'|simulate --device FOO"
  "--pad-model: unknown value 'linear'|simulate --pad-model linear"
  "--drive: unknown value 'go'|simulate --drive go"
  "--free-mass: must exceed the bumper mass|simulate --free-mass 0.05kg"
  "--free-mass: must exceed the bumper mass|simulate --free-mass 1kg --bumper-mass 2kg"
  "--dt: time step 0.05 s cannot resolve the contact|simulate --dt 0.05"
  "--dt: must be greater than zero|simulate --dt -1e-4s"
  "--robot-mass: is the single rigid mass|simulate --robot-mass 10kg --link-mass 5kg"
  "--joint-stiffness: needed with --drive-mass|simulate --drive-mass 2kg"
  "--guide-friction: only applies to a free PFMD|simulate --guide-friction 2N"
  "--noise: only applies to a recording|simulate --noise 1N"
  "--force-threshold: only applies with --drive stop|simulate --force-threshold 50N"
  "--pad-stiffness: with --pad-model hunt-crossley give a bare number|simulate --pad-model hunt-crossley --pad-stiffness 1e9N/m --pad-damping 0"
  "--seed: expected a whole number|simulate --device PRMS --seed -1"
  "unexpected argument 'extra'|simulate extra"
  "unknown command 'frobnicate'|frobnicate"
)

# Runs one bad case: status 2, exactly one stderr line, containing the fragment.
check_bad() {
  local fragment=${1%%|*} args=${1#*|}
  local -a argv
  read -r -a argv <<<"$args"
  "$exe" "${argv[@]}" >"$tmp/out" 2>"$tmp/err"
  local status=$? lines
  lines=$(wc -l <"$tmp/err")
  if [[ $status -ne 2 ]]; then
    fail "[$args] exit status $status, expected 2 ($(head -c 300 "$tmp/err"))"
  elif [[ $lines -ne 1 ]]; then
    fail "[$args] $lines stderr lines, expected 1: $(cat "$tmp/err")"
  elif ! grep -qF -- "$fragment" "$tmp/err"; then
    fail "[$args] stderr lacks '$fragment': $(cat "$tmp/err")"
  else
    pass
  fi
}

for c in "${bad_cases[@]}"; do check_bad "$c"; done

# Runs a good command line; its stdout lands in $tmp/out. Returns the exit status.
run_good() {
  "$exe" "$@" >"$tmp/out" 2>"$tmp/err"
  local status=$?
  [[ $status -eq 0 ]] || fail "[$*] exit status $status: $(cat "$tmp/err")"
  return $status
}

# JSON has exactly the documented keys; NaN became null (json.load accepts bare NaN, so reject it).
if run_good simulate --json; then
  if python3 -c '
import json, sys
text = sys.stdin.read()
assert "NaN" not in text and "Infinity" not in text, text
d = json.loads(text)
keys = {"peak_force_N", "peak_time_s", "contact_start_s", "momentum_Ns", "momentum_triangle_Ns",
        "contact_duration_s", "energy_error", "sampled_peak_force_N", "warnings", "dt_s", "steps",
        "stop_trip_time_s", "link_mass_kg", "drive_mass_kg", "joint_stiffness_N_per_mm"}
assert set(d) == keys, set(d) ^ keys
assert d["sampled_peak_force_N"] is None and isinstance(d["warnings"], list)
assert d["peak_force_N"] > 0 and d["steps"] > 0
' <"$tmp/out"; then pass; else fail "simulate --json: $(cat "$tmp/out")"; fi
fi

# A device gives a sampled peak.
if run_good simulate --json --device kolrobot; then
  if python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["sampled_peak_force_N"] > 0, d' \
    <"$tmp/out"; then pass; else fail "--device kolrobot: $(cat "$tmp/out")"; fi
fi

# Closed form: a rigid mass on a spring through a very stiff pad peaks at v*sqrt(k*m) = 150 N.
if run_good simulate --json --robot-mass 10kg --speed 300mm/s --spring 25N/mm --pad-stiffness 1e6N/mm \
  --pad-damping 0 --bumper-mass 0.01; then
  if python3 -c '
import json, math, sys
d = json.load(sys.stdin)
expected = 0.3 * math.sqrt(25000 * 10)
assert abs(d["peak_force_N"] / expected - 1) < 0.01, (d["peak_force_N"], expected)
' <"$tmp/out"; then pass; else fail "closed-form peak: $(cat "$tmp/out")"; fi
fi

# The same speed in other units gives the same peak.
run_good simulate --json --speed 0.3m/s && cp "$tmp/out" "$tmp/a.json"
run_good simulate --json --speed 300 && cp "$tmp/out" "$tmp/b.json"
if [[ -s $tmp/a.json && -s $tmp/b.json ]]; then
  if python3 -c '
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
assert a["peak_force_N"] == b["peak_force_N"], (a, b)
' "$tmp/a.json" "$tmp/b.json"; then pass; else fail "0.3m/s and bare 300 differ"; fi
fi

# --trace writes a CSV with a header and > 10 rows, and no temporary file is left behind.
if run_good simulate --trace "$tmp/trace.csv" --device PRMS; then
  if [[ -f $tmp/trace.csv && $(head -n 1 "$tmp/trace.csv") == "time_s,force_N" &&
    $(wc -l <"$tmp/trace.csv") -gt 11 && -f $tmp/trace_recorded.csv ]] &&
    ! ls "$tmp"/*.tmp.* >/dev/null 2>&1; then
    pass
  else
    fail "--trace: $(ls "$tmp"; head -n 3 "$tmp/trace.csv" 2>/dev/null)"
  fi
fi

# A trace that cannot be written is a runtime failure (status 1), not a usage error. Missing folders are
# created, so the unwritable place is below a plain file (root may write anywhere else).
: > "$tmp/plain_file"
"$exe" simulate --trace "$tmp/plain_file/t.csv" >/dev/null 2>"$tmp/err"
if [[ $? -eq 1 ]] && grep -qF "cannot write" "$tmp/err"; then pass; else fail "unwritable --trace: $(cat "$tmp/err")"; fi

# --help and --version succeed.
if run_good simulate --help && grep -qF -- "--speed SPEED [mm/s]" "$tmp/out"; then pass; else fail "simulate --help"; fi
if run_good --version && grep -q "^pfmd-explorer [0-9]" "$tmp/out"; then pass; else fail "--version"; fi

finish
