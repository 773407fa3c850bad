#!/usr/bin/env bash
# sws map build / map eval on a short trike drive in the tiny world: the documented files and
# JSON keys, the same log gives the same map, and bad input (empty log, a log without the side
# lidars, an anchor naming an unknown landmark, anchors or truth of another world seed, a bad route annotations file or one that does not
# fit the drive, an unwritable output) gives exit code 2, a message naming what is wrong, and no
# map folder; a map whose self-check fails (a misclicked anchor) is written with exit status 3.
set -u
sws="$1"
source "$(dirname "$0")/common.sh"

"$sws" world generate worlds/tiny.yaml --out "$tmp/world" >/dev/null || fail "generate"
"$sws" sim record --world worlds/tiny.yaml --robot trike --route 1:2 --seed 3 --out "$tmp/trike.swslog" >/dev/null || fail "record trike"
"$sws" sim record --world worlds/tiny.yaml --robot wheelchair --route 1:2 --seed 3 --out "$tmp/chair.swslog" >/dev/null || fail "record chair"

"$sws" map build "$tmp/trike.swslog" --out "$tmp/map" --anchors "$tmp/world/anchors.yaml" >"$tmp/build.txt" 2>&1 || fail "build: $(cat "$tmp/build.txt")"
for f in landmarks_v1.geojson landmarks.geojson route.geojson map.json trajectory.tum trajectory_refined.tum; do
  test -s "$tmp/map/$f" || fail "map build wrote no $f"
done
tail -n 1 "$tmp/build.txt" | grep -q '"speed_vs_real_time"' || fail "build's last line is not its JSON"
grep -q '"route": {' "$tmp/map/map.json" || fail "map.json has no route counts"
grep -q '"feature": "edge"' "$tmp/map/route.geojson" || fail "route.geojson has no edges"
"$sws" map build "$tmp/trike.swslog" --out "$tmp/map2" --anchors "$tmp/world/anchors.yaml" >/dev/null 2>&1 || fail "build again"
cmp -s "$tmp/map/landmarks.geojson" "$tmp/map2/landmarks.geojson" || fail "same log, different maps"
cmp -s "$tmp/map/route.geojson" "$tmp/map2/route.geojson" || fail "same log, different routes"

"$sws" map eval "$tmp/map" --truth "$tmp/world" >"$tmp/eval.txt" 2>&1 || fail "eval: $(cat "$tmp/eval.txt")"
for key in truth_count matched recall false_positives precision mean_error_m max_error_m by_type route_matches_truth \
           hausdorff_m crossings_found crossings_missed crossings_extra strongly_connected; do
  tail -n 1 "$tmp/eval.txt" | grep -q "\"$key\"" || fail "eval JSON lacks $key"
done
# The drive covers part of the loop (destinations 1 to 2): its route cannot match the whole truth.
tail -n 1 "$tmp/eval.txt" | grep -q '"route_matches_truth":false' || fail "a partial drive's route matches the truth"
"$sws" map eval "$tmp/map" --truth "$tmp/world" --map v1 | tail -n 1 | grep -q '"map":"v1"' || fail "eval --map v1"
# --along: only the poles the drive passed count, fewer than the world's, and most of them are mapped.
count() { tail -n 1 "$1" | sed -n 's/.*"truth_count":\([0-9]*\).*/\1/p'; }
"$sws" map eval "$tmp/map" --truth "$tmp/world" --along "$tmp/trike.swslog" >"$tmp/along.txt" 2>&1 || fail "eval --along: $(cat "$tmp/along.txt")"
all=$(count "$tmp/eval.txt") along=$(count "$tmp/along.txt")
[ -n "$along" ] && [ "$along" -gt 0 ] && [ "$along" -lt "$all" ] || fail "eval --along counts $along of $all poles"
awk -v r="$(tail -n 1 "$tmp/along.txt" | sed -n 's/.*"recall":\([0-9.]*\).*/\1/p')" 'BEGIN { exit !(r >= 0.8) }' ||
  fail "eval --along: recall below 0.8 of the poles the drive passed: $(sed -n 2p "$tmp/along.txt")"

: >"$tmp/empty.swslog"
expect_error "empty log" "$tmp/m1" "empty.swslog" map build "$tmp/empty.swslog" --out "$tmp/m1"
expect_error "no side lidar" "$tmp/m2" "lidar_left" map build "$tmp/chair.swslog" --out "$tmp/m2"
cat >"$tmp/bad_anchor.yaml" <<'YAML'
anchors:
  - name: "made-up corner"
    x_m: 1.0
    y_m: 2.0
    landmark_id: 99999
YAML
expect_error "unknown anchor id" "$tmp/m3" "made-up corner" map build "$tmp/trike.swslog" --out "$tmp/m3" --anchors "$tmp/bad_anchor.yaml"
printf 'anchors:\n  - name: x\n    sigma_m: 0.3\n' >"$tmp/no_position.yaml"
expect_error "anchor without position" "$tmp/m4" "x_m and y_m" map build "$tmp/trike.swslog" --out "$tmp/m4" --anchors "$tmp/no_position.yaml"
expect_error "negative anchor count" "$tmp/m5" "anchor-count" map build "$tmp/trike.swslog" --out "$tmp/m5" --anchors "$tmp/world/anchors.yaml" --anchor-count -1
printf 'stretches:\n  - name: slow zone\n    points: [{x_m: 0, y_m: 0}]\n    speed_limit_mps: -1\n' >"$tmp/bad_annotations.yaml"
expect_error "negative speed annotation" "$tmp/m5" "bad_annotations.yaml:4:22: stretches\[0\].speed_limit_mps: -1 is out of range" \
  map build "$tmp/trike.swslog" --out "$tmp/m5" --annotations "$tmp/bad_annotations.yaml"
[ ! -e "$tmp/m5" ] || fail "a bad annotations file left a map folder"
expect_error "missing annotations" "$tmp/m6" "no_such_annotations.yaml" \
  map build "$tmp/trike.swslog" --out "$tmp/m6" --annotations "$tmp/no_such_annotations.yaml"
printf 'crossings:\n  - name: far away\n    from: {x_m: 5000, y_m: 0}\n    to: {x_m: 5010, y_m: 0}\n' >"$tmp/far_annotations.yaml"
expect_error "annotation off the drive" "$tmp/m7" "crossings\[0\] 'far away': from" \
  map build "$tmp/trike.swslog" --out "$tmp/m7" --annotations "$tmp/far_annotations.yaml"
expect_error "unwritable output" "" "/proc/sws_map" map build "$tmp/trike.swslog" --out /proc/sws_map
expect_error "eval of a missing map" "" "no_such_map" map eval "$tmp/no_such_map" --truth "$tmp/world"
# The self-check: the good build is trusted; with one anchor clicked 2.5 m off its tree the map
# is still written, but map.json says it is not to be trusted, the warning names the anchor, and
# the exit status is 3.
grep -q '"trusted": true' "$tmp/map/map.json" || fail "the good build is not trusted: $(grep -A12 '"quality"' "$tmp/map/map.json")"
anchor=$(grep -m1 'v2_distance_m' -B5 "$tmp/map/map.json" | sed -n 's/.*"name": "\(.*\)",/\1/p')
awk -v name="$anchor" '
  index($0, "name: \"" name "\"") { moving = 1 }
  moving && /latitude_deg:/ { printf "    latitude_deg: %.9f\n", $2 + 2.5 / 111000.0; moving = 0; next }
  { print }' "$tmp/world/anchors.yaml" >"$tmp/misclicked.yaml"
cmp -s "$tmp/world/anchors.yaml" "$tmp/misclicked.yaml" && fail "no anchor moved ('$anchor')"
"$sws" map build "$tmp/trike.swslog" --out "$tmp/misclicked" --anchors "$tmp/misclicked.yaml" >"$tmp/mis.txt" 2>"$tmp/mis.err"
rc=$?
[ "$rc" -eq 3 ] || fail "a map with a misclicked anchor: exit status $rc, expected 3"
grep -q "warning: anchor '$anchor' is" "$tmp/mis.err" || fail "the warning does not name anchor '$anchor': $(cat "$tmp/mis.err")"
grep -q '"trusted": false' "$tmp/misclicked/map.json" || fail "map.json does not say the map is untrusted"
test -s "$tmp/misclicked/landmarks.geojson" || fail "an untrusted map is not written"

# A world, its anchors and its map belong together: another world seed's are an error.
"$sws" world generate worlds/tiny.yaml --world-seed 2 --out "$tmp/world2" >/dev/null || fail "generate world seed 2"
expect_error "anchors of another world seed" "$tmp/m8" "anchors.yaml is of world tiny (world seed 2), but .*trike.swslog is of world tiny (world seed 1)" \
  map build "$tmp/trike.swslog" --out "$tmp/m8" --anchors "$tmp/world2/anchors.yaml"
expect_error "eval against another world seed" "" "is of world tiny (world seed 1), but .*world2/landmarks.geojson is of world tiny (world seed 2)" \
  map eval "$tmp/map" --truth "$tmp/world2"
grep -q '"world_seed": 1' "$tmp/map/map.json" || fail "map.json does not name its world seed"
mkdir -p "$tmp/not_a_world"
expect_error "eval without truth" "" "landmarks.geojson" map eval "$tmp/map" --truth "$tmp/not_a_world"

[ "$failures" -eq 0 ] && echo "ok"
exit $((failures > 0))
