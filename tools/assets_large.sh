#!/usr/bin/env bash
# Makes the large benchmark meshes under assets/large/ (git-ignored, never committed):
#   assets/large/bunny69k.obj  the 69,666-triangle Stanford bunny from Debian's glmark2-data
#   assets/large/bunny1m.obj   that bunny after two levels of 4-to-1 midpoint subdivision
#                              (1,114,656 triangles), made by the `subdivide` tool
#   tools/assets_large.sh [SUBDIVIDE_BINARY]     (make assets-large passes build/bin/subdivide)
# A quick no-op when both files are there. Needs apt-get and dpkg (Debian), and network access
# to a Debian mirror the first time. Provenance and licence: assets/README.md, "Large assets".
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
large="$root/assets/large"
small="$large/bunny69k.obj"
big="$large/bunny1m.obj"
subdivide="${1:-$root/build/bin/subdivide}"
member="usr/share/glmark2/models/bunny.obj"

fail() { echo "assets-large: error: $*" >&2; exit 1; }

if [[ -s "$small" && -s "$big" ]]; then
  echo "assets-large: $small and $big are already there (delete them to make them again)"
  exit 0
fi
mkdir -p "$large"

# The steps to do, counted as they go: "[1/2]" (subdivide counts its own levels, with the
# time they have left).
steps=0
[[ -s "$small" ]] || steps=$((steps + 1))
[[ -s "$big" ]] || steps=$((steps + 1))
step=0
started=$SECONDS
begin_step() { step=$((step + 1)); echo "assets-large [$step/$steps]: $*"; }
end_step() { echo "assets-large [$step/$steps]: $* ($((SECONDS - started)) s so far)"; }

if [[ ! -s "$small" ]]; then
  command -v apt-get >/dev/null && command -v dpkg >/dev/null ||
    fail "apt-get and dpkg are needed to fetch glmark2-data (a Debian package)"
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  # apt downloads as the unprivileged user _apt when it can reach the folder.
  chmod 755 "$tmp"
  begin_step "apt-get download glmark2-data"
  if ! (cd "$tmp" && apt-get download -qq glmark2-data >/dev/null 2>&1); then
    # The package lists may be missing or stale (a fresh container): refresh them once.
    sudo=""
    [[ $(id -u) -ne 0 ]] && sudo="sudo"
    echo "assets-large: download failed; running apt-get update and trying again"
    $sudo apt-get update -qq >/dev/null 2>&1 || true
    (cd "$tmp" && apt-get download -qq glmark2-data >/dev/null 2>&1) ||
      fail "cannot download the Debian package glmark2-data (no network, or no Debian mirror in the apt sources?); nothing written"
  fi
  deb="$(ls "$tmp"/glmark2-data_*.deb 2>/dev/null | head -n1)"
  [[ -n "$deb" ]] || fail "apt-get download produced no glmark2-data_*.deb"
  echo "assets-large: got $(basename "$deb") (sha256 $(sha256sum "$deb" | cut -d' ' -f1))"
  dpkg -x "$deb" "$tmp/x"
  [[ -s "$tmp/x/$member" ]] || fail "$(basename "$deb") holds no $member"
  faces="$(grep -c '^f ' "$tmp/x/$member" || true)"
  [[ "$faces" == 69666 ]] || fail "$member has $faces faces, expected 69666 (a different glmark2-data?)"
  # Copy under a temporary name and rename: never a half-written asset.
  cp "$tmp/x/$member" "$small.tmp" && mv "$small.tmp" "$small"
  end_step "wrote $small ($(grep -c '^v ' "$small") vertices, $faces triangles, sha256 $(sha256sum "$small" | cut -d' ' -f1))"
fi

if [[ ! -s "$big" ]]; then
  [[ -x "$subdivide" ]] ||
    fail "no subdivide tool at $subdivide (build it: cmake --build build --target subdivide)"
  begin_step "$subdivide --in $small --out $big --levels 2"
  "$subdivide" --in "$small" --out "$big" --levels 2
  end_step "wrote $big ($(du -h "$big" | cut -f1))"
fi
