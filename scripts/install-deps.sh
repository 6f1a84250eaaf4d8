#!/usr/bin/env bash
# Installs every Debian 12 package OG-SGG Studio needs to build, test and run.
# Idempotent, non-interactive; run as root (or through sudo). Nothing else is downloaded.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config clang-format git
  # core libraries
  libraptor2-dev libxml2-dev libeigen3-dev nlohmann-json3-dev libsimdjson-dev libcli11-dev libtomlplusplus-dev
  liblzma-dev libzip-dev libhdf5-dev libopencv-dev libgraphviz-dev
  # training engine, and the BLAS that keeps it fast (see NOTES.md)
  libtorch-dev libopenblas0-pthread
  # its distributed training: Gloo's headers (c10d's ProcessGroupGloo includes them); iproute2 brings up
  # the loopback of the tests' network namespace (scripts/offline.sh)
  libgloo-dev iproute2
  # the Python module and its tests; the man page; the Debian packages (dpkg-shlibdeps)
  python3-dev pybind11-dev python3-numpy python3-pytest help2man dpkg-dev
  # GUI
  qt6-base-dev qt6-svg-dev qt6-charts-dev libqt6opengl6-dev libgl-dev
  # tests, benchmarks, screenshots; clang with its runtime (libFuzzer) for the fuzz targets
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth imagemagick clang libclang-rt-14-dev
  # lexical resource for the default word vectors
  wordnet-base
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
