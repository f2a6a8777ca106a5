#!/usr/bin/env bash
# tests/cli_faults.sh EXE: file-system faults — an unwritable output folder, a full disk, a read-only and a
# corrupt results store. Each must end with exit status 1 or 2 and one stderr line saying what went wrong,
# leave no half-written output (complete or absent, no temporary files) and damage no stored result: the
# store is compared byte for byte, or table by table, before and after; a sweep that failed on a full disk
# resumes to the very results of an undisturbed run. Needs sqlite3; the mount, chattr and mknod cases need
# root and print SKIP without it. (Bad arguments: cli_matrix.sh; kill -9 and Ctrl-C: cli_sweep.sh.)
set -u
exe=${1:?usage: cli_faults.sh PATH/TO/pfmd-explorer}
tmp=$(mktemp -d)
mounts=()
immutable=()
cleanup() {
  local i
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do umount "${mounts[i]}" 2>/dev/null || umount -l "${mounts[i]}" 2>/dev/null; done
  for f in "${immutable[@]}"; do chattr -i "$f" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
source "$(dirname "$0")/lib.sh"
skipped=0
faults=0
lost=0
skip() { skipped=$((skipped + 1)); echo "SKIP: $*"; }

# expect_fault NAME REGEX CMD...: one injected fault. Exit status 1 or 2, exactly one stderr line matching
# REGEX (extended, case-insensitive), no temporary file (*.tmp.*) left anywhere under $tmp.
expect_fault() {
  local name=$1 regex=$2
  shift 2
  faults=$((faults + 1))
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$? lines
  lines=$(wc -l <"$tmp/err")
  local leftovers
  leftovers=$(find "$tmp" -name '*.tmp.*' 2>/dev/null | head -3)
  if [[ $rc -ne 1 && $rc -ne 2 ]]; then
    fail "$name: exit status $rc, expected 1 or 2 ($(head -c 300 "$tmp/err"))"
  elif [[ $lines -ne 1 ]]; then
    fail "$name: $lines stderr lines, expected 1: $(head -c 600 "$tmp/err")"
  elif ! grep -qiE -- "$regex" "$tmp/err"; then
    fail "$name: stderr lacks /$regex/: $(cat "$tmp/err")"
  elif [[ -n $leftovers ]]; then
    fail "$name: temporary files left: $leftovers"
  else
    pass
  fi
}

# The rows of the result tables (not `runs`, which records each attempt, nor the run_id each row names),
# in key order, as one digest; read from a copy so that neither a read-only folder nor a WAL journal gets
# in the way. A store that cannot be read gives the digest of its error, so "as before" holds for a
# damaged one too.
table_digest() {
  local dir=$1 scratch
  scratch=$(mktemp -d "$tmp/digest.XXXXXX")
  cp "$dir/results.sqlite" "$scratch/" 2>/dev/null
  [[ -f $dir/results.sqlite-wal ]] && cp "$dir/results.sqlite-wal" "$scratch/"
  python3 - "$scratch/results.sqlite" <<"PY" 2>&1 | md5sum | cut -d' ' -f1
import sqlite3, sys
try:
    db = sqlite3.connect("file:" + sys.argv[1] + "?mode=ro", uri=True)
    for table in ("scenarios", "impacts", "conversions", "permissible_speeds"):
        cols = [r[1] for r in db.execute("pragma table_info(%s)" % table) if r[1] != "run_id"]
        for row in db.execute("select %s from %s order by 1, 2" % (", ".join(cols), table)):
            print(table, repr(row))
except Exception as e:
    print("error:", e)
PY
  rm -rf "$scratch"
}
count() { sqlite3 -readonly "$1/results.sqlite" "select count(*) from $2" 2>/dev/null || echo 0; }

# mount_tmpfs DIR SIZE: a tiny file system (root only); returns 1 when mounting is not allowed.
mount_tmpfs() {
  mkdir -p "$1"
  mount -t tmpfs -o "size=$2" tmpfs "$1" 2>/dev/null || return 1
  mounts+=("$1")
}
# mount_readonly DIR: DIR bound read-only onto itself (root only); returns 1 when not allowed.
mount_readonly() {
  mount --bind "$1" "$1" 2>/dev/null || return 1
  mounts+=("$1")
  mount -o remount,bind,ro "$1" 2>/dev/null || return 1
  ! touch "$1/.probe" 2>/dev/null
}
unmount() {
  umount "$1" || return 1
  local keep=() m
  for m in "${mounts[@]}"; do [[ $m == "$1" ]] || keep+=("$m"); done
  mounts=("${keep[@]}")
}

# A tiny study: 2 campaigns, 10 scenarios, well under a second.
cat >"$tmp/tiny.yaml" <<EOF
name: tiny
options: {output: $tmp/unused}
campaigns:
  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [8],
     speeds: {from_mm_s: 100, to_mm_s: 300, step_mm_s: 100}, free_masses_kg: [17.1]}
  - {robot: UR10e, payloads_kg: [6.9], devices: [PRMS], body_areas: [25],
     speeds: {from_mm_s: 200, to_mm_s: 400, step_mm_s: 200}, free_masses_kg: [7]}
EOF
sweep() { "$exe" sweep "$tmp/tiny.yaml" --threads 1 --quiet --no-charts "$@"; }
sweep --output "$tmp/ref" >/dev/null 2>"$tmp/err" || { echo "FAIL: reference sweep: $(cat "$tmp/err")"; exit 1; }
ref_digest=$(table_digest "$tmp/ref")
ref_rows=$(count "$tmp/ref" impacts)
check "reference sweep stores 10 scenarios" '[[ $ref_rows -eq 10 ]]'
printf 'time_s,force_N\n0,0\n0.001,40\n0.002,80\n0.003,60\n0.004,20\n0.005,0\n' >"$tmp/trace.csv"
: >"$tmp/plain"   # a plain file: nothing can be created below it, not even by root

# a copy of the reference output folder, store and exports, to damage
fresh_copy() { rm -rf "$1" && cp -r "$tmp/ref" "$1"; }

# ---- 1. An unwritable output folder ---------------------------------------------------------------
for place in "$tmp/plain/out" /proc/pfmd_faults_$$/out /sys/pfmd_faults_$$; do
  expect_fault "sweep --output $place" "cannot (create|write).*output folder" sweep --output "$place"
done
check "nothing created below /proc or /sys" '[[ ! -e /proc/pfmd_faults_$$ && ! -e /sys/pfmd_faults_$$ ]]'
expect_fault "convert --chart below a file" "cannot write .*plain/c.png" \
  "$exe" convert "$tmp/trace.csv" --speed 300 --free-mass 10 --chart "$tmp/plain/c.png"
expect_fault "simulate --trace in /proc" "cannot write /proc/" "$exe" simulate --trace /proc/pfmd_faults_$$/t.csv
expect_fault "synth --out below a file" "cannot write" "$exe" synth --out "$tmp/plain/s.csv" --speed 200
expect_fault "init below a file" "cannot write" "$exe" init "$tmp/plain/study.yaml"
expect_fault "sensitivity --output below a file" "cannot|folder" "$exe" sensitivity --output "$tmp/plain/s"
# chart: the store is readable, charts/ cannot be made (a file has its name): nothing in the store changes
fresh_copy "$tmp/chart1"
: >"$tmp/chart1/charts"
cp "$tmp/chart1/results.sqlite" "$tmp/chart1.bak"
expect_fault "chart with charts/ unwritable" "cannot write|charts" "$exe" chart "$tmp/chart1/results.sqlite" --threads 1
check "chart left the store as it was" 'cmp -s "$tmp/chart1/results.sqlite" "$tmp/chart1.bak"'
# an export that cannot be written (a folder has its name): the sweep fails, the store keeps every row
fresh_copy "$tmp/export1"
rm "$tmp/export1/results.csv" && mkdir "$tmp/export1/results.csv"
expect_fault "sweep whose results.csv cannot be written" "cannot write .*results.csv" sweep --output "$tmp/export1"
check "failed export: every row still stored" '[[ $(table_digest "$tmp/export1") == "$ref_digest" ]]'
check "failed export: the other exports complete" 'cmp -s "$tmp/export1/permissible_speeds.csv" "$tmp/ref/permissible_speeds.csv" &&
  cmp -s "$tmp/export1/summary.json" "$tmp/ref/summary.json"'
# a read-only file system (a real EROFS, not permissions, which do not stop root)
mkdir -p "$tmp/rofs" && cp -r "$tmp/ref" "$tmp/rofs/store"
if mount_readonly "$tmp/rofs"; then
  expect_fault "sweep into a read-only file system" "read-only file system" sweep --output "$tmp/rofs/new"
  expect_fault "sweep of a store on a read-only file system" "read-only file system" sweep --output "$tmp/rofs/store"
  expect_fault "sweep --fresh of a store on a read-only file system" "read-only file system" \
    sweep --output "$tmp/rofs/store" --fresh
  expect_fault "chart of a store on a read-only file system" "unable to open|read-only|cannot" \
    "$exe" chart "$tmp/rofs/store/results.sqlite" --threads 1
  expect_fault "simulate --trace on a read-only file system" "read-only file system" \
    "$exe" simulate --trace "$tmp/rofs/t.csv"
  check "read-only file system: every row still stored" '[[ $(table_digest "$tmp/rofs/store") == "$ref_digest" ]]'
else
  skip "read-only bind mount not permitted (not root?)"
fi

# ---- 2. A full disk -----------------------------------------------------------------------------
# /dev/full refuses every write with ENOSPC. A node of our own (same major/minor) is used when mknod is
# allowed, so that a regression that replaced the output's node could never touch the system's /dev/full.
full=/dev/full
mknod "$tmp/full" c 1 7 2>/dev/null && full="$tmp/full"
expect_fault "simulate --trace to a full disk" "no space left" "$exe" simulate --trace "$full"
# a chart's name says its format (.png or .svg): the node again, under such a name
mknod "$tmp/full.png" c 1 7 2>/dev/null || ln -s /dev/full "$tmp/full.png"
expect_fault "convert --chart to a full disk" "no space left" \
  "$exe" convert "$tmp/trace.csv" --speed 300 --free-mass 10 --chart "$tmp/full.png"
check "full.png is still the device" '[[ -c $tmp/full.png ]]'
expect_fault "synth --out to a full disk" "no space left" "$exe" synth --out "$full" --speed 200
check "$full is still the device" '[[ -c $full ]]'
# A sweep on a tiny file system: it fails where the space runs out (schema, scenarios, speeds or an
# export, by the size); the store stays consistent, the exports are complete or absent, and with room
# again the same command finishes with the reference results: no row lost, none twice.
if mount_tmpfs "$tmp/small" 64k; then
  unmount "$tmp/small"
  for size in 64k 96k 128k 136k 140k 148k 156k; do
    d="$tmp/small_$size"
    mount_tmpfs "$d" "$size" || { fail "mount tmpfs $size"; continue; }
    faults=$((faults + 1))
    sweep --output "$d/out" >/dev/null 2>"$tmp/err"
    rc=$?
    if [[ $rc -eq 0 ]]; then
      pass # it fitted
    elif [[ $rc -eq 1 && $(wc -l <"$tmp/err") -eq 1 ]] && grep -qiE "disk is full|no space left" "$tmp/err"; then
      pass
    else
      fail "sweep on a $size disk: status $rc: $(cat "$tmp/err")"
    fi
    check "$size: store consistent" '[[ ! -s $d/out/results.sqlite ]] || [[ $(sqlite3 -readonly "$d/out/results.sqlite" "pragma integrity_check" 2>&1) == ok ]]'
    check "$size: no temporary file" '[[ -z $(find "$d" -name "*.tmp.*") ]]'
    for f in results.csv permissible_speeds.csv summary.json; do
      check "$size: $f complete or absent" '[[ ! -e $d/out/$f ]] || cmp -s "$d/out/$f" "$tmp/ref/$f"'
    done
    mount -o remount,size=16m "$d" || fail "remount $d"
    sweep --output "$d/out" >"$tmp/out" 2>"$tmp/err" || fail "$size: resume with room: $(cat "$tmp/err")"
    n=$(count "$d/out" impacts)
    lost=$((lost + ref_rows - n))
    check "$size: resumed to the reference rows ($n of $ref_rows)" '[[ $(table_digest "$d/out") == "$ref_digest" ]]'
    check "$size: resumed exports identical" 'cmp -s "$d/out/results.csv" "$tmp/ref/results.csv" &&
      cmp -s "$d/out/permissible_speeds.csv" "$tmp/ref/permissible_speeds.csv"'
    check "$size: no scenario twice" '[[ $(sqlite3 -readonly "$d/out/results.sqlite" "select count(*) - count(distinct key) from scenarios") -eq 0 ]]'
    unmount "$d"
  done
  # chart on a disk with room for the store but not for the charts: charts complete or absent
  d="$tmp/small_chart"
  mount_tmpfs "$d" "$(($(du -k "$tmp/ref/results.sqlite" | cut -f1) + 48))k" && cp "$tmp/ref/results.sqlite" "$d/" &&
    cp "$d/results.sqlite" "$tmp/small_chart.bak"
  expect_fault "chart on a full disk" "no space left|disk is full" "$exe" chart "$d/results.sqlite" --threads 1 --chart-format png
  check "chart on a full disk left the store as it was" 'cmp -s "$d/results.sqlite" "$tmp/small_chart.bak"'
  check "chart on a full disk: every PNG complete" 'python3 - "$d" <<"EOF"
import os, sys
for root, _, files in os.walk(sys.argv[1]):
    for f in files:
        if f.endswith(".png"):
            b = open(os.path.join(root, f), "rb").read()
            assert b[:8] == b"\x89PNG\r\n\x1a\n" and b[-8:-4] == b"IEND", f
EOF'
  unmount "$d"
else
  skip "tmpfs mount not permitted (not root?): no sweep on a full disk"
fi

# ---- 3. A read-only results store ------------------------------------------------------------------
# chmod does not stop root; the immutable attribute (ext2/3/4, also for root) does.
fresh_copy "$tmp/immutable"
rm -f "$tmp/immutable"/results.sqlite-*
cp "$tmp/immutable/results.sqlite" "$tmp/immutable.bak"
if chattr +i "$tmp/immutable/results.sqlite" 2>/dev/null; then
  immutable+=("$tmp/immutable/results.sqlite")
  expect_fault "sweep of an immutable store" "readonly database|read-only|permitted" sweep --output "$tmp/immutable"
  expect_fault "sweep --fresh of an immutable store" "readonly database|read-only|permitted" \
    sweep --output "$tmp/immutable" --fresh
  check "immutable store unchanged" 'cmp -s "$tmp/immutable/results.sqlite" "$tmp/immutable.bak"'
  "$exe" chart "$tmp/immutable/results.sqlite" --threads 1 >/dev/null 2>"$tmp/err"
  rc=$?
  check "chart reads an immutable store: $(cat "$tmp/err")" '[[ $rc -eq 0 && -s $tmp/immutable/report.html ]]'
  check "chart left the immutable store unchanged" 'cmp -s "$tmp/immutable/results.sqlite" "$tmp/immutable.bak"'
  chattr -i "$tmp/immutable/results.sqlite"
  # the whole folder immutable: no journal can be created next to the store
  rm -f "$tmp/immutable"/results.sqlite-*
  if chattr +i "$tmp/immutable"; then
    immutable+=("$tmp/immutable")
    expect_fault "sweep into an immutable folder" "cannot write in the output folder" sweep --output "$tmp/immutable"
    chattr -i "$tmp/immutable"
  fi
  check "immutable: every row still stored" '[[ $(table_digest "$tmp/immutable") == "$ref_digest" ]]'
else
  skip "chattr +i not supported here (not root, or not ext2/3/4)"
fi
mkdir -p "$tmp/isdir/results.sqlite"
expect_fault "sweep whose results.sqlite is a folder" "is a directory" sweep --output "$tmp/isdir"
expect_fault "chart of a folder" "is a directory" "$exe" chart "$tmp/isdir/results.sqlite"

# ---- 4. A corrupt results store ---------------------------------------------------------------------
mkdir -p "$tmp/random"
head -c 40960 /dev/urandom >"$tmp/random/results.sqlite"
cp "$tmp/random/results.sqlite" "$tmp/random.bak"
expect_fault "sweep of random bytes" "not an sqlite database" sweep --output "$tmp/random"
expect_fault "sweep --fresh of random bytes" "not an sqlite database" sweep --output "$tmp/random" --fresh
expect_fault "chart of random bytes" "not an sqlite database" "$exe" chart "$tmp/random/results.sqlite"
check "random bytes left as they were" 'cmp -s "$tmp/random/results.sqlite" "$tmp/random.bak"'
check "no export from random bytes" '[[ ! -e $tmp/random/results.csv ]]'
# a valid header over damaged pages
fresh_copy "$tmp/pages"
rm -f "$tmp/pages"/results.sqlite-* "$tmp/pages"/*.csv "$tmp/pages/summary.json"
python3 -c "
import os, sys
with open(sys.argv[1], 'r+b') as f:
    f.seek(8192); f.write(os.urandom(16384))" "$tmp/pages/results.sqlite"
before=$(table_digest "$tmp/pages")
expect_fault "sweep of damaged pages" "malformed|not a database" sweep --output "$tmp/pages"
expect_fault "chart of damaged pages" "malformed|not a database" "$exe" chart "$tmp/pages/results.sqlite" --threads 1
check "damaged pages: the result tables read as before" '[[ $(table_digest "$tmp/pages") == "$before" ]]'
check "no export from damaged pages" '[[ ! -e $tmp/pages/results.csv ]]'
# cut short (a copy that stopped half-way)
fresh_copy "$tmp/short"
rm -f "$tmp/short"/results.sqlite-*
truncate -s 10000 "$tmp/short/results.sqlite"
cp "$tmp/short/results.sqlite" "$tmp/short.bak"
expect_fault "sweep of a truncated store" "malformed" sweep --output "$tmp/short"
check "truncated store left as it was" 'cmp -s "$tmp/short/results.sqlite" "$tmp/short.bak"'
# another program's SQLite database
mkdir -p "$tmp/foreign"
sqlite3 "$tmp/foreign/results.sqlite" "create table notes(text); insert into notes values ('keep me');"
cp "$tmp/foreign/results.sqlite" "$tmp/foreign.bak"
expect_fault "sweep of another program's database" "not a pfmd-explorer results store" sweep --output "$tmp/foreign"
expect_fault "sweep --fresh of another program's database" "not a pfmd-explorer results store" \
  sweep --output "$tmp/foreign" --fresh
check "another program's database left as it was" 'cmp -s "$tmp/foreign/results.sqlite" "$tmp/foreign.bak"'

echo "faults injected: $faults, stored rows lost: $lost, skipped: $skipped"
[[ $lost -eq 0 ]] || fail "$lost stored rows lost"
finish
