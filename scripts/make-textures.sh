#!/usr/bin/env bash
# Regenerates the room textures in data/textures/ with ImageMagick (deterministic: fixed seeds).
#   brick.png     256x256 grey, 8 rows of 64x32 px bricks in running bond with dark mortar, a little
#                 Gaussian grain; tiles seamlessly (render.walls.texture, 1 tile = render.walls.tile_m).
#   painting.png  256x192 grey plasma fractal, a stand-in for a picture on the wall (render.painting.texture).
set -euo pipefail
cd "$(dirname "$0")/../data/textures"
draw=""
for r in 0 1 2 3 4 5 6 7; do
  y=$((r * 32))
  draw="$draw line 0,$y 255,$y"
  off=$(((r % 2) * 32))
  for c in 0 1 2 3 4; do
    x=$((c * 64 + off))
    draw="$draw line $x,$y $x,$((y + 31))"
  done
done
convert -size 256x256 xc:gray80 -fill gray45 -stroke gray45 -strokewidth 3 -draw "$draw" \
  \( -seed 7 -size 256x256 xc:gray60 -attenuate 0.6 +noise Gaussian -blur 0x1.2 \) -compose multiply -composite \
  -blur 0x0.6 -colorspace gray -normalize +level 35%,90% -strip -depth 8 -define png:color-type=0 brick.png
convert -seed 3 -size 256x192 plasma:fractal -colorspace gray -blur 0x1.5 -normalize +level 10%,95% \
  -strip -depth 8 -define png:color-type=0 painting.png
