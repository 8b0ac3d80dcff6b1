#!/usr/bin/env bash
# Installs every Debian package dustsim needs to build, test and plot.
# Run as root (or with sudo) on a fresh Debian 12 machine; harmless when the
# packages are already installed (apt-get skips them, and nothing is fetched
# when dpkg already has them all).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config   # compiler and build tools
  libgtest-dev libbenchmark-dev                  # tests and micro-benchmarks
  libtomlplusplus-dev                            # TOML config files
  libcli11-dev                                   # command line
  nlohmann-json3-dev                             # JSON results
  libfmt-dev                                     # formatting (g++ 12 has no <format>)
  libpng-dev                                     # PNG pictures
  zlib1g-dev                                     # reading gzip-compressed grain files
  clang libclang-rt-14-dev libomp-dev            # clang builds: fuzzers, sanitizers, LLVM OpenMP
  python3 python3-numpy python3-matplotlib       # plots (scripts/)
  python3-dev pybind11-dev python3-pandas        # the Python module (python/)
  python3-ase                                    # reading dustsim's XYZ and dumps with ASE (tested)
  python3-build python3-installer                # the pyproject.toml route: a wheel built and installed offline (tested)
  python3-setuptools python3-wheel               # its build backend (pyproject.toml)
  openmpi-bin                                    # mpirun for distributed sweeps (tested)
  liblammps-dev libopenmpi-dev                   # dustsim-lammps, the reference law inside LAMMPS (lammps/)
  time                                           # /usr/bin/time: peak memory in the benchmarks (bench/)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
