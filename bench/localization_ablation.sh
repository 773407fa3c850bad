#!/usr/bin/env bash
# Localization ablation at half the landmarks (issue 14, docs/results.md): every world of a
# dropout scenario's output (`sws run scenarios/localization_dropout.yaml --world-seeds ... --out
# RUN`: each world_seed_N/ with its map/ and drives/) is localized again by `sws localize` at
# FRACTION with landmark subsets 1-3, once per filter variant, and the failures counted. The
# variants switch the chair filter's changes off one at a time through a --config file:
#   paper      the paper's filter: a1..a4 = 0.05, 0.01, 0.001, 0.1, plain resampling
#   no_align   the defaults without the sighting-window alignment
#   no_mean    the defaults without the mean-preserving noise
#   paper_a1   the defaults with the paper's a1 (0.05)
#   paper_a4   the defaults with the paper's a4 (0.1)
#   defaults   LocalizeConfig's defaults
# (`sws localize` reads the map from landmarks.geojson, rounded to 0.1 mm, so a run can differ
# from the scenario's own, which used the map in memory.) About 20 s a run on a 2-core machine.
#   bash bench/localization_ablation.sh RUN [OUT]   (VARIANTS="paper defaults" FRACTION=0.5 SEEDS="1 2 3")
set -uo pipefail
sws=${SWS:-build/bin/sws}
run=${1:?usage: localization_ablation.sh RUN [OUT], RUN the output folder of a dropout scenario}
out=${2:-out/bench/localization_ablation}
variants=(${VARIANTS:-paper no_align no_mean paper_a1 paper_a4 defaults})
fraction=${FRACTION:-0.5}
seeds=(${SEEDS:-1 2 3})
[ -d "$run" ] || { echo "localization_ablation: $run is not a folder" >&2; exit 2; }
worlds=$(cd "$run" && ls -d world_seed_* 2>/dev/null | sed 's/world_seed_//' | sort -n)
[ -n "$worlds" ] || { echo "localization_ablation: no world_seed_N folders in $run" >&2; exit 2; }
mkdir -p "$out"
config() {
  case "$1" in
    paper) printf 'filter:\n  motion: {a1: 0.05, a3: 0.001, a4: 0.1}\n  resample_kernel_h: 0.0\n  mean_preserving_noise: false\n  align_window_m: 0.0\n' ;;
    no_align) printf 'filter:\n  align_window_m: 0.0\n' ;;
    no_mean) printf 'filter:\n  mean_preserving_noise: false\n' ;;
    paper_a1) printf 'filter:\n  motion: {a1: 0.05}\n' ;;
    paper_a4) printf 'filter:\n  motion: {a4: 0.1}\n' ;;
    defaults) printf '{}\n' ;;
    *) echo "localization_ablation: unknown variant '$1'" >&2; exit 2 ;;
  esac
}
value() { sed -n "s/.*\"$2\": *\([-0-9.eE]*\).*/\1/p" "$1" | head -n 1; }
echo "| variant | runs | failures | runs without failure | worst max error | median 1D error (median of runs) |"
echo "|---|---|---|---|---|---|"
for v in "${variants[@]}"; do
  mkdir -p "$out/$v"
  config "$v" >"$out/$v/config.yaml" || exit 2
  for w in $worlds; do for s in "${seeds[@]}"; do echo "$w $s"; done; done |
    xargs -P 2 -n 2 sh -c 'w=$4 s=$5
      "$0" localize "$1/world_seed_$w/drives/drive_1_forward.swslog" --map "$1/world_seed_$w/map" \
        --landmark-fraction "$2" --seed "$s" --config "$3/config.yaml" --out "$3/w${w}_s$s" >"$3/w${w}_s$s.txt" 2>&1 ||
        echo "localize failed: world $w seed $s (see $3/w${w}_s$s.txt)" >&2' "$sws" "$run" "$fraction" "$out/$v" 2>&1 | sed 's/^/  /' >&2
  # One line per run: failures, max error, median 1D error; then the row.
  for m in "$out/$v"/w*_s*/metrics.json; do
    [ -f "$m" ] && echo "$(value "$m" localization_failures) $(value "$m" max_error_m) $(value "$m" median_1d_error_m)"
  done | sort -k3,3g | awk -v v="$v" '
    { f += $1; clean += ($1 == 0); if ($2 > worst) worst = $2; median[NR] = $3 }
    END {
      m = NR == 0 ? 0 : (NR % 2 ? median[(NR + 1) / 2] : (median[NR / 2] + median[NR / 2 + 1]) / 2)
      printf "| %s | %d | %d | %d of %d | %.2f m | %.4f m |\n", v, NR, f, clean, NR, worst, m
    }'
done
