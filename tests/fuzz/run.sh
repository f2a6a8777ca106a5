#!/usr/bin/env bash
# tests/fuzz/run.sh BUILD_DIR SECONDS [HARNESS...]: runs each libFuzzer harness (default: all four) for
# SECONDS on a copy of its seed corpus and of its seeds.txt files (the repository is not modified), with its dictionary. Fails when
# any harness finds a crash, a leak, a timeout or an out-of-memory; the input is then kept in a temporary
# folder whose path is printed: add it to tests/fuzz/corpus/HARNESS/ as a regression once fixed.
# Prints the executions of each harness. Build the harnesses first (tests/fuzz/CMakeLists.txt).
set -u
build=${1:?usage: run.sh BUILD_DIR SECONDS [HARNESS...]}
seconds=${2:?usage: run.sh BUILD_DIR SECONDS [HARNESS...]}
shift 2
here=$(cd "$(dirname "$0")" && pwd)
harnesses=("$@")
[[ ${#harnesses[@]} -gt 0 ]] || harnesses=(fuzz_trace_read fuzz_cases fuzz_units fuzz_urdf)
declare -A dict=([fuzz_trace_read]=trace_read.dict [fuzz_cases]=cases.dict [fuzz_units]=units.dict
                [fuzz_urdf]=urdf.dict)
root=$(cd "$here/../.." && pwd)
declare -A more_seeds=()   # seeds.txt: the repository's own case and URDF files
while read -r name globs; do more_seeds[$name]=$globs; done < <(grep -v '^#' "$here/seeds.txt")

work=$(mktemp -d "${TMPDIR:-/tmp}/pfmd_fuzz.XXXXXX")
failed=0
total=0
for h in "${harnesses[@]}"; do
  exe="$build/tests/fuzz/$h"
  if [[ ! -x $exe ]]; then
    echo "$h: not built ($exe missing: configure with CC=clang -DPFMD_FUZZ=ON)"
    failed=$((failed + 1))
    continue
  fi
  mkdir -p "$work/$h/corpus" "$work/$h/artifacts"
  cp "$here/corpus/$h/." "$work/$h/corpus/" -r
  for seed in ${more_seeds[$h]:-}; do cp "$root"/$seed "$work/$h/corpus/"; done
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
        -artifact_prefix="$work/$h/artifacts/")
  [[ -n ${dict[$h]:-} ]] && args+=(-dict="$here/${dict[$h]}")
  TMPDIR="$work/$h" "$exe" "${args[@]}" "$work/$h/corpus" >"$work/$h/log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$h/log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$work/$h/log" | tail -1)
  total=$((total + ${execs:-0}))
  if [[ $rc -ne 0 ]] || ls "$work/$h/artifacts/"* >/dev/null 2>&1; then
    failed=$((failed + 1))
    echo "$h: FAILED (exit $rc) after ${execs:-?} executions; inputs in $work/$h/artifacts/, log $work/$h/log:"
    grep -E "ERROR|SUMMARY|check failed|runtime error" "$work/$h/log" | head -5
  else
    echo "$h: ${execs:-?} executions in ${seconds} s, ${cov:-cov: ?}, corpus $(ls "$work/$h/corpus" | wc -l) inputs, no crash"
  fi
done
echo "fuzzing: $total executions, $failed harness(es) failed"
if [[ $failed -eq 0 ]]; then rm -rf "$work"; fi
[[ $failed -eq 0 ]]
