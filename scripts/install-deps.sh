#!/usr/bin/env bash
# Install the Debian packages the build and the tests need. Idempotent: packages
# already present are left alone and apt-get is not called at all when nothing is
# missing. Run as root (or with sudo) on Debian bookworm.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git ca-certificates dpkg-dev
  libfftw3-dev libhdf5-dev hdf5-tools nlohmann-json3-dev zlib1g-dev libcli11-dev
  libopenmpi-dev openmpi-bin
  googletest libgtest-dev libplfit-dev libpng-dev libjpeg-dev
  gnuplot-nox ffmpeg time python3-h5py python3-yaml
  snakemake
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest # the Python module
  python3-scipy # its tests: spectrum's normalisation against scipy.signal.welch
  python3-setuptools python3-wheel python3-pip python3-venv # pip install . (pyproject.toml) and its test
  jupyter-nbconvert jupyter-client python3-nbclient python3-nbformat python3-ipykernel python3-matplotlib # the example notebook
  clang-format
  clang libclang-rt-dev llvm # the fuzz targets (libFuzzer, sanitizers, llvm-symbolizer)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
