#!/usr/bin/env bash
# The main job: set up, build, generate the paper's test area (worlds/lehigh_loop.yaml), render a
# top-down map and a street view of it, and say where everything is.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh sws
out=out/main_job
mkdir -p "$out"
echo
build/bin/sws world generate worlds/lehigh_loop.yaml --out "$out/lehigh_loop"
build/bin/sws world render worlds/lehigh_loop.yaml --view top --out "$out/lehigh_loop_top.png"
build/bin/sws world render worlds/lehigh_loop.yaml --view street --out "$out/lehigh_loop_street.png"
cat <<MSG

Paper (section 6): loop ~944 m, 187 poles, ~8.5 % grades, 6 street crossings, 10 destinations.
World files:   $out/lehigh_loop/  (world.xml for MuJoCo, landmarks.geojson and route.geojson for
               QGIS/GDAL, world.json summary: see docs/world-files.md)
Pictures:      $out/lehigh_loop_top.png  (map: poles by type, route, stops, destinations)
               $out/lehigh_loop_street.png  (street view from the loop)
MSG
