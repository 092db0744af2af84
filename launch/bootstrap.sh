#!/usr/bin/env bash
# One bootstrap for every ./fais command: install what is missing from Debian's archive (as
# root; otherwise name the packages and the apt-get line), then configure and build
# incrementally. Sourced by ./fais; prints progress on stderr so command output stays clean.
set -euo pipefail

FAIS_ROOT=${FAIS_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
FAIS_BUILD_DIR=${FAIS_BUILD_DIR:-$FAIS_ROOT/build}

# Debian 12 packages. The toolchain (what each is for is in README.md, "Dependencies"):
FAIS_PACKAGES=(
  cmake ninja-build g++ pkg-config ccache
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libcgal-dev coinor-libipopt-dev libfann-dev
  libspdlog-dev catch2 libcli11-dev libpugixml-dev nlohmann-json3-dev libsqlite3-dev sqlite3 strace
  iproute2 tshark cyclonedds-dev cyclonedds-tools
)

fais_log() { printf '[fais] %s\n' "$*" >&2; }

fais_missing_packages() {
  local missing=() p
  for p in "${FAIS_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null | grep -qx installed; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] || printf '%s\n' "${missing[@]}"
}

fais_install() {
  local missing
  mapfile -t missing < <(fais_missing_packages)
  [ ${#missing[@]} -eq 0 ] && return 0
  local line="apt-get install -y --no-install-recommends ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    fais_log "missing Debian packages: ${missing[*]}"
    fais_log "install them as root:  sudo apt-get update && sudo $line"
    return 1
  fi
  fais_log "installing ${#missing[@]} missing Debian package(s): ${missing[*]}"
  local t0=$SECONDS
  DEBIAN_FRONTEND=noninteractive apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive $line -q >/dev/null
  fais_log "installed in $((SECONDS - t0)) s"
}

fais_build() {
  if [ ! -f "$FAIS_BUILD_DIR/build.ninja" ]; then
    fais_log "configuring $FAIS_BUILD_DIR"
    mkdir -p "$FAIS_BUILD_DIR"
    cmake -S "$FAIS_ROOT" -B "$FAIS_BUILD_DIR" -G Ninja ${FAIS_CMAKE_ARGS:-} >"$FAIS_BUILD_DIR/fais-configure.log" 2>&1 \
      || { cat "$FAIS_BUILD_DIR/fais-configure.log" >&2; fais_log "configure failed"; return 1; }
  elif [ -n "${FAIS_CMAKE_ARGS:-}" ]; then
    cmake "$FAIS_BUILD_DIR" ${FAIS_CMAKE_ARGS} >/dev/null
  fi
  fais_log "building (ninja -j$(nproc)) ..."
  local t0=$SECONDS
  # Ninja prints one progress line per step; keep the last one visible, the rest only on failure.
  if ! cmake --build "$FAIS_BUILD_DIR" -j"$(nproc)" >"$FAIS_BUILD_DIR/fais-build.log" 2>&1; then
    grep -E 'error|FAILED' -A3 "$FAIS_BUILD_DIR/fais-build.log" | head -60 >&2 || true
    fais_log "build failed; the full log is $FAIS_BUILD_DIR/fais-build.log"
    return 1
  fi
  fais_log "built in $((SECONDS - t0)) s"
}

fais_bootstrap() {
  fais_install
  fais_build
}
