#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# The textbook claims about the polygon shading methods, measured: a UV sphere at three
# tessellations under a light with a sharp highlight (Phong ns 200), shaded flat, Gouraud and
# Phong, ray traced and by the scanline rasterizer, against the analytic sphere with the same
# material (ray traced, no shadows fall on it). Prints the mean |difference| over the image
# (oiiotool --diff; the background, two thirds of it, counts as zero error), the brightest
# pixel's green channel (the highlight's peak: 1.011 on the analytic sphere) and the render
# time (mesh and Embree build included). Usage: bench/mesh_claims.sh [build/bin/specula] [out-dir]
set -eu
specula=${1:-build/bin/specula}
out=${2:-out/mesh_claims}
mkdir -p "$out"
scene() {  # $1 = object JSON
  cat <<JSON
{"camera": {"location": [0, 0, 4], "look_at": [0, 0, 0], "angle": 40},
 "lights": [{"type": "point", "position": [3, 4, 5]}],
 "materials": {"m": {"color": [0.8, 0.3, 0.2], "ambient": {"ka": 0.1}, "lambert": {"kd": 0.7},
                     "phong": {"ks": 0.8, "ns": 200}}},
 "objects": [$1],
 "image": {"width": 320, "height": 240}}
JSON
}
scene '{"type": "sphere", "radius": 1, "material": "m"}' > "$out/analytic.json"
"$specula" render "$out/analytic.json" -o "$out/analytic.exr" > /dev/null
peak() { oiiotool "$1" --printstats 2>&1 | sed -n 's/.*Stats Max: [0-9.]* \([0-9.]*\) .*/\1/p'; }
printf '%-12s %-8s %-9s %-12s %-8s %s\n' tessellation method renderer mean_abs_err peak_g time_s
printf '%-12s %-8s %-9s %-12s %-8s %s\n' analytic phong raytrace 0 "$(peak "$out/analytic.exr")" -
for t in "16 8" "64 32" "256 128"; do
  set -- $t
  for method in flat gouraud phong; do
    scene "{\"type\": \"mesh\", \"source\": \"uv_sphere\", \"segments\": $1, \"rings\": $2, \"shading\": \"$method\", \"material\": \"m\"}" > "$out/s$1_$method.json"
    for r in raytrace scanline; do
      img="$out/s$1_${method}_$r.exr"
      time=$("$specula" render "$out/s$1_$method.json" -o "$img" --renderer $r | head -1 | sed 's/.* spp, \([0-9.]*\) s.*/\1/')
      err=$(oiiotool "$img" "$out/analytic.exr" --diff 2>&1 | sed -n 's/.*Mean error = \([0-9.e+-]*\).*/\1/p')
      printf '%-12s %-8s %-9s %-12s %-8s %s\n' "$1x$2" $method $r "$err" "$(peak "$img")" "$time"
    done
  done
done


# Mach bands: along row 100 of a diffuse-only 16x8 sphere, inside the silhouette (x in
# [72, 250)), the change of the luminance's slope from one pixel to the next. Gouraud's slope
# is constant across each face and jumps at every edge the row crosses: the slope
# discontinuities the eye exaggerates into bands. Printed: the jumps above 5e-4 per pixel and
# the largest.
echo
printf '%-10s %-10s %s\n' "16x8 row" kinks max_slope_jump
for m in analytic flat gouraud phong; do
  if [ $m = analytic ]; then
    obj='{"type": "sphere", "radius": 1, "material": "m"}'
  else
    obj="{\"type\": \"mesh\", \"source\": \"uv_sphere\", \"segments\": 16, \"rings\": 8, \"shading\": \"$m\", \"material\": \"m\"}"
  fi
  cat > "$out/mach_$m.json" <<JSON
{"camera": {"location": [0, 0, 4], "look_at": [0, 0, 0], "angle": 40},
 "lights": [{"type": "point", "position": [3, 4, 5]}],
 "materials": {"m": {"color": [0.8, 0.8, 0.8], "ambient": {"ka": 0.1}, "lambert": {"kd": 0.8}}},
 "objects": [$obj], "image": {"width": 320, "height": 240}}
JSON
  "$specula" render "$out/mach_$m.json" -o "$out/mach_$m.exr" > /dev/null
  oiiotool "$out/mach_$m.exr" --crop 320x1+0+100 -o "$out/mach_row_$m.exr"
  oiiotool --dumpdata "$out/mach_row_$m.exr" | awk -v name=$m '
    /Pixel/ { L[n++] = 0.2126 * $(NF-2) + 0.7152 * $(NF-1) + 0.0722 * $NF }
    END {
      c = 0; m = 0
      for (i = 72; i < 250; i++) {
        j = (L[i] - L[i-1]) - (L[i-1] - L[i-2]); if (j < 0) j = -j
        if (j > 0.0005) c++
        if (j > m) m = j
      }
      printf "%-10s %-10d %.5f\n", name, c, m
    }'
done
