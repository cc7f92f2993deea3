#!/usr/bin/env bash
# Shared by scripts/run and scripts/test: install missing Debian packages, configure, build.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"

# Every Debian 12 package the build, the editor and the test suite need.
PACKAGES=(
  cmake ninja-build g++ pkg-config ccache git clang-format
  qt6-base-dev libqt6opengl6-dev qt6-svg-dev qt6-charts-dev
  libvtk9-dev libeigen3-dev libbullet-dev libhidapi-dev libsuitesparse-dev
  libassimp-dev assimp-utils libspnav-dev python3 libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-foundation-dev
  libocct-modeling-data-dev libocct-ocaf-dev lib3mf-dev libdxflib-dev libtinygltf-dev
  xvfb xauth libgl1-mesa-dri fonts-dejavu-core fontconfig
)

# ensure_packages [EXTRA...]: PACKAGES plus the extra ones a script needs (scripts/fuzz: clang).
ensure_packages() {
  local missing=()
  for p in "${PACKAGES[@]}" "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "==> installing missing Debian packages: ${missing[*]}"
  local SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null; then SUDO="sudo"; else
      echo "error: packages missing (${missing[*]}) and not root; install them with apt-get" >&2
      exit 1
    fi
  fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# The C++ sources the formatting rules (.clang-format) apply to.
source_files() {
  find "$ROOT"/sweep "$ROOT"/model "$ROOT"/physics "$ROOT"/input "$ROOT"/interchange "$ROOT"/views \
       "$ROOT"/app "$ROOT"/tests \( -name '*.cpp' -o -name '*.h' \) -print0
}

# check_format: fails (with the files named) when a source file is not as clang-format would write
# it; ./scripts/format rewrites them.
check_format() {
  local bad
  bad=$(source_files | xargs -0 clang-format --dry-run --Werror 2>&1 | grep -oE '^[^:]+\.(cpp|h)' | sort -u || true)
  if [ -n "$bad" ]; then
    echo "error: these files are not formatted (run ./scripts/format):" >&2
    echo "$bad" | sed "s|^$ROOT/|  |" >&2
    return 1
  fi
  echo "==> formatting: every source file is as .clang-format says"
}

configure_and_build() {
  local extra=("$@")
  export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
  # Paths relative to the checkout: a fresh clone elsewhere still hits the cache.
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}"
  # -j2: the project's machines have 2 cores; VTK-heavy units need memory too.
  cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${extra[@]}" >/dev/null
  cmake --build "$BUILD_DIR" -j "${JOBS:-$(nproc)}"
}
