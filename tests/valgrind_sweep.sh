#!/usr/bin/env bash
# tests/valgrind_sweep.sh EXE: valgrind memcheck on a small study and on the commands around it.
# A 2-campaign study of 10 scenarios is swept (one thread, no charts), then resumed from its store; one
# measured trace is converted (with its chart), one impact simulated with a device, trace and JSON; and
# the error paths of a malformed trace, a malformed study and an unwritable output folder run too. Any
# memcheck error (invalid read or write, use of uninitialised memory, bad free) or definite or indirect
# leak fails (--error-exitcode=99); "still reachable" blocks (libgomp's pool, OpenCV's and UDUNITS-2's
# caches) do not count. tests/valgrind.supp is used when present. About 40 s.
set -u
exe=${1:?usage: valgrind_sweep.sh PATH/TO/pfmd-explorer}
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v valgrind >/dev/null; then
  echo "SKIP: valgrind not installed"
  exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
vg=(valgrind --tool=memcheck --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect
    --show-leak-kinds=definite,indirect --track-origins=yes --num-callers=40)
[[ -f $here/valgrind.supp ]] && vg+=(--suppressions="$here/valgrind.supp")
source "$here/lib.sh"
total_errors=0

cat >"$tmp/tiny.yaml" <<EOF
name: tiny
options: {output: $tmp/out}
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8],
     speeds: {from_mm_s: 100, to_mm_s: 300, step_mm_s: 100}, free_masses_kg: [17.1]}
  - {robot: UR10e, payloads_kg: [6.9], devices: [PRMS], body_areas: [25],
     speeds: {from_mm_s: 200, to_mm_s: 400, step_mm_s: 200}, free_masses_kg: [7]}
EOF
printf 'name: bad\ncampaigns:\n  - {robot: UR10e, payloads_kg: [5, 5], devices: [KOLROBOT], body_areas: [8], speeds: {from_mm_s: 50, to_mm_s: 100, step_mm_s: 50}}\n' >"$tmp/bad.yaml"
printf 'Time [ms];Force [N]\n0,0;0\n1,0;40\n2,0;80\n3,0;95\n4,0;60\n5,0;20\n6,0;0\n' >"$tmp/trace.csv"
printf 'time_s,force_N\n0,1\n0.001,2\n0.001,3\n' >"$tmp/dup.csv"
: >"$tmp/plain"

# run NAME EXPECTED_STATUS ARGS...: the command under memcheck; its status must be EXPECTED_STATUS (not 99).
run() {
  local name=$1 want=$2
  shift 2
  local log="$tmp/$name.vg"
  "${vg[@]}" --log-file="$log" "$exe" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err"
  local rc=$? errors
  errors=$(sed -n 's/.*ERROR SUMMARY: \([0-9]*\) errors.*/\1/p' "$log" | tail -1)
  total_errors=$((total_errors + ${errors:-1}))
  if [[ $rc -eq $want && ${errors:-1} -eq 0 ]]; then
    pass
    echo "$name: 0 errors, $(grep -o 'definitely lost: [0-9,]* bytes' "$log" | head -1 || echo 'no leaks')"
  else
    fail "$name: exit status $rc (expected $want), ${errors:-?} memcheck errors; $(head -c 300 "$tmp/$name.err")"
    grep -A25 -E "Invalid|uninitialised|definitely lost in|indirectly lost in|Mismatched|invalid free" "$log" | head -60
  fi
}

run sweep 0 sweep "$tmp/tiny.yaml" --threads 1 --quiet --no-charts
run sweep_resume 0 sweep "$tmp/tiny.yaml" --threads 1 --quiet --no-charts
grep -q "0 simulated now, 10 from the store" "$tmp/sweep_resume.out" ||
  fail "the resumed sweep did not come from the store: $(cat "$tmp/sweep_resume.out")"
run convert 0 convert "$tmp/trace.csv" --speed 300mm/s --free-mass 17.1kg --mass-uncertainty 1kg --chart "$tmp/c.png"
run simulate 0 simulate --robot UR10e --payload 10.2kg --body-area 8 --device KOLROBOT --speed 340mm/s \
  --trace "$tmp/t.csv" --json
run convert_bad_trace 2 convert "$tmp/dup.csv" --speed 300 --free-mass 10
run sweep_bad_study 2 sweep "$tmp/bad.yaml" --quiet
run sweep_unwritable 1 sweep "$tmp/tiny.yaml" --output "$tmp/plain/out" --threads 1 --quiet --no-charts

echo "memcheck errors: $total_errors (definite and indirect leaks included)"
finish
