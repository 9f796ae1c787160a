#!/usr/bin/env bash
# Set-up for the benchmark harness on a fresh Debian machine (run as root, or with sudo):
# installs what bench/run_bench.py needs besides the DEMCONCRETE build: python3-matplotlib for the
# plot, and YADE (Debian package `yade`, the CpmMat concrete model) for the peer comparison.
# A missing or broken YADE is not an error here: the harness then reports the YADE case as
# skipped, with the reason. Usage: bash bench/setup.sh [--no-yade]
set -u
want_yade=1
[ "${1:-}" = "--no-yade" ] && want_yade=0
SUDO=""
[ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null && SUDO="sudo"
apt_install() {
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get -o DPkg::Lock::Timeout=900 install -y --no-install-recommends "$@"
}
python3 -c "import matplotlib" 2>/dev/null || apt_install python3-matplotlib || echo "setup: matplotlib not installed (no PNG plot)"
if [ $want_yade = 1 ]; then
  if command -v yade >/dev/null || command -v yadedaily >/dev/null; then
    echo "setup: yade already installed: $(command -v yade yadedaily | head -1)"
  else
    if ! apt-cache policy yade 2>/dev/null | grep -q "Candidate: [0-9]"; then
      $SUDO apt-get -o DPkg::Lock::Timeout=900 update -qq || true
    fi
    if apt-cache policy yade 2>/dev/null | grep -q "Candidate: [0-9]"; then
      apt_install yade || echo "setup: apt-get install yade FAILED (the harness will report YADE as skipped)"
    else
      echo "setup: no Debian package 'yade' in this machine's apt sources (the harness will report YADE as skipped)"
    fi
  fi
fi
exit 0
