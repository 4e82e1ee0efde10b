#!/usr/bin/env bash
# Installs the Debian packages TCF needs, only those missing. Idempotent, noninteractive.
#   scripts/setup.sh          everything: the main job, tests, benchmarks, tools
#   scripts/setup.sh --main   what scripts/launch.sh needs to build and run a mission and tcf
# The main set was about 170 packages instead of 560 before the recording packages (zstd, jpeg,
# websocketpp, asio, python3) were added (no chromium, clang, tshark, and of OpenCV
# only core, imgproc and calib3d's run-time library: libopencv-dev pulls Qt, GTK, VTK, ffmpeg;
# cmake/TcfOpenCV.cmake), so a fresh machine reaches its first mission sooner
# (docs/benchmarks/build.md).
set -euo pipefail
main_packages=(
  build-essential cmake pkg-config git python3  # python3: launch.sh reads report.json
  cyclonedds-dev cyclonedds-tools
  libeigen3-dev libapriltag-dev libyaml-cpp-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-calib3d406  # Debian 12's OpenCV 4.6
  libcli11-dev nlohmann-json3-dev libfmt-dev libcpp-httplib-dev
  libzstd-dev libjpeg62-turbo-dev  # MCAP recordings: zstd chunks, JPEG camera frames
  libwebsocketpp-dev libasio-dev  # dashboard --foxglove: WebSocket (header-only, standalone asio)
  libgtest-dev libgmock-dev libtinyxml2-dev  # the configure step finds them (tests/)
)
test_packages=(
  libopencv-dev  # OpenCV's CMake config and every module's header (calib3d.hpp's checks)
  libspdlog-dev libnanoflann-dev libbenchmark-dev chromium libxml2-utils
  iproute2 nftables tshark openssl clang-14 libclang-rt-14-dev
  ccache  # scripts/build.sh: a rebuild (another checkout, CI) reuses compiled objects
  nodejs npm  # tests/record: the official MCAP, CDR and ros2idl readers from npm
)
case "${1:-}" in
  "") packages=("${main_packages[@]}" "${test_packages[@]}") ;;
  --main) packages=("${main_packages[@]}") ;;
  -h | --help) sed -n '2,9s/^# \{0,1\}//p' "$0"; exit 0 ;;
  *) echo "setup: unknown option $1 (see --help)" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  # A Node.js that brings its own npm (e.g. a nodejs build that bundles it) conflicts with
  # Debian's npm package: a working npm counts as installed.
  [ "$p" = npm ] && command -v npm >/dev/null && continue
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
