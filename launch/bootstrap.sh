#!/usr/bin/env bash
# One bootstrap for every ./fais command: install what is missing from Debian's archive (as
# root; otherwise name the packages and the apt-get line), then configure and build
# incrementally. Sourced by ./fais; prints progress on stderr so command output stays clean.
set -euo pipefail

FAIS_ROOT=${FAIS_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
FAIS_BUILD_DIR=${FAIS_BUILD_DIR:-$FAIS_ROOT/build}

# Debian 12 packages (what each is for is in README.md, "Dependencies"), by what needs them: each
# command installs only its own, so a first `./fais run` does not wait for a browser, a packet
# analyser and another DDS (on a fresh Debian 12 those were 103 s of a 172 s install, issue 25).
# What a run needs: the toolchain and every library the processes link.
FAIS_RUN_PACKAGES=(
  cmake ninja-build g++ pkg-config ccache
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libcgal-dev coinor-libipopt-dev libfann-dev libglpk-dev
  libspdlog-dev catch2 libcli11-dev libpugixml-dev nlohmann-json3-dev libsqlite3-dev
)
# `fais view`: the page's bundler and its server (npm is added by fais_missing_packages).
FAIS_VIEW_PACKAGES=(libcpp-httplib-dev nodejs)
# `fais eval`: the plots.
FAIS_EVAL_PACKAGES=(gnuplot-nox)
# `fais test`: all of the above, the record's CLI, the network tests' tools, another DDS vendor
# and the browser.
FAIS_TEST_PACKAGES=(
  "${FAIS_RUN_PACKAGES[@]}" "${FAIS_VIEW_PACKAGES[@]}" "${FAIS_EVAL_PACKAGES[@]}"
  sqlite3 strace iproute2 tshark cyclonedds-dev cyclonedds-tools chromium
)
# The packages of the command being run (fais_packages_for sets it); all by default.
FAIS_PACKAGES=("${FAIS_TEST_PACKAGES[@]}")

fais_log() { printf '[fais] %s\n' "$*" >&2; }

fais_missing_packages() {
  local missing=() p
  # One dpkg-query for all of them: one per package cost 0.65 s on every command (issue 25).
  local -A state=()
  local name status
  while read -r name status; do [ "${state[$name]:-}" = installed ] || state[$name]=$status; done \
    < <(dpkg-query -W -f='${Package} ${db:Status-Status}\n' "${FAIS_PACKAGES[@]}" 2>/dev/null || true)
  for p in "${FAIS_PACKAGES[@]}"; do
    [ "${state[$p]:-}" = installed ] || missing+=("$p")
  done
  # npm comes with a nodejs from elsewhere (NodeSource's conflicts with Debian's npm): ask for
  # Debian's only when there is none, and only with nodejs.
  if [[ " ${FAIS_PACKAGES[*]} " == *" nodejs "* ]]; then command -v npm >/dev/null 2>&1 || missing+=(npm); fi
  [ ${#missing[@]} -eq 0 ] || printf '%s\n' "${missing[@]}"
}

# A tty gets one line rewritten in place; a pipe or file gets a few whole lines, so logs stay clean.
fais_progress() {
  if [ -t 2 ]; then printf '\r\033[K[fais] %s' "$*" >&2; else printf '[fais] %s\n' "$*" >&2; fi
}
fais_progress_end() { if [ -t 2 ]; then printf '\n' >&2; fi; FAIS_PROGRESS_TENTH=-1; }

# fais_progress_at PERCENT TEXT: every step on a tty, the first step of each tenth when piped.
FAIS_PROGRESS_TENTH=-1
fais_progress_at() {
  if [ -t 2 ] || [ $(($1 / 10)) -ne "$FAIS_PROGRESS_TENTH" ]; then
    FAIS_PROGRESS_TENTH=$(($1 / 10))
    fais_progress "$2"
  fi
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
  local t0=$SECONDS log=${TMPDIR:-/tmp}/fais-apt.$$.log
  fais_progress "apt-get update ..."
  if ! DEBIAN_FRONTEND=noninteractive apt-get update -q >"$log" 2>&1; then
    fais_progress_end; cat "$log" >&2; fais_log "apt-get update failed"; return 1
  fi
  # apt's machine-readable status (APT::Status-Fd) says which package it is at and how far along;
  # its human output goes to the log, shown only on failure.
  local kind pkg pct desc
  while IFS=: read -r kind pkg pct desc; do
    case "$kind" in
      dlstatus|pmstatus) ;;
      *) continue ;;
    esac
    pct=${pct%%.*}
    fais_progress_at "$pct" "installing: ${pct}% ($([ "$kind" = dlstatus ] && echo downloading || echo "$desc"), $((SECONDS - t0)) s)"
  done < <(DEBIAN_FRONTEND=noninteractive $line -q -o APT::Status-Fd=3 3>&1 >>"$log" 2>&1 || true)
  fais_progress_end
  # Whatever apt's exit, the packages are there or not.
  if [ -n "$(fais_missing_packages)" ]; then
    tail -40 "$log" >&2; fais_log "installing failed; the full log is $log"; return 1
  fi
  rm -f "$log"
  fais_log "installed in $((SECONDS - t0)) s"
}

# A part CMake skipped for want of its tools (fais_part_skipped in cmake/FaisHelpers.cmake) whose
# tools are there now, by our install or anyone else's: the build must be configured again.
fais_skipped_parts_ready() {
  local test
  for test in "$FAIS_BUILD_DIR"/fais-skipped/*.sh; do
    [ -f "$test" ] || continue
    if bash "$test" >/dev/null 2>&1; then return 0; fi
  done
  return 1
}

# Builds the given targets (default: everything). Each command builds only what it runs, so a
# first `./fais run` does not wait for the tests, the bench or the spy.
fais_build() {
  if [ ! -f "$FAIS_BUILD_DIR/build.ninja" ]; then
    fais_log "configuring $FAIS_BUILD_DIR"
    mkdir -p "$FAIS_BUILD_DIR"
    cmake -S "$FAIS_ROOT" -B "$FAIS_BUILD_DIR" -G Ninja ${FAIS_CMAKE_ARGS:-} >"$FAIS_BUILD_DIR/fais-configure.log" 2>&1 \
      || { cat "$FAIS_BUILD_DIR/fais-configure.log" >&2; fais_log "configure failed"; return 1; }
  elif [ -n "${FAIS_CMAKE_ARGS:-}" ] || fais_skipped_parts_ready; then
    cmake "$FAIS_BUILD_DIR" ${FAIS_CMAKE_ARGS:-} >"$FAIS_BUILD_DIR/fais-configure.log" 2>&1 \
      || { cat "$FAIS_BUILD_DIR/fais-configure.log" >&2; fais_log "configure failed"; return 1; }
  fi
  local targets=("$@") t0=$SECONDS
  # Nothing to do is the common case: ask ninja first, so a second run prints nothing and starts at once.
  if ninja -C "$FAIS_BUILD_DIR" -n "${targets[@]}" 2>/dev/null | grep -q '^ninja: no work to do'; then
    return 0
  fi
  local what=${targets[*]:-everything}
  fais_log "building $what (ninja -j$(nproc)) ..."
  # ninja's own count of steps done and to do, with the time so far (NINJA_STATUS); the full output
  # goes to the log, shown only on failure.
  local log="$FAIS_BUILD_DIR/fais-build.log" status done total rest
  : >"$log"
  while IFS= read -r status; do
    printf '%s\n' "$status" >>"$log"
    [[ $status =~ ^\[([0-9]+)/([0-9]+)\]\ (.*)$ ]] || continue
    done=${BASH_REMATCH[1]} total=${BASH_REMATCH[2]} rest=${BASH_REMATCH[3]}
    rest=${rest##* }
    fais_progress_at $((100 * done / total)) "building: $done/$total steps, $((SECONDS - t0)) s (${rest##*/})"
  done < <(NINJA_STATUS='[%f/%t] ' cmake --build "$FAIS_BUILD_DIR" -j"$(nproc)" ${targets[@]:+--target "${targets[@]}"} 2>&1; echo "fais-build-exit $?")
  fais_progress_end
  if ! tail -1 "$log" | grep -qx 'fais-build-exit 0'; then
    grep -E 'error|FAILED' -A3 "$log" | head -60 >&2 || true
    fais_log "build failed; the full log is $log"
    return 1
  fi
  fais_log "built in $((SECONDS - t0)) s"
}

# The viewer's npm packages and its browser tests ask for a Node.js release (viewer/package.json's
# "engines"); an older one fails inside npm or a test with a message about some package. Say it here,
# naming what was found and what is needed. Debian 12's nodejs is 18, which they support.
fais_check_node() {
  local need found
  need=$(sed -n 's/.*"node": *">=\([0-9]*\)".*/\1/p' "$FAIS_ROOT/viewer/package.json" | head -1)
  command -v node >/dev/null 2>&1 || { fais_log "no Node.js found (Debian: apt-get install nodejs npm)"; return 1; }
  found=$(node -p 'process.versions.node' 2>/dev/null || echo unknown)
  if [ -n "$need" ] && [ "${found%%.*}" != unknown ] && [ "${found%%.*}" -lt "$need" ]; then
    fais_log "Node.js $found at $(command -v node) is too old: the viewer's packages and browser tests need Node.js $need or newer"
    fais_log "(viewer/package.json \"engines\"); Debian 12's nodejs (18) is enough: apt-get install nodejs npm"
    return 1
  fi
}

# Chooses the packages of one ./fais command: test, view and eval have their own; every other
# command (run, map, firesim, bench, ...) needs what a run needs.
fais_packages_for() {
  case "$1" in
    test) FAIS_PACKAGES=("${FAIS_TEST_PACKAGES[@]}") ;;
    view) FAIS_PACKAGES=("${FAIS_RUN_PACKAGES[@]}" "${FAIS_VIEW_PACKAGES[@]}") ;;
    eval) FAIS_PACKAGES=("${FAIS_RUN_PACKAGES[@]}" "${FAIS_EVAL_PACKAGES[@]}") ;;
    *) FAIS_PACKAGES=("${FAIS_RUN_PACKAGES[@]}") ;;
  esac
}

# Installs what is missing and builds the given targets (default: everything).
fais_bootstrap() {
  fais_install
  fais_build "$@"
}
