#!/usr/bin/env bash
# Installs every Debian 12 package cairn builds, tests or runs with. Idempotent: a
# package that is already installed is skipped, so a second run costs only dpkg-query.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  liblcm-dev libglib2.0-dev liblcm-bin liblcm-java libjchart2d-java default-jdk-headless
  libeigen3-dev libopencv-dev libopencv-contrib-dev libceres-dev libompl-dev
  libmsgpack-cxx-dev catch2 libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  nlohmann-json3-dev libcpp-httplib-dev libboost-dev libbz2-dev zlib1g-dev
  iproute2 procps
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
echo "setup: all ${#packages[@]} packages present"
