#!/usr/bin/env bash
# Sets up qmp, builds it and plans the default example: the double
# L-shape through a wall hole. Writes the certified path to path.json.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DQMP_BUILD_TESTS=OFF
cmake --build build --target qmp_cli
./build/qmp plan examples/double_l.yaml --output path.json "$@"
