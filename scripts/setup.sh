#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for Nico, idempotently: Debian packages (apt-get, as root),
# a virtual environment .venv with the project (editable, C++ built once into build/skbuild)
# and its test extras. A second run skips what is present and only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

DEBIAN_PACKAGES=(
  build-essential pkg-config git iproute2 util-linux clang-format
  python3-venv python3-dev
  libeigen3-dev libmujoco-dev libqhull-dev libosmesa6-dev
  liblcm-dev liblcm-bin libglib2.0-dev libopencv-dev
  libgtest-dev libbenchmark-dev libcli11-dev libtomlplusplus-dev
  clang libclang-rt-14-dev chromium  # libFuzzer harnesses; headless report rendering
)
VENV=${NICO_VENV:-.venv}
PYTHON=${PYTHON:-python3}

missing=()
for pkg in "${DEBIAN_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if ((${#missing[@]})); then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

mkdir -p build
if [ ! -x "$VENV/bin/python" ]; then
  echo "setup: creating $VENV"
  "$PYTHON" -m venv "$VENV"
fi

# Python dependencies: reinstalled only when pyproject.toml changes.
stamp="$VENV/.nico-deps-$(sha1sum pyproject.toml | cut -c1-12)"
if [ ! -f "$stamp" ]; then
  echo "setup: installing Python build tools and dependencies"
  "$VENV/bin/pip" install -q --upgrade pip
  "$VENV/bin/pip" install -q "scikit-build-core>=0.10" "pybind11>=2.10" "lcm>=1.5" "cmake>=3.18" ninja
  flock build/.build.lock "$VENV/bin/pip" install -q --no-build-isolation -e ".[test]"
  rm -f "$VENV"/.nico-deps-*
  touch "$stamp"
else
  # Same dependencies: just rebuild the C++ core incrementally and refresh the editable install.
  NICO_VENV="$VENV" bash scripts/build.sh
fi
echo "setup: ready ($("$VENV/bin/nico" --version))"
