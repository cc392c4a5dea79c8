#!/usr/bin/env bash
# Installs the Debian packages qmp builds against (needs root or sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends \
  cmake ninja-build g++ \
  libompl-dev ompl-demos libfcl-dev libeigen3-dev liburdfdom-dev libtinyxml2-dev \
  libassimp-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev \
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  chromium
# The Python module (python/) and its tests, for /usr/bin/python3.
$SUDO apt-get install -y --no-install-recommends \
  python3-dev python3-pybind11 python3-numpy python3-pytest
# Doxygen, for the HTML of the public headers (target qmp_docs).
$SUDO apt-get install -y --no-install-recommends doxygen
# Slurm and munge, for the one-node cluster that scripts/slurm/ tests
# campaigns on (the daemons are started by that test only).
$SUDO apt-get install -y --no-install-recommends slurm-wlm munge
# The viewer bundles three.js with Node.js; a machine that has a Node.js of
# its own (with npm inside) keeps it, since Debian's npm conflicts with it.
if ! command -v npm > /dev/null; then
  $SUDO apt-get install -y --no-install-recommends nodejs npm
fi
# The fuzz harnesses (scripts/fuzz.sh) need clang with libFuzzer and the
# sanitizer runtimes.
$SUDO apt-get install -y --no-install-recommends clang libclang-rt-14-dev
