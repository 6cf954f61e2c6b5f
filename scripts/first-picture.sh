#!/usr/bin/env bash
# Open to first picture (issue 22): whole igstudio processes on a 4M-triangle binary PLY, all
# in one run so that their ratios compare.
#   scripts/first-picture.sh BUILD_DIR [RUNS]
# BUILD_DIR must hold a Release build with -DIGSTUDIO_BUILD_BENCH=ON (bench/ply_peak_memory
# writes the grid, bench/window_startup times the window). Each figure is the median of RUNS
# (default 5) processes. Prints the figures and the issue's three ratios; measures, checks
# nothing.
set -euo pipefail

build=${1:?usage: scripts/first-picture.sh BUILD_DIR [RUNS]}
runs=${2:-5}
igstudio="$build/src/app/igstudio"
grid="${TMPDIR:-/tmp}/igstudio_bench_grid_4m.ply"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
[ -f "$grid" ] || "$build/bench/ply_peak_memory" --make "$grid" >/dev/null

now_ms() { echo $(($(date +%s%N) / 1000000)); }

median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

# The median wall time in ms of RUNS runs of a command.
whole() {
  for _ in $(seq "$runs"); do
    local start
    start=$(now_ms)
    "$@" >/dev/null 2>&1
    echo $(($(now_ms) - start))
  done | median
}

info_load() {
  for _ in $(seq "$runs"); do
    "$igstudio" info "$grid" | sed -n 's/^load: \([0-9.]*\) ms.*/\1/p'
  done | median
}

frame_median() {
  "$igstudio" render --size 1024x768 --model "$grid" --keys "$1" --frames 8 \
    -o "$scratch/frames.png" 2>&1 | sed -n 's/^frames: [0-9]* median \([0-9.]*\) ms.*/\1/p'
}

window_first_frame() {
  for _ in $(seq "$runs"); do
    XDG_RUNTIME_DIR="$scratch" GLIBC_TUNABLES=glibc.malloc.hugetlb=1 \
      xvfb-run -a -s "-screen 0 1280x1024x24" "$build/bench/window_startup" --model "$grid" \
      --keys F4 --frames 1 2>/dev/null | sed -n 's/^first frame painted: \([0-9.]*\) ms.*/\1/p'
  done | median
}

echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ), load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
load=$(info_load)
tetra=$(whole "$igstudio" render --size 1024x768 --keys "1" -o "$scratch/tetra.png")
frame=$(frame_median "6 F4")
f4=$(whole "$igstudio" render --size 1024x768 --model "$grid" --keys "6 F4" -o "$scratch/f4.png")
lines=$(whole "$igstudio" render --size 1024x768 --model "$grid" --keys "6 F4 l" -o "$scratch/l.png")
chess=$(whole "$igstudio" render --size 1024x768 --model "$grid" --keys "6 F2" -o "$scratch/c.png")
echo "igstudio info load: $load ms"
echo "render of the tetrahedron (whole process): $tetra ms"
echo "F4 frame median (render --frames 8): $frame ms"
echo "render 6 F4 (whole process): $f4 ms"
echo "render 6 F4 l (whole process): $lines ms"
echo "render 6 F2 (whole process): $chess ms"
budget=$(awk -v l="$load" -v f="$frame" -v t="$tetra" 'BEGIN { printf "%.0f", l + 1.1 * f + t }')
echo "F4: $f4 ms against load + 1.1 x frame + tetrahedron = $budget ms" \
  "(ratio $(awk -v a="$f4" -v b="$budget" 'BEGIN { printf "%.2f", a / b }'), goal <= 1)"
echo "lines: $(awk -v a="$lines" -v b="$f4" 'BEGIN { printf "%.2f", a / b }') x F4," \
  "chess: $(awk -v a="$chess" -v b="$f4" 'BEGIN { printf "%.2f", a / b }') x F4 (goal <= 1.3)"
if command -v xvfb-run >/dev/null; then
  window=$(window_first_frame)
  echo "window's first frame after main(): $window ms," \
    "$(awk -v a="$window" -v b="$f4" 'BEGIN { printf "%.2f", a / b }') x render (goal <= 1.3)"
fi
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
