#!/usr/bin/env bash
# Fetch the LAMMPS 4Feb2025 source (Debian source package lammps 20250204+dfsg.1, suite trixie)
# into a cache directory outside any build tree, and unpack it there.
#   usage: fetch_lammps_source.sh <cache-dir>
# The deb-src entry is derived from the machine's own configured Debian mirror; the apt state
# used for it lives in a private directory so the system's apt configuration is not touched.
# Success is judged by the tarball's sha256, not by apt's exit code (the .dsc may be missing).
set -u
cache=${1:?usage: fetch_lammps_source.sh <cache-dir>}
tarball=lammps_20250204+dfsg.1.orig.tar.xz
sha=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
tree=lammps-4Feb2025
mkdir -p "$cache" || exit 1
cd "$cache" || exit 1

have_tarball() { [ -f "$tarball" ] && echo "$sha  $tarball" | sha256sum -c --status; }

if [ -f "$tree/src/version.h" ]; then echo "$cache/$tree"; exit 0; fi

if ! have_tarball; then
  rm -f "$tarball"
  if ! command -v apt-get >/dev/null 2>&1; then
    echo "fetch_lammps_source: apt-get not found; download $tarball (sha256 $sha) into $cache by hand or pass -DLAMMPS_SOURCE_DIR=<your LAMMPS 4Feb2025 tree>" >&2
    exit 1
  fi
  # first Debian mirror URI configured on this machine (deb822 .sources or one-line .list)
  mirror=$(grep -hs '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null | awk '{print $2}' | grep -v security | head -n1)
  [ -n "$mirror" ] || mirror=$(grep -hs '^deb ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null | awk '{for(i=2;i<=NF;i++) if ($i ~ /^(http|https|ftp|file):/) {print $i; exit}}' | grep -v security | head -n1)
  if [ -z "$mirror" ]; then
    echo "fetch_lammps_source: no Debian mirror configured in /etc/apt; pass -DLAMMPS_SOURCE_DIR=<your LAMMPS 4Feb2025 tree>" >&2
    exit 1
  fi
  apt=$(mktemp -d)
  mkdir -p "$apt/lists/partial"
  key=/usr/share/keyrings/debian-archive-keyring.gpg
  printf 'Types: deb-src\nURIs: %s\nSuites: trixie\nComponents: main\n%s\n' "$mirror" \
    "$( [ -f $key ] && echo "Signed-By: $key" )" > "$apt/src.sources"
  o="-o Dir::Etc::sourcelist=$apt/src.sources -o Dir::Etc::sourceparts=- -o Dir::State::Lists=$apt/lists -o APT::Sandbox::User=root"
  apt-get $o update >"$apt/log" 2>&1
  ver=$(apt-cache $o showsrc lammps 2>/dev/null | awk '/^Version: 20250204\+dfsg\.1/ {print $2; exit}')
  apt-get $o source --download-only "lammps=${ver:-20250204+dfsg.1-2}" >>"$apt/log" 2>&1
  if ! have_tarball; then
    echo "fetch_lammps_source: could not obtain $tarball with sha256 $sha from $mirror (log: $apt/log)." >&2
    echo "  Without network access, put that file into $cache, or pass -DLAMMPS_SOURCE_DIR=<your LAMMPS 4Feb2025 tree>." >&2
    exit 1
  fi
  rm -rf "$apt"
fi
tar xJf "$tarball" || { echo "fetch_lammps_source: cannot unpack $cache/$tarball" >&2; exit 1; }
[ -f "$tree/src/version.h" ] || { echo "fetch_lammps_source: $tarball did not contain $tree" >&2; exit 1; }
echo "$cache/$tree"
