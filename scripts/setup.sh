#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for Geste: installs the packages it needs (as root, or
# through sudo), then configures the Release tree in build/ and builds what the README's first
# command runs, `geste` and `geste-workbench`, so the window opens as soon as they are built;
# the tests and benchmarks are built by ./scripts/test.sh.
#   ./scripts/setup.sh              install + build the two programs
#   ./scripts/setup.sh --deps-only  install only (CI, or to build by hand)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  # toolchain
  cmake ninja-build g++ ccache pkg-config
  # core: linear algebra, least squares, parsing, JSON, geodesy
  libeigen3-dev libceres-dev libcli11-dev nlohmann-json3-dev libfast-float-dev libdragonbox-dev
  libgeographiclib-dev libmatio-dev libusb-1.0-0-dev
  nettle-dev  # SHA-256 of a calibration's source session (src/core/calibration/source_checksum.h)
  libhdf5-dev  # HDF5 C++ API: BROAD benchmark trials and other HDF5 IMU files (src/core/io/hdf5)
  # workbench: Qt 6 Widgets, Charts, SerialPort, Multimedia, SVG, translations
  qt6-base-dev qt6-charts-dev qt6-serialport-dev qt6-multimedia-dev qt6-svg-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-qpa-plugins libgl-dev libxkbcommon-dev fonts-dejavu-core
  # tests and benchmarks; python3-scipy/numpy/pandas only regenerate golden files and time
  # the reference scripts (the C++ tests never need Python)
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth hyperfine
  poppler-utils  # pdftoppm/pdfinfo: look at the coach's report as an image (docs/protocols.md)
  python3-scipy python3-numpy python3-pandas
  python3-tables  # HDF5 for the Python reference of the VQF filter (bench/fusion)
)
# Not installed by default (only scripts/fuzz.sh needs it, docs/reliability.md):
#   clang  # clang 14 + libFuzzer for the fuzz preset

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q "${missing[@]}"
fi
[ "${1:-}" = "--deps-only" ] && exit 0

cmake --preset release
cmake --build --preset release --target geste geste-workbench
echo "setup: built. Open the workbench with ./build/geste-workbench data/archery-draw.txt"
