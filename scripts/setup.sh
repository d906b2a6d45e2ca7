#!/usr/bin/env bash
# Installs every Debian 12 package cairn builds, tests or runs with. Idempotent: a
# package that is already installed is skipped, so a second run costs only dpkg-query.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO_CMD=""; [ "$(id -u)" -eq 0 ] || SUDO_CMD="sudo"

packages=(
  build-essential cmake ninja-build pkg-config git
  liblcm-dev libglib2.0-dev liblcm-bin liblcm-java libjchart2d-java default-jdk-headless
  libeigen3-dev libopencv-dev libopencv-contrib-dev libceres-dev libompl-dev
  libmsgpack-cxx-dev catch2 libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  nlohmann-json3-dev libcpp-httplib-dev libboost-dev libbz2-dev zlib1g-dev libnanoflann-dev
  iproute2 procps python3
  clang-14 libclang-rt-14-dev llvm-14
  chromium
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO_CMD apt-get update -qq
  $SUDO_CMD apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
command -v npm >/dev/null || { $SUDO_CMD apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null; }
# The dashboard page's msgpack decoder and the browser tests' driver, pinned by package-lock.json.
web=processes/dashboard/web
if [ ! -d "$web/node_modules/@msgpack/msgpack" ] || [ ! -d "$web/node_modules/playwright-core" ]; then
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
fi
echo "setup: all ${#packages[@]} Debian packages and the npm packages present"
