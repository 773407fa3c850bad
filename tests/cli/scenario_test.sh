#!/usr/bin/env bash
# sws run on a small scenario (the tiny world in two world seeds, its ground-truth map, a short
# drive, two landmark fractions and two seeds): each world run with its own poles, the documented
# files, the per-world and pooled tables, the box plot, the same scenario and seeds giving
# identical metrics, and bad scenario files (an unknown key, an unknown world, a fraction outside
# [0, 1], an unknown direction, a seed listed twice, a missing file) giving exit code 2, a message
# naming the file and key, and no output.
set -u
sws="$1"
source "$(dirname "$0")/common.sh"

cat >"$tmp/small.yaml" <<'YAML'
name: small
world: {spec: tiny, seeds: [1, 2]}
map: {source: ground_truth}
drive: {route: "1:2", seed: 3}
localization: {landmark_fractions: [1.0, 0.5], seeds: [1, 2]}
YAML
"$sws" run "$tmp/small.yaml" --out "$tmp/run1" >"$tmp/run1.txt" 2>&1 || fail "run: $(cat "$tmp/run1.txt")"
for w in 1 2; do
  for f in world/landmarks.geojson drives/drive_1_forward.swslog drives/drive_1_forward.png \
           runs/drive_1_forward_f100_s1/trajectory.tum runs/drive_1_forward_f050_s2/health.csv; do
    test -s "$tmp/run1/world_seed_$w/$f" || fail "no world_seed_$w/$f"
  done
  grep -q '"seed": *'$w'' "$tmp/run1/world_seed_$w/world/landmarks.geojson" || fail "world_seed_$w is not world seed $w"
  grep -q "^| $w | 100 % | 2 |" "$tmp/run1/table.md" || fail "table lacks world $w's 100 % row: $(cat "$tmp/run1/table.md")"
  grep -q "^| $w | 50 % | 2 |" "$tmp/run1/table.md" || fail "table lacks world $w's 50 % row"
done
cmp -s "$tmp/run1/world_seed_1/world/landmarks.geojson" "$tmp/run1/world_seed_2/world/landmarks.geojson" &&
  fail "world seeds 1 and 2 gave the same poles"
for f in metrics.json table.md one_d_error_boxplot.png; do test -s "$tmp/run1/$f" || fail "no $f"; done
for png in one_d_error_boxplot.png world_seed_1/drives/drive_1_forward.png; do
  head -c 8 "$tmp/run1/$png" | od -An -c | grep -q "P   N   G" || fail "$png is not a PNG"
done
grep -q "tiny, 2 world seeds (1-2)" "$tmp/run1/table.md" || fail "the table does not say which worlds it is over"
grep -q "^| 100 % | 4 |" "$tmp/run1/table.md" || fail "table lacks the pooled 100 % row: $(cat "$tmp/run1/table.md")"
grep -q "^| 50 % | 4 |" "$tmp/run1/table.md" || fail "table lacks the pooled 50 % row"
grep -q "^| 100 % | 4 |" "$tmp/run1.txt" || fail "the table is not printed"
for key in world_seeds by_world_fraction by_fraction median_1d_error_m p95_1d_error_m max_1d_error_m localization_failures \
           runs_without_failure world_seed drive_seed; do
  grep -q "\"$key\"" "$tmp/run1/metrics.json" || fail "metrics.json lacks $key"
done
# Each run names both seeds: 8 runs, 4 in each world.
[ "$(grep -c '"world_seed": 1,' "$tmp/run1/metrics.json")" -ge 4 ] || fail "metrics.json: fewer than 4 runs in world seed 1"
[ "$(grep -c '"world_seed": 2,' "$tmp/run1/metrics.json")" -ge 4 ] || fail "metrics.json: fewer than 4 runs in world seed 2"
# --world-seeds replaces the file's.
"$sws" run "$tmp/small.yaml" --out "$tmp/run3" --world-seeds 3 >/dev/null 2>&1 || fail "run with --world-seeds 3"
test -d "$tmp/run3/world_seed_3" -a ! -e "$tmp/run3/world_seed_1" || fail "--world-seeds 3 did not run world seed 3 alone: $(ls "$tmp/run3")"
expect_error "bad --world-seeds" "$tmp/bad_out" "--world-seeds: the range '5-2' runs backwards" run "$tmp/small.yaml" --out "$tmp/bad_out" --world-seeds 5-2
"$sws" run "$tmp/small.yaml" --out "$tmp/run2" --jobs 1 >/dev/null 2>&1 || fail "run again"
# Identical but for the times measured (two jobs at a time, then one).
timing='"(wall_s|update_ms_mean|update_ms_p99)"'
cmp -s <(grep -vE "$timing" "$tmp/run1/metrics.json") <(grep -vE "$timing" "$tmp/run2/metrics.json") ||
  fail "same scenario and seeds, different metrics"

# A run of a mapped world is the run `sws localize` gives on its drive and map folder, to the
# last digit, its dropout subset too.
cat >"$tmp/mapped.yaml" <<'YAML'
name: mapped
world: {spec: tiny, seeds: [1]}
map: {source: pipeline, trike_seed: 1}
drive: {route: "1:2", seed: 3}
localization: {landmark_fractions: [0.5], seeds: [2]}
YAML
"$sws" run "$tmp/mapped.yaml" --out "$tmp/mapped" >"$tmp/mapped.txt" 2>&1 || fail "mapped run: $(cat "$tmp/mapped.txt")"
"$sws" localize "$tmp/mapped/world_seed_1/drives/drive_1_forward.swslog" --map "$tmp/mapped/world_seed_1/map" \
  --landmark-fraction 0.5 --seed 2 --out "$tmp/mapped_again" >"$tmp/mapped_again.txt" 2>&1 || fail "localize: $(cat "$tmp/mapped_again.txt")"
for f in trajectory.tum health.csv landmarks_used.csv; do
  cmp -s "$tmp/mapped/world_seed_1/runs/drive_1_forward_f050_s2/$f" "$tmp/mapped_again/$f" ||
    fail "sws run and sws localize on its map differ in $f"
done
[ "$(tail -n +2 "$tmp/mapped_again/landmarks_used.csv" | wc -l)" -gt 0 ] || fail "landmarks_used.csv lists no landmark"

# The chair drives a world changed since the map was made: two trees cut, one planted, the meter
# unbagged; the changed world's poles are written beside the mapped one's.
cat >"$tmp/changed.yaml" <<'YAML'
name: changed
world: {spec: tiny}
map: {source: ground_truth}
drive: {route: "1:2", seed: 3, world_changes: {removed_trees: 2, planted_trees: 1, bagged_meters: 0}}
YAML
"$sws" run "$tmp/changed.yaml" --out "$tmp/changed" >"$tmp/changed.txt" 2>&1 || fail "changed world: $(cat "$tmp/changed.txt")"
count() { grep -o '"type": *"Feature"' "$1" | wc -l; }
w1="$tmp/changed/world_seed_1"
mapped=$(count "$w1/world/landmarks.geojson") driven=$(count "$w1/world_driven/landmarks.geojson")
[ "$driven" -eq $((mapped - 1)) ] || fail "changed world: $driven poles driven, expected $mapped - 2 + 1"
grep -q '"bagged": *true' "$w1/world/landmarks.geojson" || fail "the mapped world should have its bagged meter"
grep -q '"bagged": *true' "$w1/world_driven/landmarks.geojson" && fail "the driven world's meter should be unbagged"

# A world that fails does not cost the batch the others: tiny world seed 2 has 18 trees, too few
# to cut 19 (seed 1 has 20). World 1's results are written, world 2 is named as failed in the
# table, metrics.json and on stderr, and the exit status is 1.
cat >"$tmp/one_fails.yaml" <<'YAML'
name: one_fails
world: {spec: tiny, seeds: [1, 2]}
map: {source: ground_truth}
drive: {route: "1:2", seed: 3, world_changes: {removed_trees: 19}}
localization: {landmark_fractions: [1.0], seeds: [1]}
YAML
"$sws" run "$tmp/one_fails.yaml" --out "$tmp/one_fails" >"$tmp/one_fails.txt" 2>&1
status=$?
[ "$status" -eq 1 ] || fail "one world failing: exit status $status, expected 1: $(cat "$tmp/one_fails.txt")"
grep -q "error: world seed 2 failed: .*removed_trees" "$tmp/one_fails.txt" || fail "stderr does not name the failed world: $(cat "$tmp/one_fails.txt")"
grep -q "1 of 2 worlds failed" "$tmp/one_fails.txt" || fail "stderr does not count the failed worlds"
grep -q "^| 2 | FAILED: .*removed_trees" "$tmp/one_fails/table.md" || fail "table.md does not name world 2 as failed: $(cat "$tmp/one_fails/table.md")"
grep -q "^| 1 | 100 % | 1 |" "$tmp/one_fails/table.md" || fail "table.md lacks world 1's row"
grep -q '"error": ".*removed_trees' "$tmp/one_fails/metrics.json" || fail "metrics.json does not give world 2's error"
test -s "$tmp/one_fails/world_seed_1/runs/drive_1_forward_f100_s1/trajectory.tum" || fail "world 1's run was not written"

bad() {  # name, pattern, yaml
  printf '%s\n' "$3" >"$tmp/bad.yaml"
  expect_error "$1" "$tmp/bad_out" "$2" run "$tmp/bad.yaml" --out "$tmp/bad_out"
}
bad "unknown key" "bad.yaml:3:.*unknown key 'localization.fractions'" $'name: b\nworld: {spec: tiny}\nlocalization: {fractions: [0.5]}'
bad "unknown world" "world.spec: 'atlantis' is neither a shipped world" $'name: b\nworld: {spec: atlantis}'
bad "world not a mapping" "bad.yaml:2:.*world: expected a mapping" $'name: b\nworld: tiny'
bad "world seed twice" "world.seeds: world seed 4 is listed twice" $'name: b\nworld: {spec: tiny, seeds: [4, 5, 4]}'
bad "fraction above 1" "bad.yaml:3:.*landmark_fractions\\[1\\].*out of range" $'name: b\nworld: {spec: tiny}\nlocalization: {landmark_fractions: [0.5, 1.5]}'
bad "unknown direction" "directions\\[0\\].*sideways" $'name: b\nworld: {spec: tiny}\ndrive: {directions: [sideways]}'
bad "too many trees cut" "bad.yaml: drive.world_changes: removed_trees + swapped_trees: 999" $'name: b\nworld: {spec: tiny}\nmap: {source: ground_truth}\ndrive: {world_changes: {removed_trees: 999}}'
bad "missing name" "missing required key 'name'" $'world: {spec: tiny}'
expect_error "missing file" "$tmp/bad_out" "no_such.yaml" run "$tmp/no_such.yaml" --out "$tmp/bad_out"

[ "$failures" -eq 0 ] && echo "scenario: all checks passed"
exit $((failures > 0))
