#!/usr/bin/env bash
# Anchor study (issue 4): how M_v1 and M_v2 change with the number of anchors. For each world
# folder written by bench/mapping_quality.sh (OUT/world_seed_N/ with trike.swslog and world/; OUT
# defaults to its tuning set), builds the map with 0, 2, 4 and all anchors (--anchor-count: spread
# over the map by farthest-point sampling) and prints one JSON line per world, count and map version.
#   bash bench/anchor_study.sh [OUT] [WORLD...]     (default: every world_seed_N in OUT)
set -uo pipefail
sws=${SWS:-build/bin/sws}
out=${1:-out/bench/mapping/tuning}
shift || true
runs=("$@")
[ ${#runs[@]} -gt 0 ] || runs=($(cd "$out" && ls -d world_seed_* 2>/dev/null))
[ ${#runs[@]} -gt 0 ] || { echo "anchor_study: no runs in $out (run bench/mapping_quality.sh first)" >&2; exit 2; }
for run in "${runs[@]}"; do
  d="$out/$run"
  total=$(grep -c "^  - name:" "$d/world/anchors.yaml")
  for n in 0 2 4 all; do
    count=$n; [ "$n" = all ] && count=$total
    map="$d/anchors_$n"
    if ! "$sws" map build "$d/trike.swslog" --out "$map" --anchors "$d/world/anchors.yaml" --anchor-count "$count" >"$map.txt" 2>&1; then
      echo "{\"run\":\"$run\",\"anchors\":$count,\"error\":\"$(tail -n 1 "$map.txt")\"}"
      continue
    fi
    for v in v1 v2; do
      echo "{\"run\":\"$run\",\"anchors\":$count,\"map\":\"$v\",\"eval\":$("$sws" map eval "$map" --truth "$d/world" --map $v | tail -n 1)}"
    done
  done
done
