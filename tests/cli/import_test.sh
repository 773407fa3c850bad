#!/usr/bin/env bash
# sws import car-park / victoria-park on the real sets in ../shared/datasets: logs with the
# documented streams and metadata, the JSON summary as the last line, clear errors and no output
# for a missing folder. Skips (exit 77) when the datasets are not on this machine.
set -u
sws="$1"
datasets="$2"
if [ ! -d "$datasets/acfr_car_park" ] || [ ! -d "$datasets/victoria_park" ]; then
  echo "SKIP: datasets not found at $datasets (acfr_car_park, victoria_park); see docs/datasets.md"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

"$sws" import car-park --help | grep -q -- "--out" || fail "car-park --help"
"$sws" import victoria-park --help | grep -q -- "--out" || fail "victoria-park --help"

"$sws" import car-park "$datasets/acfr_car_park" --out "$tmp/cp.swslog" >"$tmp/cp.txt" || fail "import car-park"
last=$(tail -n 1 "$tmp/cp.txt")
echo "$last" | grep -q '"streams":{"gps":626,"lidar":586,"odometry":5001}' || fail "car-park JSON: $last"
echo "$last" | grep -q '"duration_s":125.1' || fail "car-park duration: $last"
"$sws" log info "$tmp/cp.swslog" >"$tmp/cp_info.txt" || fail "log info car-park"
for stream in odometry lidar gps; do grep -q "^  $stream " "$tmp/cp_info.txt" || fail "car-park log lists no $stream"; done
grep -q "SpeedSteering" "$tmp/cp_info.txt" || fail "car-park odometry is not SpeedSteering"
"$sws" log info --json "$tmp/cp.swslog" >"$tmp/cp_info.json" || fail "log info --json car-park"
for key in surveyed_poles map_origin vehicle dataset created_by; do
  grep -q "\"$key\"" "$tmp/cp_info.json" || fail "car-park metadata lacks $key"
done

"$sws" import victoria-park "$datasets/victoria_park" --out "$tmp/vp.swslog" >"$tmp/vp.txt" || fail "import victoria-park"
last=$(tail -n 1 "$tmp/vp.txt")
echo "$last" | grep -q '"streams":{"gps":4466,"odometry":61945,"trees":7230}' || fail "victoria-park JSON: $last"
"$sws" log info "$tmp/vp.swslog" >"$tmp/vp_info.txt" || fail "log info victoria-park"
grep -q "PoleDetections" "$tmp/vp_info.txt" || fail "victoria-park trees are not PoleDetections"
for stream in odometry gps trees; do grep -q "^  $stream " "$tmp/vp_info.txt" || fail "victoria-park log lists no $stream"; done

# Bad input: message naming what is missing, exit code 2, no output.
"$sws" import car-park "$tmp/nope" --out "$tmp/x.swslog" 2>"$tmp/err" >/dev/null
rc=$?
[ "$rc" -eq 2 ] || fail "missing folder: exit code $rc"
grep -q "nope: no such folder" "$tmp/err" || fail "missing folder message: $(cat "$tmp/err")"
"$sws" import victoria-park "$datasets/acfr_car_park" --out "$tmp/x.swslog" 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] || fail "wrong folder: exit code"
grep -q "missing tree_detections/measurements.dat" "$tmp/err" || fail "wrong folder message: $(cat "$tmp/err")"
ls "$tmp"/x.swslog* >/dev/null 2>&1 && fail "a failed import left a log behind"

echo "$failures failures"
[ "$failures" -eq 0 ]
