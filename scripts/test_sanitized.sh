#!/usr/bin/env bash
# The sanitizer stage of scripts/test.sh: builds with clang under AddressSanitizer and
# UndefinedBehaviorSanitizer (any report fails; -O1) the test of degenerate geometry and the
# libFuzzer target over the cut_graph program's input and the whole pipeline; runs that test, the
# fuzzer once over its seed corpus and past findings (fuzz/regressions) and over every file of
# CGAL's data set, then fuzzing from that corpus for SMCG_FUZZ_RUNS inputs (default 2000) from a fixed
# seed. A finding leaves its input in BUILD/fuzz-findings: once fixed, copy it to
# fuzz/regressions and add a test.
# Usage: scripts/test_sanitized.sh [build-directory]   (default: build-sanitize; SMCG_JOBS: parallel jobs)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-sanitize}
flags="-O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# Build type Sanitize: only these flags. OpenMP left out: CHOLMOD brings libgomp itself, and
# clang's libomp beside it would be a second runtime.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_DISABLE_FIND_PACKAGE_OpenMP=ON -DSMCG_BUILD_TESTS=ON -DSMCG_BUILD_EXAMPLES=OFF \
  -DSMCG_BUILD_TOOLS=OFF -DSMCG_BUILD_BENCHMARKS=OFF -DSMCG_BUILD_FUZZERS=ON \
  -DSMCG_TEST_GROUPS=OFF
cmake --build "$build" -j"${SMCG_JOBS:-$(nproc)}" --target sanitizer_stage
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" --output-on-failure -j"${SMCG_JOBS:-$(nproc)}" \
  -R '^(test_degenerate_geometry|fuzz_mesh_input_regressions|fuzz_mesh_input_data_set)$'
mkdir -p "$build/fuzz-corpus" "$build/fuzz-findings"
# A fixed number of runs from a fixed seed: the same inputs on every CI run (SMCG_FUZZ_SECONDS, when
# set, fuzzes for that long instead; SMCG_FUZZ_SEED picks other inputs).
if [ -n "${SMCG_FUZZ_SECONDS:-}" ]; then budget="-max_total_time=$SMCG_FUZZ_SECONDS"; else budget="-runs=${SMCG_FUZZ_RUNS:-2000}"; fi
"$build/fuzz/fuzz_mesh_input" "$budget" -seed="${SMCG_FUZZ_SEED:-1}" -max_len=4096 -timeout=20 \
  -artifact_prefix="$build/fuzz-findings/" "$build/fuzz-corpus" fuzz/corpus
