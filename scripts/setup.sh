#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages only) and builds Tenon in
# build/ with CMake and Ninja. Sourced by demo.sh and test.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(build-essential cmake ninja-build ccache pkg-config clang libclang-rt-14-dev
          libeigen3-dev libceres-dev libcgal-dev libgmp-dev libmpfr-dev libfcl-dev
          libnlopt-cxx-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
          libgtest-dev libgmock-dev libbenchmark-dev libslvs1-dev liborocos-kdl-dev
          libompl-dev libfyaml-dev libsimdjson-dev pybind11-dev python3-dev python3-pytest
          python3-numpy python3-matplotlib python3-distributed python3-jsonschema chromium)
packages+=(python3-yaml)  # tests/docs: YAML workspaces checked against docs/schema
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# npm for the viewer's three.js (Debian's nodejs and npm, unless a node is
# there already).
if ! command -v npm >/dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends nodejs npm >&2
fi
# three.js for `tenon view`, from the npm registry as viewer/package-lock.json
# pins it, into build/viewer/node_modules (never committed); again only when
# the lock file changed.
mkdir -p build/viewer
if ! cmp -s viewer/package-lock.json build/viewer/package-lock.json || [ ! -f build/viewer/node_modules/three/build/three.min.js ]; then
  cp viewer/package.json viewer/package-lock.json build/viewer/
  (cd build/viewer && npm ci --no-audit --no-fund --loglevel=error) >&2
fi

jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >&2
cmake --build build -j "$jobs" >&2
