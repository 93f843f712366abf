#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs, if any is missing (root or sudo).
# Idempotent and quick when everything is there. See ../shared/guide/toolchain.md for versions.
# Extra packages for one script may be given as arguments (scripts/fuzz.sh: clang-14, ...).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libdeal.ii-dev          # FE (brings Trilinos, PETSc, p4est, OpenMPI, SuiteSparse, Gmsh)
  libeigen3-dev           # dense algebra, 8-DOF model
  libsuitesparse-dev      # UMFPACK / CHOLMOD
  libgmsh-dev gmsh        # mesher (Gmsh SDK)
  libvtk9-dev             # VTU for ParaView from the mesher and post-processing
  python3-vtk9            # VTK's python (pipeline/scripts/render_views.py; libvtk9-dev needs it too)
  xvfb xauth              # a virtual X server: Debian's VTK renders offscreen only through X
  libgl1-mesa-dri         # Mesa's software OpenGL (llvmpipe) under Xvfb
  nlohmann-json3-dev      # run.json, summary.json
  libgtest-dev googletest # tests
  libbenchmark-dev        # benchmarks
  python3 python3-numpy python3-matplotlib  # PNG figures (numbers are computed in C++)
  python3-pandas          # scripts/brake_judder_results.py and the tests that load every CSV
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "[install-deps] all ${#packages[@]} packages present"
  exit 0
fi

echo "[install-deps] installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
