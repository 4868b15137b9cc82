#!/usr/bin/env bash
# Installs every dependency of Surface_mesh_cut_graph from Debian packages.
# Idempotent: packages already present are left alone. Runs as root, or through sudo.
set -euo pipefail

packages=(
  cmake g++ make
  libcgal-dev libcgal-demo
  libeigen3-dev
  libboost-graph-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  libspectra-dev
  libsuitesparse-dev
  # the BLAS interface the package links (internal/Multifrontal_lu.h calls dgemm and dtrsm)
  libblas-dev
  # An optimised BLAS/LAPACK for CHOLMOD's and UMFPACK's dense kernels, installed as the system
  # libblas.so.3 / liblapack.so.3 (Debian alternatives). The serial build: the pthread one spins
  # idle threads (sched_yield) between calls, which halves the speed of small factorizations on a
  # busy 2-core machine; parallelism belongs to the family level (members in parallel).
  libopenblas0-serial
  libtbb-dev
  libgmp-dev libmpfr-dev
  # the sanitizer and fuzzing stage of scripts/test.sh: clang, and its libFuzzer and sanitizer runtimes
  clang libclang-rt-14-dev
  # the cut_graph program: options (CLI11), the JSON report (nlohmann-json), glTF output (tinygltf),
  # the PNG pictures (librsvg rasterises the SVG with cairo); the tests read the outputs back with an independent reader (assimp)
  libcli11-dev nlohmann-json3-dev libtinygltf-dev libcairo2-dev librsvg2-dev libassimp-dev
  # the manual: the doc target and its warning test (doc/Surface_mesh_cut_graph), only when found
  doxygen
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all dependencies are installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "setup: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

if [ ! -f /usr/share/doc/libcgal-dev/data.tar.gz ] && [ ! -f /usr/share/doc/libcgal-demo/data.tar.gz ]; then
  echo "setup: CGAL's data set is missing after installing libcgal-demo" >&2
  exit 1
fi
echo "setup: done"
