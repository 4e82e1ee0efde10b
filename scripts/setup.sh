#!/usr/bin/env bash
# Installs every Debian package TCF needs, only those missing. Idempotent, noninteractive.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  cyclonedds-dev cyclonedds-tools
  libeigen3-dev libopencv-dev libapriltag-dev libyaml-cpp-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libspdlog-dev libnanoflann-dev libcpp-httplib-dev
  libgtest-dev libgmock-dev libbenchmark-dev libtinyxml2-dev chromium libxml2-utils
  iproute2 nftables tshark openssl clang-14 libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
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
