#!/usr/bin/env bash
# The trace-time table of the packet hot path: for the nine-sphere scene and three suite scenes
# scaled to 1920x1080, POV-Ray's trace time (its own statistics, +WT threads), the native render's
# time and CPU time, and the visibility-only baselines (the same ray tree, camera, shadow,
# reflected and refracted rays, through Embree alone, camera and shadow rays single or in 8-wide
# packets). A measurement, not a test.
#   bench/trace_time.sh [BUILD_DIR] [THREADS] [REPEATS]
# Prints one line per scene and run; take medians (the machine may be shared: compare the CPU
# columns).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
threads=${2:-2}
repeats=${3:-3}
specula=$build/bin/specula
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scenes=("$here/bench/scenes/nine_spheres.json")
for c in combined_all area_soft_shadows glass_refraction; do
    python3 - "$here/validation/suite/$c/scene.json" "$work/$c.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["image"]["width"], s["image"]["height"] = 1920, 1080
json.dump(s, open(sys.argv[2], "w"))
PY
    scenes+=("$work/$c.json")
done
for s in "${scenes[@]}"; do
    name=$(basename "$s" .json)
    "$specula" export "$s" -o "$work/$name.pov" >/dev/null
    for r in $(seq "$repeats"); do
        line=$("$specula" render "$s" -o "$work/$name.exr" --threads "$threads")
        echo "$name native: ${line#*: }"
        "$specula" render "$s" -o "$work/x.exr" --threads "$threads" --visibility-baseline single
        "$specula" render "$s" -o "$work/x.exr" --threads "$threads" --visibility-baseline packets
        (cd "$work" && povray -D "+I$name.pov" "+O$name.pov.exr" +FE +W1920 +H1080 "+WT$threads" \
            2>&1 | grep -E "Trace Time|Total Scene Processing" | sed "s/^/$name povray: /") || true
    done
done
