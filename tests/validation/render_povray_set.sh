#!/usr/bin/env bash
# Renders the POV-Ray validation set into OUTDIR/sphere and OUTDIR/apriltag: scenes and ground truth
# from make_povray_set, povray on every frame (JOBS in parallel), then 8-bit grey PNGs. Prints the
# wall-clock render time.
# usage: render_povray_set.sh MAKE_POVRAY_SET OUTDIR [JOBS]
set -euo pipefail
gen=$(realpath "$1")
out=$2
jobs=${3:-2}
povray=${POVRAY:-povray}
rm -f "$out"/sphere/frame_* "$out"/apriltag/frame_*
"$gen" scenes "$out"
opts=$("$gen" options)
start=$(date +%s)
for dir in "$out"/sphere "$out"/apriltag; do
  ( cd "$dir" &&
    ls frame_*.pov | xargs -P "$jobs" -I{} sh -c \
      "f=\$(basename {} .pov); $povray +I{} +O\$f.16.png $opts +L. >/dev/null 2>\$f.log || { cat \$f.log >&2; exit 1; };
       '$gen' grey8 \$f.16.png \$f.png && rm -f \$f.16.png \$f.log" )
done
echo "render_povray_set: rendered in $(( $(date +%s) - start )) s with $jobs jobs"
