# Mapping quality (paper sections 4 and 6.1): the trike's lap through the mapping pipeline in
# each world, its map v2 scored against the world's poles; no chair drives. The world seeds are
# the tuning set; `--world-seeds 1001-1010` runs the validation set, `--world second_block`
# another spec (bench/mapping_quality.sh does both).
# Run: sws run scenarios/mapping_quality.yaml --out out/mapping
name: mapping_quality
description: the trike's map v2 against the world's poles, per world (section 6.1)
world:
  spec: lehigh_loop
  seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
map:
  source: pipeline
  trike_seed: 1
drive:
  directions: []
