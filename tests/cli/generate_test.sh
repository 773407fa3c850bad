#!/usr/bin/env bash
# `sws world generate` writes the six documented files, byte-identical for the same seed and
# different for another, with world.json carrying its documented keys.
set -eu
sws="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sws" world generate worlds/tiny.yaml --out "$tmp/a" --world-seed 3 >/dev/null
"$sws" world generate worlds/tiny.yaml --out "$tmp/b" --world-seed 3 >/dev/null
"$sws" world generate worlds/tiny.yaml --out "$tmp/c" --world-seed 4 >/dev/null
for f in world.xml landmarks.geojson route.geojson distractors.geojson anchors.yaml world.json; do
  test -s "$tmp/a/$f" || { echo "FAIL: $f missing"; exit 1; }
  cmp -s "$tmp/a/$f" "$tmp/b/$f" || { echo "FAIL: $f differs for the same seed"; exit 1; }
done
cmp -s "$tmp/a/landmarks.geojson" "$tmp/c/landmarks.geojson" && { echo "FAIL: seed 4 gave the same landmarks"; exit 1; }
test -z "$(ls -A "$tmp/a" | grep -v -E '^(world.xml|landmarks.geojson|route.geojson|distractors.geojson|anchors.yaml|world.json)$')" || { echo "FAIL: extra files"; ls -A "$tmp/a"; exit 1; }
for key in seed loop_length_m landmark_count landmark_count_by_type max_grade crossing_count destination_count geom_count distractor_count_by_type; do
  grep -q "\"$key\"" "$tmp/a/world.json" || { echo "FAIL: world.json lacks $key"; exit 1; }
done
grep -q '"seed": 3' "$tmp/a/world.json" || { echo "FAIL: seed not recorded"; exit 1; }
echo "ok"
