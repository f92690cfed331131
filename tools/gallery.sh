#!/usr/bin/env bash
# Renders the README's pictures and the gallery at the `high` preset (docs/images/): the default sunset, a sunset
# sequence strip, the omega, the green flash, the storm and twilight. Needs a build (tools/sunset.sh makes one).
set -euo pipefail
cd "$(dirname "$0")/.."
morgana=./build/bin/morgana
out=docs/images
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$morgana" render --quality high --scene default --out "$out/sunset_default.png"
# The sequence: the default scene's sun from 1 degree above the true horizon to 0.6 below it.
for elevation in 1.0 0.4 -0.1 -0.6; do
  sed "s/\"elevation_deg\": -0.45/\"elevation_deg\": $elevation/" > "$work/sun_$elevation.json" <<'JSON'
{"name": "sequence", "sun": {"elevation_deg": -0.45, "azimuth_deg": 270},
 "ocean": {"wind_speed_mps": 7, "wind_direction_deg": 250, "fetch_km": 50},
 "camera": {"height_m": 10, "yaw_deg": 270, "pitch_deg": 2, "fov_deg": 20}, "tonemap": {"ev": 1.0}}
JSON
  "$morgana" render --quality high --scene "$work/sun_$elevation.json" --width 320 --height 180 \
    --out "$work/sun_$elevation.png"
done
oiiotool "$work"/sun_1.0.png "$work"/sun_0.4.png "$work"/sun_-0.1.png "$work"/sun_-0.6.png --mosaic 4x1 \
  -o "$out/gallery_sunset_sequence.png"
for scene in omega green-flash storm twilight; do
  "$morgana" render --quality high --scene "$scene" --width 640 --height 360 --out "$out/gallery_$scene.png"
done
echo "wrote the pictures into $out"
