#!/usr/bin/env bash
# One-time (idempotent) set-up: Debian packages, the Python venv, nothing else.
# Called by the Makefile before every build; each step is skipped when done.
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(
  cmake ninja-build g++ pkg-config
  libvtk9-dev python3-vtk9 python3-dev python3-venv python3-numpy
  python3-matplotlib python3-pil
  xvfb xauth libglm-dev libtet1.5-dev
  libegl-dev libegl-mesa0 libosmesa6-dev
  libopenimageio-dev python3-openimageio
  clang-14 libclang-rt-14-dev
)
missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The venv uses Debian's Python (the one VTK 9.1 is built for) and sees its
# site packages (vtk, numpy, matplotlib, OpenImageIO).  matplotlib is
# Debian's only: a pip copy in the venv next to Debian's makes every import
# warn "Unable to import Axes3D ... multiple versions of Matplotlib" (Debian's
# mpl_toolkits package hides the pip copy's), so an older venv's copy and
# what pip brought with it are removed (unmix_matplotlib.py).  pyvista
# 0.46.5 is the newest that imports with VTK 9.1; installed without deps so
# pip never pulls a PyPI vtk.
VENV=.venv
STAMP="$VENV/.tetvolume-setup-6"
if [ ! -f "$STAMP" ]; then
  [ -x "$VENV/bin/python" ] || /usr/bin/python3 -m venv --system-site-packages "$VENV"
  PIP="$VENV/bin/python -m pip --disable-pip-version-check -q"
  # Tell pip that Debian's VTK 9.1 (seen through --system-site-packages) is
  # the vtk distribution, so nothing ever resolves a PyPI vtk over it.
  site="$($VENV/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
  mkdir -p "$site/vtk-9.1.0.dist-info"
  printf 'Metadata-Version: 2.1\nName: vtk\nVersion: 9.1.0\nSummary: Debian python3-vtk9 (system package)\n' \
    > "$site/vtk-9.1.0.dist-info/METADATA"
  echo "debian" > "$site/vtk-9.1.0.dist-info/INSTALLER"
  : > "$site/vtk-9.1.0.dist-info/RECORD"
  $PIP install "pyvista==0.46.5" --no-deps
  $VENV/bin/python scripts/unmix_matplotlib.py
  $PIP install "pooch" "scooby>=0.5.1" "typing-extensions" "pytest>=7"
  $PIP install "tetgen>=0.6,<0.7" --no-deps
  touch "$STAMP"
fi
