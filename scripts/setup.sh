#!/usr/bin/env bash
# Installs every dependency of Surface_mesh_cut_graph from Debian packages.
# Idempotent: packages already present are left alone. Runs as root, or through sudo.
# SMCG_OPENBLAS=1 also installs Debian's serial OpenBLAS, which then becomes the system BLAS
# (libblas.so.3, through Debian's alternatives); without it the system BLAS is left alone.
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
  # the BLAS and its C interface cblas.h (internal/Multifrontal_lu.h calls cblas_dgemm and cblas_dtrsm)
  libblas-dev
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
# An optimised BLAS for CHOLMOD's, UMFPACK's and the package's dense kernels, on request only: it
# replaces the system libblas.so.3. The serial build: the pthread one spins idle threads
# (sched_yield) between calls, which halves the speed of small factorizations on a busy 2-core
# machine; parallelism belongs to the family level (members in parallel).
if [ "${SMCG_OPENBLAS:-0}" = 1 ]; then
  packages+=(libopenblas0-serial)
fi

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
