#!/usr/bin/env bash
# Runs every benchmark of bench/ and the whole-process timings, then plots them:
#   scripts/run-benchmarks.sh BUILD_DIR        (what `make bench` runs, after building BUILD_DIR
#                                               with -DIGSTUDIO_BUILD_BENCH=ON)
# Results (Google Benchmark JSON and text) go to BUILD_DIR/bench-results; the plots to
# docs/performance-*.svg (scripts/plot-performance.py). Takes a few minutes; it measures, it
# checks nothing. Figures are only comparable on an otherwise idle machine: the load average
# is recorded with them.
set -euo pipefail

build=${1:?usage: scripts/run-benchmarks.sh BUILD_DIR}
root=$(cd "$(dirname "$0")/.." && pwd)
out="$build/bench-results"
mkdir -p "$out"
bench="$build/bench"
igstudio="$build/src/app/igstudio"
big_ply="${TMPDIR:-/tmp}/igstudio_bench_grid_4m.ply"

environment() {
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "nproc: $(nproc)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
  echo "mesa: $(dpkg-query -W -f='${Version}' libgl1-mesa-dri 2>/dev/null || echo unknown)"
  echo "kernel: $(uname -r)"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "GLIBC_TUNABLES: ${GLIBC_TUNABLES:-(unset)}"
  echo "LP_NUM_THREADS: ${LP_NUM_THREADS:-(unset: one llvmpipe thread per core)}"
}
environment | tee "$out/environment.txt"

run_json() {
  local name=$1
  shift
  echo "== $name"
  "$bench/$name" --benchmark_out="$out/$name.json" --benchmark_out_format=json "$@" |
    tee "$out/$name.txt"
}

run_json geometry_bench
run_json ply_bench
run_json model_formats_bench
run_json render_bench
run_json stand_in_bench
run_json viewer_frame_bench
run_json level_of_detail_bench

echo "== peak memory of a 4M-triangle binary PLY load (a process of its own)"
[ -f "$big_ply" ] || "$bench/ply_peak_memory" --make "$big_ply"
"$bench/ply_peak_memory" "$big_ply" | tee "$out/peak_memory.txt"

echo "== igstudio render of the default scene, whole process (3 runs)"
: >"$out/startup.txt"
for _ in 1 2 3; do
  start=$(date +%s%N)
  "$igstudio" render -o "$out/default.png"
  end=$(date +%s%N)
  echo "render default scene: $(((end - start) / 1000000)) ms" | tee -a "$out/startup.txt"
done
"$igstudio" render --size 1024x768 --frames 20 -o "$out/default.png" 2>&1 |
  sed 's/^/default scene 1024x768 /' | tee -a "$out/startup.txt"

echo "== first frames of a fresh process, with and without glibc keeping freed memory"
for policy in "" --keep-freed-memory; do
  echo "-- ${policy:-glibc default}"
  "$bench/first_frames" $policy --frames 6
done | tee "$out/first_frames.txt"

if command -v xvfb-run >/dev/null; then
  echo "== the window's first frame (Xvfb)"
  for policy in "" --keep-freed-memory; do
    echo "-- ${policy:-glibc default}"
    XDG_RUNTIME_DIR=$(mktemp -d) xvfb-run -a -s "-screen 0 1280x1024x24" \
      "$bench/window_startup" $policy --frames 10 2>/dev/null
  done | tee "$out/window_startup.txt"
fi

echo "== open to first picture: a 4M-triangle binary PLY's phases, then whole processes"
GLIBC_TUNABLES=glibc.malloc.hugetlb=1 "$bench/first_picture" --model "$big_ply" --keys F4 |
  tee "$out/first_picture.txt"
"$root/scripts/first-picture.sh" "$build" 3 | tee -a "$out/first_picture.txt"

echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a "$out/environment.txt"
python3 "$root/scripts/plot-performance.py" "$out" "$root/docs"
