#!/usr/bin/env bash
# Mapping quality benchmark (issues 4 and 14): the trike's lap through the mapping pipeline in
# many worlds (`sws run scenarios/mapping_quality.yaml`: record the lap, `sws map build` with the
# world's anchors, its self-check, and the map v2 scored on the poles the lap passed). The
# tuning worlds are lehigh_loop world seeds 1-10, the validation worlds 1001-1010 (never tuned
# on); second_block and city are reported over the validation seeds. Prints each set's map table
# (table.md: recall, precision, false positives, mean and max error, self-check, per world) and
# leaves everything under OUT (default out/bench/mapping). About 1.5 min a world on 2 cores.
#   bash bench/mapping_quality.sh [OUT]      (SETS="tuning validation second_block city" to narrow)
set -uo pipefail
sws=${SWS:-build/bin/sws}
out=${1:-out/bench/mapping}
sets=(${SETS:-tuning validation second_block city})
mkdir -p "$out"
for set in "${sets[@]}"; do
  case "$set" in
    tuning) args=(--world-seeds 1-10) ;;
    validation) args=(--world-seeds 1001-1010) ;;
    second_block|city) args=(--world "$set" --world-seeds 1001-1010) ;;
    *) echo "mapping_quality: unknown set '$set' (tuning, validation, second_block, city)" >&2; exit 2 ;;
  esac
  echo "== $set: sws run scenarios/mapping_quality.yaml ${args[*]}"
  if "$sws" run scenarios/mapping_quality.yaml "${args[@]}" --out "$out/$set" >"$out/$set.log" 2>&1; then
    sed -n '1,/^$/p;/^| world seed/,/^$/p' "$out/$set/table.md" | head -n 16
  else
    echo "failed: $(tail -n 1 "$out/$set.log")"
  fi
done
