#!/usr/bin/env bash
# One-step set-up for a fresh Debian 12 machine.
#   bash tools/bootstrap.sh main   install what is missing, build, run the paper's elongation case
#   bash tools/bootstrap.sh test   install what is missing, build, run the whole suite under ctest
#                                  (the doctest executables and, beside them, the Python module's pytest)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="${KINSPH_BUILD_DIR:-$here/build}"
packages=(build-essential cmake libeigen3-dev libtbb-dev libbenchmark-dev doctest-dev
          libtomlplusplus-dev nlohmann-json3-dev libcli11-dev gnuplot-nox
          python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib  # the Python module (python/)
          clang libclang-rt-14-dev libomp-14-dev  # fuzzing and sanitizer builds (.ci/run, docs/robustness.md)
          libopenmpi-dev openmpi-bin)             # the optional MPI layer (-DKINSPH_MPI=ON, core/mpi)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "kinsph: installing ${missing[*]}" >&2
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
  fi
}

configure_and_build() {
  # KINSPH_CMAKE_ARGS: extra configure options, e.g. "-DKINSPH_MPI=ON" (as .ci/run sets).
  # shellcheck disable=SC2086
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release ${KINSPH_CMAKE_ARGS:-} "$@"
  cmake --build "$build" -j"$(nproc)"
}

case "${1:-}" in
  main)
    install_missing
    configure_and_build
    "$build/kinsph" run
    ;;
  test)
    install_missing
    configure_and_build
    cd "$build"
    OMP_NUM_THREADS=2 ctest --output-on-failure -j1
    ;;
  *)
    echo "usage: bash tools/bootstrap.sh main|test" >&2
    exit 2
    ;;
esac
