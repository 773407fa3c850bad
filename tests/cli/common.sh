# Shared by the CLI tests: a scratch folder removed on exit, failure counting, and the bad-input
# check (exit code 2, a message naming what is wrong, no output left behind). Source it after
# setting sws.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

expect_error() {  # name, out dir ("" for none), pattern, sws args...
  local name="$1" out="$2" pattern="$3"
  shift 3
  "$sws" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit code $rc, expected 2"
  grep -q -- "$pattern" "$tmp/err" || fail "$name: message lacks '$pattern': $(cat "$tmp/err")"
  if [ -n "$out" ] && [ -e "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then fail "$name: left output in $out"; fi
}
