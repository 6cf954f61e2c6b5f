#!/usr/bin/env bash
# Builds every libFuzzer target in fuzz/ with clang (ASan + UBSan) and fuzzes each for SECONDS,
# all of them at once (one core each).
# usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR]        (defaults: 60, build-fuzz)
# FUZZ_TARGETS="ply_fuzz ..." limits the run to those targets (default: every fuzz/*_fuzz.cpp).
# NAME_fuzz is seeded from tests/corpus/NAME/ and keeps what it learns in BUILD_DIR/corpus/NAME.
# A crash fails the script and leaves BUILD_DIR/NAME_fuzz-crash-*: copy that file into
# tests/corpus/NAME/ (the corpus replay tests then run it in every build) and fix the bug.
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${2:-$root/build-fuzz}"

CC=clang CXX=clang++ cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DIGSTUDIO_CORE_ONLY=ON -DIGSTUDIO_FUZZ=ON >/dev/null
targets=()
if [ -n "${FUZZ_TARGETS:-}" ]; then
    read -r -a targets <<<"$FUZZ_TARGETS"
else
    for source in "$root"/fuzz/*_fuzz.cpp; do
        targets+=("$(basename "$source" .cpp)")
    done
fi
cmake --build "$out" --target "${targets[@]}"

pids=()
for target in "${targets[@]}"; do
    name="${target%_fuzz}"
    mkdir -p "$out/corpus/$name"
    # -rss_limit_mb: an input that needs more memory than this is a bug, as a crash is.
    "$out/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -max_len=65536 -print_final_stats=1 -artifact_prefix="$out/$target-" \
        "$out/corpus/$name" "$root/tests/corpus/$name" >"$out/$target.log" 2>&1 &
    pids+=($!)
done
status=0
for i in "${!targets[@]}"; do
    if wait "${pids[$i]}"; then
        echo "fuzz: ${targets[$i]}: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' \
            "$out/${targets[$i]}.log" | grep -o '[0-9]*$') runs in ${seconds} s, no failure"
    else
        echo "fuzz: ${targets[$i]} FAILED; the end of $out/${targets[$i]}.log:"
        tail -n 40 "$out/${targets[$i]}.log"
        status=1
    fi
done
exit "$status"
