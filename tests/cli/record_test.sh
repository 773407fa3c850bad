#!/usr/bin/env bash
# sws sim record / log info / clip: the same seed gives a byte-identical log, another seed
# another log; bad input gives a clear error and no log; a clip of the log plays.
set -u
sws="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

"$sws" sim record --world worlds/tiny.yaml --robot wheelchair --route 1:2 --seed 5 --out "$tmp/a.swslog" >"$tmp/a.txt" || fail "record a"
"$sws" sim record --world worlds/tiny.yaml --robot wheelchair --route 1:2 --seed 5 --out "$tmp/b.swslog" >/dev/null || fail "record b"
"$sws" sim record --world worlds/tiny.yaml --robot wheelchair --route 1:2 --seed 6 --out "$tmp/c.swslog" >/dev/null || fail "record c"
cmp -s "$tmp/a.swslog" "$tmp/b.swslog" || fail "same seed, different logs"
cmp -s "$tmp/a.swslog" "$tmp/c.swslog" && fail "seed 6 gave the same log as seed 5"
tail -n 1 "$tmp/a.txt" | grep -q '"real_time_factor"' || fail "record's last line is not its JSON: $(tail -n 1 "$tmp/a.txt")"
for key in sim_s wall_s real_time_factor distance_m bytes; do
  tail -n 1 "$tmp/a.txt" | grep -q "\"$key\"" || fail "record JSON lacks $key"
done
"$sws" log info "$tmp/a.swslog" >"$tmp/info.txt" || fail "log info"
for stream in lidar_nodding tof_left tof_right wheel_ticks imu gps servo ground_truth cmd_vel; do
  grep -q "^  $stream " "$tmp/info.txt" || fail "log info lists no $stream"
done

expect_error() {  # name, pattern, args...
  local name="$1" pattern="$2"
  shift 2
  "$sws" sim record "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit code $rc, expected 2"
  grep -qE -e "$pattern" "$tmp/err" || { fail "$name: stderr lacks /$pattern/"; cat "$tmp/err"; }
  echo "ok $name: $(head -c 200 "$tmp/err")"
}
expect_error unknown_robot "unknown robot 'hovercraft'" --world worlds/tiny.yaml --robot hovercraft --seed 1 --out "$tmp/x.swslog"
expect_error unknown_destination "unknown destination '42'" --world worlds/tiny.yaml --robot wheelchair --route 1:42 --seed 1 --out "$tmp/x.swslog"
expect_error bad_route "--route: 'around' is neither" --world worlds/tiny.yaml --robot wheelchair --route around --seed 1 --out "$tmp/x.swslog"
expect_error unwritable "cannot|not writable|does not exist" --world worlds/tiny.yaml --robot wheelchair --route 1:2 --seed 1 --out /proc/x.swslog
# Every stretch of the tiny loop closed: destination 1 cannot reach 2.
{ cat worlds/tiny.yaml; printf 'closures:\n  - {between: [1, 2]}\n  - {between: [2, 3]}\n  - {between: [3, 1]}\n'; } >"$tmp/closed.yaml"
expect_error no_route "no open route from destination 1 to 2" --world "$tmp/closed.yaml" --robot wheelchair --route 1:2 --seed 1 --out "$tmp/x.swslog"
ls "$tmp"/x.swslog* >/dev/null 2>&1 && fail "a failed record left a log behind"
# A short clip of the recorded log.
"$sws" clip "$tmp/a.swslog" --out "$tmp/a.mp4" --overlay lidar --duration 2 --width 320 --height 240 >"$tmp/clip.txt" || fail "clip"
frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/a.mp4" 2>/dev/null)
[ "${frames:-0}" -ge 55 ] || fail "clip has ${frames:-no} frames, expected 61"
ls "$tmp"/*.partial* >/dev/null 2>&1 && fail "partial files left behind"

echo "$failures failures"
[ "$failures" -eq 0 ]
