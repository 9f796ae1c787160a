#!/usr/bin/env bash
# Fetch a LAMMPS source tree into a cache directory outside any build tree, and unpack it there.
#   usage: fetch_lammps_source.sh <cache-dir> [release]
# Prints the path of the unpacked tree. The release (argument, else DEM_LAMMPS_VERSION, else
# 4Feb2025) is one of the LAMMPS releases DEMCONCRETE supports, as packaged by Debian:
#   4Feb2025  lammps 20250204+dfsg.1, suite trixie  -> <cache-dir>/lammps-4Feb2025
#   4Jul2026  lammps 20260704+dfsg,   suite sid     -> <cache-dir>/lammps-4Jul2026
# The deb-src entry is derived from the machine's own configured Debian mirror; the apt state
# used for it lives in a private directory so the system's apt configuration is not touched.
# Success is judged by the tarball's pinned sha256, not by apt's exit code (the .dsc may be
# missing). A tarball already in <cache-dir> with that sha256 is used as it is (no network).
#
# Your own tarball instead: DEM_LAMMPS_TARBALL=<local path or http(s)/ftp URL> together with
# DEM_LAMMPS_SHA256=<its sha256>; it is unpacked into <cache-dir>/lammps-sha256-<first 12 digits>
# (with or without a top-level folder). Its version is checked by the CMake projects.
set -u
me=fetch_lammps_source
cache=${1:?usage: fetch_lammps_source.sh <cache-dir> [release: 4Feb2025 (default) or 4Jul2026]}
release=${2:-${DEM_LAMMPS_VERSION:-4Feb2025}}
release=${release// /}    # "4 Jul 2026" -> 4Jul2026
supported="4Feb2025 (the default), 4Jul2026"

die() {
  printf '%s: %s\n' "$me" "$1" >&2
  shift
  [ $# -eq 0 ] || printf '%s\n' "$@" >&2
  exit 1
}

case "$release" in
  4Feb2025)
    suite=trixie deb_version=20250204+dfsg.1 apt_default=20250204+dfsg.1-2
    tarball=lammps_20250204+dfsg.1.orig.tar.xz
    sha=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
    version_h="4 Feb 2025" ;;
  4Jul2026)
    suite=sid deb_version=20260704+dfsg apt_default=20260704+dfsg-2
    tarball=lammps_20260704+dfsg.orig.tar.gz
    sha=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62
    version_h="4 Jul 2026" ;;
  *)
    if [ -z "${DEM_LAMMPS_TARBALL:-}" ]; then
      die "DEM_LAMMPS_VERSION (or the release argument) is '$release', which is not a LAMMPS release DEMCONCRETE supports." \
          "  Supported: $supported. Set DEM_LAMMPS_VERSION=4Feb2025 or DEM_LAMMPS_VERSION=4Jul2026 (CMake: -DDEM_LAMMPS_VERSION=...)," \
          "  or give your own tarball with DEM_LAMMPS_TARBALL=<path or URL> and DEM_LAMMPS_SHA256=<sha256>," \
          "  or your own tree with -DLAMMPS_SOURCE_DIR=<tree>."
    fi ;;
esac

# a user's tarball replaces the Debian one (any release name; the CMake projects check the version)
if [ -n "${DEM_LAMMPS_TARBALL:-}" ]; then
  user_sha=${DEM_LAMMPS_SHA256:-}
  user_sha=$(printf '%s' "$user_sha" | tr 'A-F' 'a-f')
  if ! [[ "$user_sha" =~ ^[0-9a-f]{64}$ ]]; then
    die "DEM_LAMMPS_TARBALL is '$DEM_LAMMPS_TARBALL', but DEM_LAMMPS_SHA256 is '${DEM_LAMMPS_SHA256:-}', not a sha256 (64 hex digits)." \
        "  Set DEM_LAMMPS_SHA256 to the tarball's sha256 (sha256sum <file>; the release page of the source lists it)."
  fi
  sha=$user_sha
  tarball=$(basename "${DEM_LAMMPS_TARBALL%%\?*}")
  [ -n "$tarball" ] || tarball=lammps-source.tar
  tree=lammps-sha256-${sha:0:12}
  version_h=""
else
  tree=lammps-$release
fi

mkdir -p "$cache" || die "cannot create the cache directory '$cache' (set DEM_CACHE_DIR / -DDEM_CACHE_DIR to a writable folder)"
cd "$cache" || exit 1

tree_ok() {
  [ -f "$tree/src/version.h" ] || return 1
  [ -z "$version_h" ] || grep -q "LAMMPS_VERSION \"$version_h\"" "$tree/src/version.h"
}
have_tarball() { [ -f "$tarball" ] && echo "$sha  $tarball" | sha256sum -c --status; }

if tree_ok; then echo "$cache/$tree"; exit 0; fi

if ! have_tarball; then
  if [ -n "${DEM_LAMMPS_TARBALL:-}" ]; then
    src=$DEM_LAMMPS_TARBALL
    case "$src" in
      http://*|https://*|ftp://*)
        rm -f "$tarball.part"
        if command -v curl >/dev/null 2>&1; then
          curl -fL --retry 3 -o "$tarball.part" "$src" || die "DEM_LAMMPS_TARBALL='$src': the download failed (curl); check the URL, or download it and give its local path."
        elif command -v wget >/dev/null 2>&1; then
          wget -q -O "$tarball.part" "$src" || die "DEM_LAMMPS_TARBALL='$src': the download failed (wget); check the URL, or download it and give its local path."
        else
          die "DEM_LAMMPS_TARBALL='$src' is a URL, but neither curl nor wget is installed; install one, or download the file and give its local path."
        fi
        mv -f "$tarball.part" "$tarball" ;;
      file://*) cp -f "${src#file://}" "$tarball" || die "DEM_LAMMPS_TARBALL='$src': cannot read that file." ;;
      *)
        [ -f "$src" ] || die "DEM_LAMMPS_TARBALL='$src' is neither a file nor an http(s)/ftp URL."
        # a relative path is taken from where the script was called
        case "$src" in /*) ;; *) src="$OLDPWD/$src" ;; esac
        cp -f "$src" "$tarball" || die "DEM_LAMMPS_TARBALL='$src': cannot copy it into $cache." ;;
    esac
    if ! have_tarball; then
      got=$(sha256sum "$tarball" | awk '{print $1}')
      rm -f "$tarball"
      die "DEM_LAMMPS_TARBALL='$DEM_LAMMPS_TARBALL' has sha256 $got, but DEM_LAMMPS_SHA256 is $sha." \
          "  Check that it is the intended file (an interrupted download?), then set DEM_LAMMPS_SHA256 to its sha256."
    fi
  else
    rm -f "$tarball"
    if ! command -v apt-get >/dev/null 2>&1; then
      die "apt-get not found, so the Debian source package of LAMMPS $release cannot be fetched." \
          "  Download $tarball (sha256 $sha, Debian suite $suite) into $cache by hand," \
          "  or give DEM_LAMMPS_TARBALL=<path or URL> with DEM_LAMMPS_SHA256, or -DLAMMPS_SOURCE_DIR=<your LAMMPS $release tree>."
    fi
    # first Debian mirror URI configured on this machine (deb822 .sources or one-line .list)
    mirror=$(grep -hs '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null | awk '{print $2}' | grep -v security | head -n1)
    [ -n "$mirror" ] || mirror=$(grep -hs '^deb ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null | awk '{for(i=2;i<=NF;i++) if ($i ~ /^(http|https|ftp|file):/) {print $i; exit}}' | grep -v security | head -n1)
    if [ -z "$mirror" ]; then
      die "no Debian mirror configured in /etc/apt, so LAMMPS $release (Debian suite $suite) cannot be fetched." \
          "  Put $tarball (sha256 $sha) into $cache, or give DEM_LAMMPS_TARBALL=<path or URL> with DEM_LAMMPS_SHA256," \
          "  or -DLAMMPS_SOURCE_DIR=<your LAMMPS $release tree>."
    fi
    apt=$(mktemp -d)
    mkdir -p "$apt/lists/partial"
    key=/usr/share/keyrings/debian-archive-keyring.gpg
    printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\n%s\n' "$mirror" "$suite" \
      "$( [ -f $key ] && echo "Signed-By: $key" )" > "$apt/src.sources"
    o="-o Dir::Etc::sourcelist=$apt/src.sources -o Dir::Etc::sourceparts=- -o Dir::State::Lists=$apt/lists -o APT::Sandbox::User=root"
    apt-get $o update >"$apt/log" 2>&1
    ver=$(apt-cache $o showsrc lammps 2>/dev/null | awk -v v="$deb_version" '$1 == "Version:" && index($2, v) == 1 {print $2; exit}')
    apt-get $o source --download-only "lammps=${ver:-$apt_default}" >>"$apt/log" 2>&1
    if ! have_tarball; then
      die "could not obtain $tarball with sha256 $sha from $mirror, suite $suite (log: $apt/log)." \
          "  Without network access, put that file into $cache, or give DEM_LAMMPS_TARBALL=<path or URL> with DEM_LAMMPS_SHA256," \
          "  or -DLAMMPS_SOURCE_DIR=<your LAMMPS $release tree>."
    fi
    rm -rf "$apt"
  fi
fi

# unpack beside the cache's trees and move into place: a tree is there whole or not at all.
# Debian's 4Feb2025 tarball has a top-level folder, its 4Jul2026 one has none.
tmp=$(mktemp -d "$cache/.unpack.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
tar -xf "$tarball" -C "$tmp" || die "cannot unpack $cache/$tarball (damaged, or not a tar archive?)"
top=$tmp
if [ ! -f "$top/src/version.h" ]; then
  # exactly one folder holding src/version.h, one level down
  found=$(find "$tmp" -mindepth 3 -maxdepth 3 -path '*/src/version.h' | head -n 2)
  [ "$(printf '%s\n' "$found" | grep -c .)" = 1 ] ||
    die "$tarball holds no LAMMPS source tree (src/version.h at its top or in one top-level folder)"
  top=$(dirname "$(dirname "$found")")
fi
rm -rf "$tree"
mv "$top" "$tree" || die "cannot move the unpacked tree to $cache/$tree"
# a tarball without a top folder leaves mktemp's mode (0700) on the tree: the umask's instead
chmod "$(printf '%o' $(( 0777 & ~0$(umask) )))" "$tree"
if ! tree_ok; then
  die "$tarball unpacked into $cache/$tree, but its src/version.h does not say LAMMPS_VERSION \"$version_h\""
fi
echo "$cache/$tree"
