#!/usr/bin/env bash
# Copyright (c) 2026 The Proximity_graphs project.
# This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
# the GNU General Public License as published by the Free Software Foundation, either version 3 of the
# License, or (at your option) any later version.
#
# SPDX-License-Identifier: GPL-3.0-or-later

# Gets the larger scans used by benchmark/evaluate_surface_scans from Debian's libcgal-demo package,
# without installing it: the .deb is downloaded (or taken from apt's cache), unpacked into a
# temporary directory, and the wanted files are taken from the data archive it ships. They land in
# data/scans/fetched/, which is not under version control. Files already there are left alone, so
# running the script again does nothing.
# Environment: FETCH_DIR (default: data/scans/fetched), DEMO_DEB (a libcgal-demo .deb to use instead).
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
dest=${FETCH_DIR:-$root_dir/data/scans/fetched}
# The files, as paths inside the package's data archive; each lands in $dest under its base name.
wanted=(data/meshes/bunny00.off data/points_3/sphere_20k_normal.xyz data/points_3/hippo1.ply)

mkdir -p "$dest"
missing=()
for f in "${wanted[@]}"; do
  if [ -s "$dest/$(basename "$f")" ]; then
    echo "present: $dest/$(basename "$f")"
  else
    missing+=("$f")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "nothing to do: all scans are in $dest"
  exit 0
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The package file: given, cached by apt, or downloaded now.
deb=${DEMO_DEB:-}
if [ -z "$deb" ]; then
  deb=$(ls /var/cache/apt/archives/libcgal-demo_*_all.deb 2>/dev/null | sort -V | tail -n 1 || true)
fi
if [ -n "$deb" ] && [ -s "$deb" ]; then
  echo "using the package file $deb"
else
  if ! command -v apt-get > /dev/null; then
    echo "error: apt-get is needed to download libcgal-demo" >&2
    exit 1
  fi
  echo "downloading libcgal-demo with apt-get download"
  # apt-get download writes into the current directory; as root it downloads as its sandbox user
  # _apt, which must be able to write there (otherwise apt warns and downloads as root).
  mkdir "$tmp/deb"
  if [ "$(id -u)" -eq 0 ] && id _apt > /dev/null 2>&1; then
    chmod 755 "$tmp"
    chown _apt "$tmp/deb"
  fi
  if ! (cd "$tmp/deb" && apt-get download libcgal-demo); then
    echo "apt-get download failed; running apt-get update once and retrying"
    if [ "$(id -u)" -eq 0 ]; then apt-get update -qq; else sudo apt-get update -qq; fi
    (cd "$tmp/deb" && apt-get download libcgal-demo)
  fi
  deb=$(ls "$tmp"/deb/libcgal-demo_*.deb | head -n 1)
fi

echo "unpacking $(basename "$deb")"
dpkg-deb -x "$deb" "$tmp/root"
archive="$tmp/root/usr/share/doc/libcgal-dev/data.tar.gz"
if [ ! -f "$archive" ]; then
  echo "error: $deb has no usr/share/doc/libcgal-dev/data.tar.gz" >&2
  exit 1
fi
tar -xzf "$archive" -C "$tmp" "${missing[@]}"
for f in "${missing[@]}"; do
  cp "$tmp/$f" "$dest/$(basename "$f")"
  echo "fetched: $dest/$(basename "$f") ($(wc -c < "$dest/$(basename "$f")") bytes)"
done
