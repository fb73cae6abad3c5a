#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Whole-process cost of small `specula` commands beside POV-Ray's on the same suite scene: per
# command the median, min and max wall time of RUNS runs, the median CPU time (user + system,
# perf stat's task-clock, which a loaded machine disturbs less than wall time), and how many
# shared objects the process maps. A measurement, not a test: nothing here passes or fails.
#   bench/startup_time.sh [BUILD_DIR] [CASE] [RUNS]      (defaults: build phong_ns 15)
# State the machine's load (printed first) beside any figure quoted from it.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
case_name=${2:-phong_ns}
runs=${3:-15}
exe=$build/bin/specula
scene=$src/validation/suite/$case_name/scene.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
have_perf=0
perf stat -x, -e task-clock -o "$work/perf" -- true >/dev/null 2>&1 && have_perf=1

run_quiet() { "$@" >/dev/null 2>&1 || { echo "failed: $*" >&2; exit 1; }; }

# The median (and min, max) of the numbers on stdin.
stats() { sort -n | awk '{v[NR] = $1} END {printf "%.1f %.1f %.1f", v[int((NR + 1) / 2)], v[1], v[NR]}'; }

# Wall milliseconds of one run.
wall_ms() {
    local t0 t1
    t0=$(date +%s%N)
    run_quiet "$@"
    t1=$(date +%s%N)
    echo "$(((t1 - t0) / 1000))" | awk '{printf "%.3f\n", $1 / 1000}'
}

# CPU milliseconds (task-clock) of one run.
cpu_ms() {
    perf stat -x, -e task-clock -o "$work/perf" -- "$@" >/dev/null 2>&1 ||
        { echo "failed: $*" >&2; exit 1; }
    awk -F, '/task-clock/ {print $1}' "$work/perf"
}

# Shared objects the dynamic loader maps, the main program's dependencies and dlopen'ed ones.
objects() {
    LD_DEBUG=files LD_DEBUG_OUTPUT=$work/ld "$@" >/dev/null 2>&1 || true
    cat "$work"/ld.* | grep -c 'generating link map' || true
    rm -f "$work"/ld.*
}

row() {
    local label=$1
    shift
    run_quiet "$@"  # warm the page cache
    local wall cpu="-"
    wall=$(for ((i = 0; i < runs; ++i)); do wall_ms "$@"; done | stats)
    if ((have_perf)); then
        cpu=$(for ((i = 0; i < runs; ++i)); do cpu_ms "$@"; done | stats | cut -d' ' -f1)
    fi
    read -r med min max <<<"$wall"
    printf '%-36s %9s %8s %8s %9s %8s\n' "$label" "$med" "$min" "$max" "$cpu" "$(objects "$@")"
}

echo "$case_name, $runs runs each, $(nproc) cores, load average:$(uptime | sed 's/.*load average://')"
printf '%-36s %9s %8s %8s %9s %8s\n' command "wall ms" min max "CPU ms" objects
row "specula plugins" "$exe" plugins
row "specula export" "$exe" export "$scene" -o "$work/s.pov"
row "specula render -o .exr --threads 2" "$exe" render "$scene" -o "$work/n.exr" --threads 2
row "specula render -o .png --threads 2" "$exe" render "$scene" -o "$work/n.png" --threads 2
if command -v povray >/dev/null; then
    run_quiet "$exe" export "$scene" -o "$work/s.pov"
    w=$(grep -o '"width": *[0-9]*' "$scene" | grep -o '[0-9]*$')
    h=$(grep -o '"height": *[0-9]*' "$scene" | grep -o '[0-9]*$')
    # As validation/povray_runner.cpp runs it: +FE +W +H -D in the scene's folder, which is
    # also HOME, holding the povray.conf that confines it there; here with 2 threads.
    mkdir -p "$work/.povray/3.7"
    printf '[File I/O Security]\nrestricted\n[Shellout Security]\nforbidden\n[Permitted Paths]\nread* = /usr/share/povray-3.7\nread+write* = %s\n' \
        "$work" >"$work/.povray/3.7/povray.conf"
    cd "$work"
    row "povray +FE +W$w +H$h -D +WT2" env HOME="$work" LANG=C \
        povray +Is.pov +Op.exr +FE +W"$w" +H"$h" -D +WT2
fi
