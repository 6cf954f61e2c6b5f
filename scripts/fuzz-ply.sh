#!/usr/bin/env bash
# Builds the PLY reader's libFuzzer target with clang (ASan + UBSan) and runs it.
# usage: scripts/fuzz-ply.sh [SECONDS] [BUILD_DIR]    (defaults: 60, build-fuzz)
# New inputs it finds go to BUILD_DIR/corpus; tests/corpus/ply is the seed corpus.
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${2:-$root/build-fuzz}"
mkdir -p "$out/corpus"
clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -DGLM_FORCE_XYZW_ONLY -I"$root/src" \
    "$root/fuzz/ply_fuzz.cpp" "$root"/src/core/ply_*.cpp "$root/src/core/mesh.cpp" \
    -o "$out/ply_fuzz"
"$out/ply_fuzz" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
    -artifact_prefix="$out/" "$out/corpus" "$root/tests/corpus/ply"
