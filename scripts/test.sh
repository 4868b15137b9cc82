#!/usr/bin/env bash
# Sets up the dependencies, builds the tests, tools and examples, and runs the test suite (every test
# but the label `full`: `ctest --test-dir BUILD -L full` runs the whole data set sweep), with the
# project's process tuning (SMCG_TUNE_PROCESS) and Debian's serial OpenBLAS as the system BLAS
# (SMCG_OPENBLAS=1 unless set otherwise: the suite's time assumes it). Then the configuration
# without the optional dependencies (SuiteSparse, Spectra, TBB all OFF) in BUILD-minimal: the tests
# of label `minimal` only, which compile and run the fallbacks (SMCG_MINIMAL=0 leaves it out). Then
# the sanitizer stage, scripts/test_sanitized.sh: a test and the libFuzzer target built with clang
# under AddressSanitizer and UndefinedBehaviorSanitizer, the fuzzer run for SMCG_FUZZ_RUNS inputs
# (default 2000, a fixed seed) from its seed corpus (SMCG_SANITIZE=0 leaves the stage out).
# Usage: scripts/test.sh [build-directory]   (default: build; the other builds are BUILD-minimal
# and BUILD-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
SMCG_OPENBLAS=${SMCG_OPENBLAS:-1} ./scripts/setup.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSMCG_BUILD_TESTS=ON -DSMCG_BUILD_EXAMPLES=ON \
  -DSMCG_BUILD_TOOLS=ON -DSMCG_BUILD_BENCHMARKS=OFF -DSMCG_TUNE_PROCESS=ON
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -LE full

if [ "${SMCG_MINIMAL:-1}" != 0 ]; then
  minimal="$build-minimal"
  cmake -S . -B "$minimal" -DCMAKE_BUILD_TYPE=Release -DSMCG_BUILD_TESTS=ON -DSMCG_BUILD_EXAMPLES=OFF \
    -DSMCG_BUILD_TOOLS=OFF -DSMCG_BUILD_BENCHMARKS=OFF \
    -DSMCG_WITH_SUITESPARSE=OFF -DSMCG_WITH_SPECTRA=OFF -DSMCG_WITH_TBB=OFF -DSMCG_TEST_GROUPS=OFF
  cmake --build "$minimal" -j"$(nproc)" --target minimal_tests
  # test_compute_cut_graph's sweep of the data set (over two minutes there) runs in the default build only
  GTEST_FILTER='-compute_cut_graph.EveryAcceptedMeshOfTheDataSet' \
    ctest --test-dir "$minimal" --output-on-failure -j"$(nproc)" -L minimal
fi

if [ "${SMCG_SANITIZE:-1}" = 0 ]; then exit 0; fi
./scripts/test_sanitized.sh "$build-sanitize"
