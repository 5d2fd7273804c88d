#!/usr/bin/env bash
# Installs everything tonerdem needs to build and test, from Debian 12 packages only.
# Idempotent: packages already present are left as they are. Run as root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build git pkg-config
  libeigen3-dev libtbb-dev libhdf5-dev hdf5-tools
  libbenchmark-dev catch2 libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  libpng-dev python3
  libopenmpi-dev openmpi-bin
  # The fuzz and tsan presets: Clang, its sanitizer and libFuzzer runtimes (libclang-rt-14-dev, only
  # recommended by clang), LLVM's libomp with the Archer TSAN tool, llvm-symbolizer.
  clang libclang-rt-14-dev libomp-14-dev llvm
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps.sh: missing packages (${missing[*]}); run as root" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
