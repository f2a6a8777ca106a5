# tests/lib.sh: what the command-line tests share. Source it after setting `exe` (the binary) and `tmp`
# (the script's scratch folder): counters, check helpers, and `finish`, which prints "N passed, M failed"
# and sets the exit status.
passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

# check "name" 'shell condition': passes when the condition (evaluated) holds.
check() { if eval "$2"; then pass; else fail "$1"; fi; }

# expect_error "fragment" args...: exit status 2 and one stderr line containing the fragment.
expect_error() {
  local fragment="$1"
  shift
  "$exe" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [[ $rc -eq 2 ]] && grep -qF -- "$fragment" "$tmp/err" && [[ $(wc -l <"$tmp/err") -eq 1 ]]; then
    pass
  else
    fail "[$*] status $rc, stderr: $(cat "$tmp/err")"
  fi
}

# check_json "python expression on d" args...: the command succeeds and its JSON satisfies the expression.
check_json() {
  local expr="$1"
  shift
  if "$exe" "$@" >"$tmp/out" 2>"$tmp/err" &&
    python3 -c "import json,sys,math; d=json.load(open('$tmp/out')); sys.exit(0 if ($expr) else 1)"; then
    pass
  else
    fail "[$*] expected $expr; got $(cat "$tmp/out") $(cat "$tmp/err")"
  fi
}

# stored DIR: the impacts stored so far in DIR/results.sqlite (0 before there is one; sqlite3's CLI starts
# in milliseconds, so polling with it misses little).
stored() {
  local n=""
  [[ -f "$1/results.sqlite" ]] && n=$(sqlite3 -readonly "$1/results.sqlite" "select count(*) from impacts" 2>/dev/null)
  echo "${n:-0}"
}

# wait_stored DIR N PID: waits (up to a minute) until the sweep writing to DIR has stored at least N
# scenarios; 1 when its process PID ended first or the minute passed.
wait_stored() {
  for _ in $(seq 1 3000); do
    [[ $(stored "$1") -ge $2 ]] && return 0
    kill -0 "$3" 2>/dev/null || return 1
    sleep 0.02
  done
  return 1
}

# finish: the counts; exit status 0 only when nothing failed (use as a script's last command).
finish() {
  echo "$passed passed, $failed failed"
  [[ $failed -eq 0 ]]
}
