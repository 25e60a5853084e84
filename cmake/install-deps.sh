#!/usr/bin/env bash
# Installs the Debian 12 packages meshswap needs, only those that are missing.
# Idempotent: a second run installs nothing and prints nothing but a summary.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  capnproto libcapnp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libgmsh-dev gmsh libcgal-dev
  libexpat1-dev zlib1g-dev        # the .vtu reader: expat for its XML, zlib for its compressed arrays
  python3 python3-numpy python3-matplotlib python3-meshio   # meshio: the corpus test
  python3-dev pybind11-dev python3-pytest                   # the Python module (python/) and its tests
  libopenmpi-dev openmpi-bin libtrilinos-zoltan-dev         # meshswap-mpi (mpi/): Open MPI, Zoltan
  valgrind time
  clang libclang-rt-14-dev llvm   # the sanitized build (preset sanitize): clang, its sanitizer and
                                  # libFuzzer runtimes, llvm-symbolizer for readable reports
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "meshswap: installing missing Debian packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
