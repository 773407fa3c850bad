#!/usr/bin/env bash
# sws import range-bearing and sws localize on it: a synthetic drive (a 10 m circle at 1 m/s for
# 60 s, 16 poles around it, odometry with a 2 % speed bias, observations with 3 cm and 0.01 rad
# noise) is localized on its own landmarks within the stated tolerance and scored against its
# ground truth; the steering form of the odometry gives the same track; and bad files (a
# malformed row, a time that goes back, a negative range, a duplicate landmark id, a missing file,
# a wheelbase that is not positive) exit 2 naming the file and line, with no log written.
set -u
sws="$1"
source "$(dirname "$0")/common.sh"

awk -v dir="$tmp" 'BEGIN {
  srand(7); pi = atan2(0, -1); n = 16
  for (i = 0; i < n; i++) { lx[i] = 13 * cos(2 * pi * i / n); ly[i] = 10 + 13 * sin(2 * pi * i / n); r[i] = 0.05 + 0.05 * (i % 3)
    printf "%d %.4f %.4f %.3f\n", i, lx[i], ly[i], r[i] > dir "/landmarks.txt" }
  x = 0; y = 0; th = 0; v = 1.0; w = 0.1; dt = 0.05
  for (k = 0; k <= 1200; k++) {
    t = k * dt
    printf "%.3f %.5f %.5f\n", t, v * 1.02, w > dir "/odometry.txt"
    printf "%.3f %.5f %.5f\n", t, v * 1.02, atan2(w * 2.5, v) > dir "/steering.txt"
    printf "%.3f %.5f %.5f %.6f\n", t, x, y, th > dir "/groundtruth.txt"
    if (k % 4 == 0 && k > 0)
      for (i = 0; i < n; i++) {
        dx = lx[i] - x; dy = ly[i] - y; rr = sqrt(dx * dx + dy * dy); b = atan2(dy, dx) - th
        while (b > pi) b -= 2 * pi; while (b < -pi) b += 2 * pi
        if (rr < 8 && b > -pi / 2 && b < pi / 2)
          printf "%.3f %d %.4f %.5f %.3f\n", t, (k % 8 ? i : -1), rr + 0.03 * (rand() + rand() + rand() - 1.5) * 2, b + 0.01 * (rand() + rand() + rand() - 1.5) * 2, r[i] > dir "/observations.txt"
      }
    x += v * dt * cos(th + w * dt / 2); y += v * dt * sin(th + w * dt / 2); th += w * dt
  }
}'
imp() { "$sws" import range-bearing --odometry "$tmp/$1" --observations "$tmp/observations.txt" --landmarks "$tmp/landmarks.txt" \
          --groundtruth "$tmp/groundtruth.txt" "${@:3}" --out "$tmp/$2"; }
imp odometry.txt rb.swslog >"$tmp/imp.txt" 2>&1 || fail "import: $(cat "$tmp/imp.txt")"
imp steering.txt rb_steer.swslog --wheelbase 2.5 >/dev/null 2>&1 || fail "import with --wheelbase"
"$sws" localize "$tmp/rb.swslog" --out "$tmp/loc" >"$tmp/loc.txt" 2>&1 || fail "localize: $(cat "$tmp/loc.txt")"
"$sws" localize "$tmp/rb_steer.swslog" --out "$tmp/loc_steer" >/dev/null 2>&1 || fail "localize the steering form"
value() { awk -F': ' -v k="\"$2\"" '$1 ~ k { gsub(/,/, "", $2); print $2; exit }' "$1/metrics.json"; }
# On the poles the track stays within 0.15 m RMS of the truth despite the 2 % speed bias.
for d in loc loc_steer; do
  awk -v r="$(value "$tmp/$d" rmse_m)" 'BEGIN { exit !(r < 0.15) }' || fail "$d: rmse_m $(value "$tmp/$d" rmse_m) >= 0.15 m"
  [ "$(value "$tmp/$d" localization_failures)" = 0 ] || fail "$d: localization failures"
done
test -s "$tmp/loc/trajectory.tum" || fail "no trajectory.tum"

bad_import() {  # name, pattern, file to corrupt, its new contents
  cp "$tmp/$3" "$tmp/$3.bak"
  printf '%s\n' "$4" >>"$tmp/$3"
  expect_error "$1" "" "$2" import range-bearing --odometry "$tmp/odometry.txt" --observations "$tmp/observations.txt" \
    --landmarks "$tmp/landmarks.txt" --groundtruth "$tmp/groundtruth.txt" --out "$tmp/bad.swslog"
  test -e "$tmp/bad.swslog" && fail "$1: left a log"
  mv "$tmp/$3.bak" "$tmp/$3"
}
bad_import "malformed row" "odometry.txt:1202: column 2: 'fast' is not a number" odometry.txt "61 fast 0.1"
bad_import "time goes back" "odometry.txt:1202" odometry.txt "10 1 0.1"
bad_import "negative range" "range -2 m is not positive" observations.txt "61 3 -2 0.1 0.05"
bad_import "duplicate id" "landmark id 3 appears twice" landmarks.txt "3 1 1 0.1"
bad_import "wrong column count" "landmarks.txt:17: 2 columns" landmarks.txt "16 1"
expect_error "missing file" "" "no_such.txt: no such file" import range-bearing --odometry "$tmp/no_such.txt" \
  --observations "$tmp/observations.txt" --landmarks "$tmp/landmarks.txt" --out "$tmp/bad.swslog"
expect_error "bad wheelbase" "" "wheelbase: -1 m is not a positive length" import range-bearing --odometry "$tmp/steering.txt" \
  --observations "$tmp/observations.txt" --landmarks "$tmp/landmarks.txt" --wheelbase -1 --out "$tmp/bad.swslog"

[ "$failures" -eq 0 ] && echo "range-bearing: all checks passed"
exit $((failures > 0))
