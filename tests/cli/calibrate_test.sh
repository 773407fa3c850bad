#!/usr/bin/env bash
# sws sim range-bearing, sws calibrate and the description's journey: a synthetic arena run
# (300 s: odometry 10-40 % off in turn rate, a 60 degree camera, blackouts, other robots' ids) is
# imported without a description, calibrated from its truth, imported again with the fitted one;
# `sws localize` then takes the log's own description by default and the particle filter is within
# 10 % of the EKF baseline with known ids, and both within 0.1 m RMS; bad inputs exit 2 naming
# what is wrong (a log without ground truth, the EKF on a log without ids, an unknown key in a
# description, a robot the dataset does not have), leaving nothing behind.
set -u
sws="$1"
source "$(dirname "$0")/common.sh"

"$sws" sim range-bearing --seed 7 --robot 2 --duration 300 --out "$tmp/files" >"$tmp/sim.txt" 2>&1 || fail "sim range-bearing: $(cat "$tmp/sim.txt")"
grep -q "of other robots" "$tmp/sim.txt" || fail "sim range-bearing does not report the other robots' sightings"
for f in odometry observations landmarks groundtruth; do test -s "$tmp/files/$f.txt" || fail "no $f.txt"; done
imp() { "$sws" import range-bearing --odometry "$tmp/files/odometry.txt" --observations "$tmp/files/observations.txt" \
          --landmarks "$tmp/files/landmarks.txt" "$@"; }
imp --groundtruth "$tmp/files/groundtruth.txt" --out "$tmp/raw.swslog" >/dev/null 2>&1 || fail "import without a description"
"$sws" calibrate "$tmp/raw.swslog" --out "$tmp/fitted.yaml" >"$tmp/cal.txt" 2>&1 || fail "calibrate: $(cat "$tmp/cal.txt")"
grep -q "turn-rate scale" "$tmp/cal.txt" || fail "calibrate does not report the turn-rate scale"
imp --groundtruth "$tmp/files/groundtruth.txt" --sensor "$tmp/fitted.yaml" --out "$tmp/fitted.swslog" >/dev/null 2>&1 || fail "import with --sensor"
"$sws" localize "$tmp/fitted.swslog" --out "$tmp/pf" >"$tmp/pf.txt" 2>&1 || fail "localize: $(cat "$tmp/pf.txt")"
grep -q "sws calibrate" "$tmp/pf.txt" || fail "localize did not use the log's fitted description: $(head -3 "$tmp/pf.txt")"
"$sws" localize "$tmp/fitted.swslog" --estimator ekf --out "$tmp/ekf" >/dev/null 2>&1 || fail "localize --estimator ekf"
value() { awk -F': ' -v k="\"$2\"" '$1 ~ k { gsub(/,/, "", $2); print $2; exit }' "$1/metrics.json"; }
pf=$(value "$tmp/pf" rmse_m) ekf=$(value "$tmp/ekf" rmse_m)
awk -v p="$pf" -v e="$ekf" 'BEGIN { exit !(p <= 1.10 * e && p < 0.1 && e < 0.1) }' || fail "PF rmse $pf m, EKF $ekf m: not within 10 % and 0.1 m"
grep -q '"association": "ids"' "$tmp/pf/metrics.json" || fail "the ids were not used by default"

imp --out "$tmp/nogt.swslog" >/dev/null 2>&1
expect_error "calibrate without ground truth" "" "no 'ground_truth' stream" calibrate "$tmp/nogt.swslog" --out "$tmp/bad.yaml"
test -e "$tmp/bad.yaml" && fail "calibrate left a description behind"
awk '{ $2 = -1; print }' "$tmp/files/observations.txt" >"$tmp/noids.txt"
"$sws" import range-bearing --odometry "$tmp/files/odometry.txt" --observations "$tmp/noids.txt" --landmarks "$tmp/files/landmarks.txt" \
  --groundtruth "$tmp/files/groundtruth.txt" --out "$tmp/noids.swslog" >/dev/null 2>&1 || fail "import without ids"
expect_error "ekf without ids" "$tmp/bad_loc" "needs the ids the sensor read" localize "$tmp/noids.swslog" --estimator ekf --out "$tmp/bad_loc"
printf 'sensor: {range_sigma: 0.1}\n' >"$tmp/typo.yaml"
expect_error "unknown key" "$tmp/bad_loc" "range_sigma" localize "$tmp/fitted.swslog" --sensor "$tmp/typo.yaml" --out "$tmp/bad_loc"
expect_error "no such robot" "$tmp/bad_files" "not one of the dataset's robots 1..5" sim range-bearing --seed 1 --robot 9 --out "$tmp/bad_files"

[ "$failures" -eq 0 ] && echo "calibrate: all checks passed"
exit $((failures > 0))
