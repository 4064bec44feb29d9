#!/usr/bin/env bash
# fishbone set-up: installs the Debian packages it needs (as root), builds with CMake, then
#   bash .ci/setup.sh example   runs the bundled example (no input files needed)
#   bash .ci/setup.sh test      builds and runs the whole test suite, then, when the build and the
#                               tests took under FISHBONE_FUZZ_WHEN_UNDER seconds (default 540, so
#                               that a clean run stays within 15 minutes on 2 cores), every fuzz
#                               target for FISHBONE_FUZZ_SECONDS (default 10) under ASan + UBSan
#   bash .ci/setup.sh asan      the same under AddressSanitizer + UndefinedBehaviorSanitizer
#   bash .ci/setup.sh fuzz [S]  every libFuzzer target of fuzz/ for S seconds (default 60) under
#                               ASan + UBSan, with Clang (docs/fuzzing.md); fails on a finding
set -euo pipefail
mode=${1:-test}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"

packages=(g++ cmake ninja-build ccache pkg-config libopenmesh-dev libeigen3-dev tao-pegtl-dev
          libfmt-dev catch2 libcli11-dev libstb-dev libedit-dev clang-format tmux vim)
fuzz_packages=(clang libclang-rt-14-dev)
if [ "$mode" = fuzz ]; then packages+=("${fuzz_packages[@]}"); fi
install_packages() {  # install_packages PACKAGES...: the Debian packages of the list that are missing
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "fishbone: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq "${missing[@]}"
  fi
}
install_packages "${packages[@]}"

fuzz_build() {  # the libFuzzer targets under ASan + UBSan, in build-fuzz/
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DFISHBONE_FUZZ=ON -DFISHBONE_BUILD_TESTS=OFF -DFISHBONE_BUILD_BENCH=OFF
}

jobs=$(nproc)
case "$mode" in
  example|test)
    cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
    cmake --build build -j "$jobs"
    ;;
  asan)
    cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFISHBONE_SANITIZE=ON \
      -DFISHBONE_BUILD_BENCH=OFF
    cmake --build build-asan -j "$jobs"
    ;;
  fuzz)
    fuzz_build
    ;;
  *) echo "usage: bash .ci/setup.sh example|test|asan|fuzz [seconds]" >&2; exit 2 ;;
esac

case "$mode" in
  example)
    bash examples/run-example.sh build/cli/fishbone out
    ;;
  test)
    # Every C++ file as the project's .clang-format lays it out (Debian bookworm's clang-format 14).
    if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
      git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format --dry-run --Werror
    fi
    ctest --test-dir build --output-on-failure -j "$jobs"
    # A short fuzz budget when it fits (docs/fuzzing.md); the replays of the seeds ran above.
    if ((SECONDS < ${FISHBONE_FUZZ_WHEN_UNDER:-540})); then
      install_packages "${fuzz_packages[@]}"
      fuzz_build
      bash fuzz/run.sh build-fuzz "${FISHBONE_FUZZ_SECONDS:-10}"
    else
      echo "fishbone: no fuzz budget (build and tests took ${SECONDS} s)"
    fi
    ;;
  asan)
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir build-asan --output-on-failure -j "$jobs"
    ;;
  fuzz)
    bash fuzz/run.sh build-fuzz "${2:-60}"
    ;;
esac
