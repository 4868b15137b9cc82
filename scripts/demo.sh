#!/usr/bin/env bash
# Sets up the dependencies, builds the cut_graph program and runs the main job on the bundled
# genus-2 mesh (data/genus2.off). Outputs go to the folder given as argument (default: demo_output).
# The program is built with the project's process tuning (SMCG_TUNE_PROCESS); SMCG_OPENBLAS=1 makes
# setup install Debian's serial OpenBLAS as the system BLAS (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
output=${1:-demo_output}
./scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSMCG_BUILD_TESTS=OFF -DSMCG_BUILD_EXAMPLES=OFF \
  -DSMCG_BUILD_BENCHMARKS=OFF -DSMCG_BUILD_TOOLS=ON -DSMCG_TUNE_PROCESS=ON
cmake --build build --target cut_graph -j"$(nproc)"
mkdir -p "$output"
./build/tools/cut_graph info data/genus2.off
./build/tools/cut_graph data/genus2.off -o "$output/genus2_unfolded.obj" --cut "$output/genus2_cut.obj" \
  --report "$output/genus2_report.json" --svg "$output/genus2_unfolded.svg"
echo "outputs written to $output/: genus2_unfolded.obj (surface v, unfolding vt), genus2_cut.obj (the cut-graph),"
echo "genus2_report.json (the report), genus2_unfolded.svg (picture of the unfolding)"
