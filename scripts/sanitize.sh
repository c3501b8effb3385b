#!/usr/bin/env bash
# The C++ unit tests built with AddressSanitizer and UndefinedBehaviorSanitizer (the
# library as a unity build, MODALCPP_UNITY_BUILD: the same code in fewer, larger
# translation units, for a shorter clean build).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/build_env.sh"
build="$root/build/sanitize"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DMODALCPP_BUILD_TESTS=ON -DMODALCPP_INSTALL=OFF -DMODALCPP_UNITY_BUILD=ON \
  -DCMAKE_CXX_FLAGS="-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all" \
  >/dev/null
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
