#!/usr/bin/env bash
# Configures and builds swarmbox into ./build (Release). Extra arguments go to cmake's configure.
# Under CI (CI=true) warnings are errors.
set -euo pipefail
cd "$(dirname "$0")/.."
werror=OFF
[ "${CI:-}" = true ] && werror=ON
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSWARMBOX_WERROR="$werror" "$@"
cmake --build build -j "$(nproc)"
