#!/usr/bin/env bash
# Build the Trilinos 13.2 subset slipscale needs with the Kokkos OpenMP backend from Debian's
# own trilinos source package into /opt/trilinos-omp (DESIGN.md §3; about 70 minutes on
# 2 cores). The result is what ../shared/prebuilt/trilinos-13.2-openmp.tar.xz holds; prefer
# cmake/use-prebuilt-trilinos-openmp.sh when that archive exists.
set -euo pipefail
prefix=${1:-/opt/trilinos-omp}
work=${SLIPSCALE_TRILINOS_WORK:-/tmp/trilinos-omp-build}
src_list=/etc/apt/sources.list.d/debian.sources
grep -q "deb-src" "$src_list" || sed -i 's/^Types: deb$/Types: deb deb-src/' "$src_list"
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq dpkg-dev
mkdir -p "$work" && cd "$work"
[ -d trilinos-13.2.0 ] || apt-get source -qq trilinos
cmake -S trilinos-13.2.0 -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DBUILD_SHARED_LIBS=ON -DTPL_ENABLE_MPI=ON -DTPL_ENABLE_BLAS=ON -DTPL_ENABLE_LAPACK=ON \
  -DTrilinos_ENABLE_ALL_OPTIONAL_PACKAGES=OFF -DTrilinos_ENABLE_TESTS=OFF \
  -DTrilinos_ENABLE_EXAMPLES=OFF -DTrilinos_ENABLE_OpenMP=ON -DKokkos_ENABLE_OPENMP=ON \
  -DKokkos_ENABLE_SERIAL=ON -DTrilinos_ENABLE_Kokkos=ON -DTrilinos_ENABLE_KokkosKernels=ON \
  -DTrilinos_ENABLE_Teuchos=ON -DTrilinos_ENABLE_Sacado=ON -DTrilinos_ENABLE_Tpetra=ON \
  -DTrilinos_ENABLE_Belos=ON -DTrilinos_ENABLE_Ifpack2=ON -DTrilinos_ENABLE_Amesos2=ON \
  -DTrilinos_ENABLE_MueLu=ON -DTrilinos_ENABLE_Xpetra=ON -DTrilinos_ENABLE_Zoltan2=OFF \
  -DTrilinos_ENABLE_Epetra=OFF -DTrilinos_ENABLE_EpetraExt=OFF -DTrilinos_ENABLE_Isorropia=OFF \
  -DTrilinos_ENABLE_Zoltan=OFF -DTrilinos_ENABLE_ML=OFF -DTrilinos_ENABLE_AztecOO=OFF \
  -DTrilinos_ENABLE_Ifpack=OFF -DTrilinos_ENABLE_Amesos=OFF -DTrilinos_ENABLE_Thyra=OFF \
  -DTrilinos_ENABLE_Stratimikos=OFF -DTrilinos_ENABLE_Galeri=OFF -DTpetra_INST_SERIAL=OFF \
  -DTpetra_INST_OPENMP=ON -DTpetra_INST_INT_INT=OFF -DTpetra_INST_INT_LONG_LONG=ON \
  -DTpetra_INST_DOUBLE=ON -DTpetra_INST_COMPLEX_DOUBLE=OFF -DTpetra_INST_FLOAT=OFF \
  -DTrilinos_ENABLE_EXPLICIT_INSTANTIATION=ON -DKokkosKernels_INST_DOUBLE=ON \
  -DKokkosKernels_INST_ORDINAL_INT=ON -DKokkosKernels_INST_OFFSET_SIZE_T=ON \
  -DKokkosKernels_INST_OFFSET_INT=ON -DCMAKE_CXX_FLAGS=-O2
cmake --build build -j"$(nproc)"
cmake --install build
echo "$prefix/lib/cmake/Trilinos"
