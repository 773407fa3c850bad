#!/usr/bin/env bash
# The main job: set up, build, generate the paper's test area (worlds/lehigh_loop.yaml) and
# render it, record a short wheelchair drive with every sensor on, render a clip of it with its
# lidar hits, record the mapping trike's lap, build the landmark map from it and score it against
# the world's ground truth beside the paper's figures, and say where everything is.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh sws
out=out/main_job
mkdir -p "$out"
sws=build/bin/sws
echo
$sws world generate worlds/lehigh_loop.yaml --out "$out/lehigh_loop"
$sws world render worlds/lehigh_loop.yaml --view top --out "$out/lehigh_loop_top.png"
$sws world render worlds/lehigh_loop.yaml --view street --out "$out/lehigh_loop_street.png"
echo
# Destination 9 (STEPS, Packard Avenue) to 7 (Mudd): about 140 m along Packard Avenue.
$sws sim record --world worlds/lehigh_loop.yaml --robot wheelchair --route 9:7 --seed 1 --out "$out/wheelchair_9_to_7.swslog"
$sws log info "$out/wheelchair_9_to_7.swslog" | tail -n 11
$sws clip "$out/wheelchair_9_to_7.swslog" --out "$out/wheelchair_9_to_7.mp4" --camera chase --overlay lidar --duration 40
echo
# The mapping trike's lap (22 simulated minutes, about 40 s) and the map built from it.
$sws sim record --world worlds/lehigh_loop.yaml --robot trike --seed 1 --out "$out/trike_lap.swslog"
$sws map build "$out/trike_lap.swslog" --out "$out/map" --anchors "$out/lehigh_loop/anchors.yaml"
for v in v1 v2; do
  echo
  echo "map $v:"
  $sws map eval "$out/map" --truth "$out/lehigh_loop" --map $v | head -n 6 | tail -n 5
done
echo
# The chair's drive localized on that map (particle filter on the nodding lidar's poles).
$sws localize "$out/wheelchair_9_to_7.swslog" --map "$out/map" --out "$out/localization" | head -n 4
cat <<MSG

Paper (section 6): loop ~944 m, 187 poles, ~8.5 % grades, 6 street crossings, 10 destinations.
World files:   $out/lehigh_loop/  (world.xml for MuJoCo, landmarks.geojson and route.geojson for
               QGIS/GDAL, world.json summary: see docs/world-files.md)
Pictures:      $out/lehigh_loop_top.png  (map: poles by type, route, stops, destinations)
               $out/lehigh_loop_street.png  (street view from the loop)
Run log:       $out/wheelchair_9_to_7.swslog  (SQLite; docs/log-format.md; sws log info)
Clip:          $out/wheelchair_9_to_7.mp4  (chase camera, lidar hits in red)
Map:           $out/map/  (landmarks_v1.geojson, landmarks.geojson = v2, route.geojson, map.json,
               trajectories; docs/map-files.md). v1: side lidars on GPS + encoder poses pinned by
               the anchors; v2: the whole drive smoothed (odometry, GPS, anchors, side and rear
               lidars); route: the network from the refined trajectory, crossings suggested.
               Open them in QGIS over lehigh_loop/landmarks.geojson and route.geojson.
Localization:  $out/localization/  (trajectory.tum for evo, metrics.json: docs/localization.md):
               the chair's drive on the map v2, scored against its ground truth.
MSG
