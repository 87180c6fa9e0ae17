#!/usr/bin/env bash
# The project's one entry point on a fresh Debian machine (run as root):
#   scripts/setup.sh run    install what is missing, build, run the main job
#   scripts/setup.sh test   install what is missing, build, run the whole test suite
#                           (release and sanitizer builds)
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-}
case "$mode" in run|test) ;; *) echo "usage: scripts/setup.sh run|test" >&2; exit 2 ;; esac

packages=(
  build-essential cmake ninja-build pkg-config
  ccache                   # a copy of the tree rebuilt by the scaffold and tutorial tests compiles only what differs
  libeigen3-dev libboost-dev libcli11-dev catch2 libfmt-dev nlohmann-json3-dev
  libbenchmark-dev
  libtomlplusplus-dev      # scenario files (toolkit/harness)
  clang                    # tests/fuzz: the deck parser's libFuzzer target
  libsqlite3-dev           # the Monte Carlo campaign database (toolkit/montecarlo)
  openmpi-bin libopenmpi-dev  # MPI campaigns, mpirun -n K sharp montecarlo (toolkit/montecarlo/mpi.cpp)
  chromium-headless-shell  # tests/report: the HTML report is checked in a real browser
  jq                       # scripts/trajectory-tolerances.sh reads sharp compare's JSON
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "installing: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

build() {
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$(nproc)"
}

install_missing
case "$mode" in
  run)
    build release
    ./build/release/toolkit/cli/sharp compare examples/attitude-hold.toml --out build/report
    ;;
  test)
    build release
    ctest --preset release
    build sanitize
    ctest --preset sanitize
    ;;
esac
