#!/usr/bin/env bash
# Each bad input to `sws world generate` must fail with exit code 2, a message naming what is
# wrong and where, and leave no output behind.
set -u
sws="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

expect_error() {  # name, expected message (grep -E), args...
  local name="$1" pattern="$2"
  shift 2
  local out="$tmp/out_$name"
  "$sws" "$@" --out "$out" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAIL $name: exit code $rc, expected 2"; failures=$((failures + 1)); fi
  if ! grep -qE "$pattern" "$tmp/stderr"; then
    echo "FAIL $name: stderr lacks /$pattern/:"; cat "$tmp/stderr"; failures=$((failures + 1))
  fi
  if [ -e "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
    echo "FAIL $name: left output behind:"; ls -la "$out"; failures=$((failures + 1))
  fi
  echo "ok $name: $(head -c 200 "$tmp/stderr")"
}

base='name: t
origin: {latitude_deg: 40.6, longitude_deg: -75.4}
'
printf '%sgrid:\n  sidwalk_width_m: 3\n' "$base" >"$tmp/unknown_key.yaml"
printf '%sgrid:\n  sidewalk_width_m: -1\n' "$base" >"$tmp/negative_width.yaml"
printf '%sterrain:\n  row_grades: [0.05, 0.25]\n' "$base" >"$tmp/steep.yaml"
printf '%sgrid: [1, 2\n' "$base" >"$tmp/syntax.yaml"

expect_error unknown_key "unknown_key.yaml:4:3: unknown key 'grid.sidwalk_width_m'" world generate "$tmp/unknown_key.yaml"
expect_error negative_width "negative_width.yaml:4:21: grid.sidewalk_width_m: -1 is out of range" world generate "$tmp/negative_width.yaml"
expect_error steep_grade "steep.yaml:4:[0-9]+: terrain.row_grades\[1\]: 0.25 is out of range \[-0.2, 0.2\]" world generate "$tmp/steep.yaml"
expect_error syntax "syntax.yaml:[0-9]+:[0-9]+: YAML syntax error" world generate "$tmp/syntax.yaml"
expect_error missing_file "no_such_world.yaml: cannot read file \(no such file\)" world generate "$tmp/no_such_world.yaml"

# Unwritable output: a folder inside a read-only folder (root ignores permissions, so use /proc).
"$sws" world generate worlds/tiny.yaml --out /proc/sws_out >"$tmp/stdout" 2>"$tmp/stderr"
rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "/proc/sws_out: cannot create output folder" "$tmp/stderr"; then
  echo "FAIL unwritable: rc=$rc"; cat "$tmp/stderr"; failures=$((failures + 1))
else
  echo "ok unwritable: $(cat "$tmp/stderr")"
fi

# Bad arguments.
"$sws" world generate >"$tmp/stdout" 2>"$tmp/stderr"
if [ $? -eq 0 ] || ! grep -qi "required" "$tmp/stderr"; then echo "FAIL missing argument"; failures=$((failures + 1)); fi
"$sws" world generate worlds/tiny.yaml --out "$tmp/x" --world-seed minus-one >"$tmp/stdout" 2>"$tmp/stderr"
if [ $? -eq 0 ]; then echo "FAIL bad seed accepted"; failures=$((failures + 1)); fi

echo "$failures failures"
[ "$failures" -eq 0 ]
