#!/usr/bin/env bash
# Install what DEMCONCRETE needs to build and test on a Debian machine (run as root).
# Idempotent and quick when everything is already there.
set -eu
pkgs="cmake g++ make ccache git xz-utils ca-certificates libopenmpi-dev openmpi-bin libeigen3-dev
      libgtest-dev libpng-dev zlib1g-dev python3 python3-pip"
missing=""
for p in $pkgs; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  if [ "$(id -u)" != 0 ]; then echo "install_deps: need root to apt-get install:$missing" >&2; exit 1; fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends $missing
fi
py=${PYTHON:-python3}
if ! $py -c "import numpy, pytest, matplotlib" >/dev/null 2>&1; then
  $py -m pip install -q numpy pytest matplotlib || $py -m pip install -q --break-system-packages numpy pytest matplotlib
fi
