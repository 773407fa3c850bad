#!/usr/bin/env bash
# Mapping quality benchmark (issue 4): for lehigh_loop run seeds 1-5 and second_block, generate
# the world, record the trike lap, build the map with the world's anchors.yaml and score v1 and v2.
# Prints one JSON line per run and map version; writes everything under OUT (default
# out/bench/mapping). Takes about 1.5 min per run on a 2-core machine.
#   bash bench/mapping_quality.sh [OUT] [SEEDS...]
set -uo pipefail
sws=${SWS:-build/bin/sws}
out=${1:-out/bench/mapping}
shift || true
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(1 2 3 4 5)
mkdir -p "$out"
run() {  # world seed
  local world="$1" seed="$2" name="${1}_s${2}"
  # The world is the spec's (its own seed); the run seed drives sensor noise and the rider.
  "$sws" world generate "worlds/$world.yaml" --out "$out/$name/world" >/dev/null
  if ! "$sws" sim record --world "worlds/$world.yaml" --robot trike --seed "$seed" --out "$out/$name/trike.swslog" >"$out/$name/record.txt"; then
    echo "{\"world\":\"$world\",\"seed\":$seed,\"error\":\"recording failed: $(tail -n 1 "$out/$name/record.txt")\"}"
    return
  fi
  "$sws" map build "$out/$name/trike.swslog" --out "$out/$name/map" --anchors "$out/$name/world/anchors.yaml" >"$out/$name/build.txt"
  for v in v1 v2; do
    echo "{\"world\":\"$world\",\"seed\":$seed,\"record\":$(tail -n 1 "$out/$name/record.txt"),\"build\":$(tail -n 1 "$out/$name/build.txt"),\"eval\":$("$sws" map eval "$out/$name/map" --truth "$out/$name/world" --map $v | tail -n 1)}"
  done
}
for s in "${seeds[@]}"; do run lehigh_loop "$s"; done
run second_block 1
