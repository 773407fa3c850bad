#!/usr/bin/env bash
# The main job: set up, build, generate the paper's test area (worlds/lehigh_loop.yaml) and
# render it, then run the landmark-dropout scenario (paper section 6.2, Fig. 16): the mapping
# trike's lap, the landmark map built from it, the wheelchair's loop, and its localization on that
# map with 100, 75, 50 and 25 % of the landmarks, three seeds each; the table and the box plot.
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
$sws run scenarios/localization_dropout.yaml --out "$out/dropout"
cat <<MSG
Paper (section 6): loop ~944 m, 187 poles, ~8.5 % grades, 6 street crossings, 10 destinations;
Fig. 16: "sub-decimeter level 1D accuracy could be expected when even just half the landmarks
are visible" (30 reference landmarks at 50, 75 and 100 %; box plots, no numbers given).
The 1D error is the paper's: beside a reference pole, the localized distance to the map's pole
minus the true distance (docs/localization.md). A failure: the position error above 0.5 m for 3 s.

World files:   $out/lehigh_loop/  (world.xml for MuJoCo, landmarks.geojson and route.geojson for
               QGIS/GDAL, world.json summary: see docs/world-files.md)
Pictures:      $out/lehigh_loop_top.png  (map: poles by type, route, stops, destinations)
               $out/lehigh_loop_street.png  (street view from the loop)
Dropout:       $out/dropout/table.md, metrics.json (every run), one_d_error_boxplot.png (like
               Fig. 16); per world seed, world_seed_1/: map/ (the map built from trike.swslog;
               open in QGIS over world/), drives/ (the chair's loop, SQLite: sws log info),
               runs/*/ (trajectory.tum for evo, health.csv, errors.csv against the truth); docs/scenarios.md.
MSG
