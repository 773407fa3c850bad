#!/usr/bin/env bash
# Range-bearing benchmark (issue 14, docs/range-bearing.md): synthetic indoor arena runs (`sws sim
# range-bearing`: 15 landmarks 1-3 m apart, odometry 10-40 % off in turn rate, turns in place,
# camera blackouts, other robots' ids), each imported as a user would (no description), localized
# with the defaults, calibrated on its first CALIBRATE_S seconds (`sws calibrate --to`) and
# localized on the whole run with that fit: by the particle filter, and by the textbook EKF with
# known ids (the baseline). Target: the fitted particle filter's RMSE within 10 % of the EKF's on
# every run. Tuning datasets 1-3 and validation datasets 101-104 (never tuned on), robots 1-5 each.
# Prints a table (markdown) and writes OUT/results.jsonl; about 10 s a run on a 2-core machine.
#   bash bench/range_bearing.sh [OUT]      (DATASETS="1 2 3" ROBOTS="1 2" DURATION=900 to narrow)
set -uo pipefail
sws=${SWS:-build/bin/sws}
out=${1:-out/bench/range_bearing}
datasets=(${DATASETS:-1 2 3 101 102 103 104})
robots=(${ROBOTS:-1 2 3 4 5})
duration=${DURATION:-900}
calibrate_s=${CALIBRATE_S:-300}
mkdir -p "$out"
: >"$out/results.jsonl"
value() { sed -n "s/.*\"$2\": *\([-0-9.eE]*\).*/\1/p" "$1" | head -n 1; }
echo "| set | dataset | robot | turn-rate scale | dead reckoning | PF defaults | PF fitted | EKF fitted (known ids) | PF / EKF |"
echo "|---|---|---|---|---|---|---|---|---|"
for d in "${datasets[@]}"; do
  set_name=$([ "$d" -gt 100 ] && echo validation || echo tuning)
  for r in "${robots[@]}"; do
    run="$out/d${d}_r${r}"
    mkdir -p "$run"
    "$sws" sim range-bearing --seed "$d" --robot "$r" --duration "$duration" --out "$run/files" >"$run/sim.txt" || { echo "sim failed: $run"; continue; }
    "$sws" import range-bearing --odometry "$run/files/odometry.txt" --observations "$run/files/observations.txt" \
      --landmarks "$run/files/landmarks.txt" --groundtruth "$run/files/groundtruth.txt" --out "$run/run.swslog" >/dev/null || { echo "import failed: $run"; continue; }
    "$sws" calibrate "$run/run.swslog" --to "$calibrate_s" --out "$run/fitted.yaml" >"$run/calibrate.txt" || { echo "calibrate failed: $run"; continue; }
    "$sws" localize "$run/run.swslog" --out "$run/pf_defaults" >/dev/null 2>&1
    "$sws" localize "$run/run.swslog" --sensor "$run/fitted.yaml" --out "$run/pf_fitted" >/dev/null 2>&1
    "$sws" localize "$run/run.swslog" --sensor "$run/fitted.yaml" --estimator ekf --out "$run/ekf_fitted" >/dev/null 2>&1
    # Dead reckoning: the defaults' odometry, no sighting used (a sensor that sees nothing).
    printf 'sensor: {max_range_m: 0.01}\n' >"$run/blind.yaml"
    "$sws" localize "$run/run.swslog" --sensor "$run/blind.yaml" --out "$run/dead_reckoning" >/dev/null 2>&1
    w_scale=$(sed -n 's/.*turn-rate scale \([0-9.]*\).*/\1/p' "$run/sim.txt")
    dr=$(value "$run/dead_reckoning/metrics.json" rmse_m)
    pd=$(value "$run/pf_defaults/metrics.json" rmse_m)
    pf=$(value "$run/pf_fitted/metrics.json" rmse_m)
    ekf=$(value "$run/ekf_fitted/metrics.json" rmse_m)
    ratio=$(awk -v a="$pf" -v b="$ekf" 'BEGIN { if (b > 0) printf "%.3f", a / b; else print "-" }')
    printf '| %s | %s | %s | %s | %.3f | %.3f | %.3f | %.3f | %s |\n' "$set_name" "$d" "$r" "$w_scale" "$dr" "$pd" "$pf" "$ekf" "$ratio"
    echo "{\"set\":\"$set_name\",\"dataset\":$d,\"robot\":$r,\"turn_rate_scale\":$w_scale,\"dead_reckoning_rmse_m\":$dr,\"pf_defaults_rmse_m\":$pd,\"pf_fitted_rmse_m\":$pf,\"ekf_fitted_rmse_m\":$ekf,\"pf_over_ekf\":$ratio}" >>"$out/results.jsonl"
  done
done
