#!/usr/bin/env bash
# sws localize on a short chair drive in the tiny world against the world's own landmarks: the
# documented files (errors.csv against the log's truth) and metrics keys, localized within the stated tolerance, the same seed gives
# the same metrics, and bad input (a fraction outside [0, 1], a map of another world or world seed, a log
# without the chair's streams, a missing map) gives exit code 2, a message naming what is wrong,
# and no output folder.
set -u
sws="$1"
source "$(dirname "$0")/common.sh"

"$sws" world generate worlds/tiny.yaml --out "$tmp/world" >/dev/null || fail "generate"
"$sws" world generate worlds/second_block.yaml --out "$tmp/other" >/dev/null || fail "generate another world"
"$sws" world generate worlds/tiny.yaml --world-seed 2 --out "$tmp/other_seed" >/dev/null || fail "generate another world seed"
"$sws" sim record --world worlds/tiny.yaml --robot wheelchair --route 1:2 --seed 3 --out "$tmp/chair.swslog" >/dev/null || fail "record chair"
"$sws" sim record --world worlds/tiny.yaml --robot trike --route 1:2 --seed 3 --out "$tmp/trike.swslog" >/dev/null || fail "record trike"

"$sws" localize "$tmp/chair.swslog" --map "$tmp/world" --out "$tmp/loc" >"$tmp/loc.txt" 2>&1 || fail "localize: $(cat "$tmp/loc.txt")"
test -s "$tmp/loc/trajectory.tum" || fail "no trajectory.tum"
test -s "$tmp/loc/metrics.json" || fail "no metrics.json"
for key in rmse_m median_1d_error_m p95_1d_error_m max_error_m heading_rmse_rad lost_events localization_failures \
           update_ms_mean update_ms_p99; do
  grep -q "\"$key\"" "$tmp/loc/metrics.json" || fail "metrics.json lacks $key"
done
# On the world's exact landmarks the chair stays within 0.15 m RMS and is never lost.
value() { awk -F': ' -v k="\"$1\"" '$1 ~ k { gsub(/,/, "", $2); print $2; exit }' "$tmp/loc/metrics.json"; }
awk -v r="$(value rmse_m)" 'BEGIN { exit !(r < 0.15) }' || fail "rmse_m $(value rmse_m) >= 0.15 m on the exact map"
[ "$(value localization_failures)" = 0 ] || fail "localization failures: $(value localization_failures)"
[ "$(value lost_events)" = 0 ] || fail "lost events: $(value lost_events)"
"$sws" localize "$tmp/chair.swslog" --map "$tmp/world" --out "$tmp/loc2" >/dev/null 2>&1 || fail "localize again"
cmp -s "$tmp/loc/trajectory.tum" "$tmp/loc2/trajectory.tum" || fail "same seed, different trajectories"
# errors.csv (the log has ground truth): a row per health.csv row, whose largest error is metrics.json's max_error_m.
head -n 1 "$tmp/loc/errors.csv" | grep -q "^t_s,error_m,along_track_m,cross_track_m,heading_error_rad,true_x_m,true_y_m,true_yaw_rad$" ||
  fail "errors.csv header: $(head -n 1 "$tmp/loc/errors.csv")"
[ "$(wc -l <"$tmp/loc/errors.csv")" = "$(wc -l <"$tmp/loc/health.csv")" ] || fail "errors.csv and health.csv differ in rows"
max_csv=$(awk -F, 'NR > 1 && $2 > m { m = $2 } END { print m }' "$tmp/loc/errors.csv")
awk -v a="$max_csv" -v b="$(value max_error_m)" 'BEGIN { d = a - b; exit !(d < 1e-3 && d > -1e-3) }' ||
  fail "errors.csv's largest error $max_csv is not max_error_m $(value max_error_m)"

expect_error "fraction above 1" "$tmp/e1" "landmark-fraction" localize "$tmp/chair.swslog" --map "$tmp/world" --landmark-fraction 1.5 --out "$tmp/e1"
expect_error "map of another world" "$tmp/e2" "another world" localize "$tmp/chair.swslog" --map "$tmp/other" --out "$tmp/e2"
# The same spec in another world seed has the same map origin: the seeds tell them apart.
expect_error "map of another world seed" "$tmp/e2" "is of world tiny (world seed 2), but .*chair.swslog is of world tiny (world seed 1)" \
  localize "$tmp/chair.swslog" --map "$tmp/other_seed" --out "$tmp/e2"
expect_error "trike log" "$tmp/e3" "no stream .servo." localize "$tmp/trike.swslog" --map "$tmp/world" --out "$tmp/e3"
expect_error "missing map" "$tmp/e4" "no_such_map" localize "$tmp/chair.swslog" --map "$tmp/no_such_map" --out "$tmp/e4"

[ "$failures" -eq 0 ] && echo "localize: all checks passed"
exit $((failures > 0))
