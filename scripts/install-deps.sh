#!/usr/bin/env bash
# Installs the Debian 12 packages swarmbox needs to build, test and render, when
# missing (python3-jsonschema is for the ctest SummaryJsonSchema; libavcodec-dev, libavformat-dev,
# libswscale-dev and libgif-dev for `render --video`; ffmpeg (ffprobe), chromium, chromium-driver
# and python3-selenium for the ctests VideoOutputs and ReplayPageInBrowser; python3-dev,
# python3-pybind11, python3-numpy and python3-pytest for the Python module and its tests; libhdf5-dev
# and python3-h5py for record.format: hdf5 and its Python test). Idempotent; needs
# root (or sudo). Set SWARMBOX_WITH_SLURM=1 to also install the one-node Slurm cluster the sweep-shard
# test uses, and SWARMBOX_WITH_FUZZ=1 the clang-14 that scripts/sanitize.sh fuzz builds with.
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config
  libbox2d-dev libeigen3-dev libcli11-dev libosmesa6-dev libpng-dev libstb-dev libyaml-cpp-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev fonts-dejavu-core python3-jsonschema
  libavcodec-dev libavformat-dev libswscale-dev libgif-dev
  ffmpeg chromium chromium-driver python3-selenium
  libhdf5-dev python3-h5py
  python3-dev python3-pybind11 python3-pytest python3-numpy)
if [ "${SWARMBOX_WITH_SLURM:-0}" = 1 ]; then packages+=(slurm-wlm munge); fi
# scripts/sanitize.sh fuzz: clang with libFuzzer and the sanitizer runtimes.
if [ "${SWARMBOX_WITH_FUZZ:-0}" = 1 ]; then packages+=(clang-14 libclang-rt-14-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then echo "install-deps: all packages present"; exit 0; fi
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "install-deps: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
