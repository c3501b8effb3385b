#!/usr/bin/env bash
# The whole test suite: pytest, the C++ unit tests (ctest) and the installed-package
# consumer in examples/cpp.   bash scripts/test.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh" test
jobs="$(nproc 2>/dev/null || echo 2)"
build="$MODALCPP_ROOT/build/cpp"
prefix="$MODALCPP_ROOT/build/prefix"

echo "== [${SECONDS} s] pytest"
(cd "$MODALCPP_ROOT" && "$PY" -m pytest -q -p no:cacheprovider)

echo "== [${SECONDS} s] C++ library and unit tests (ctest)"
cmake -S "$MODALCPP_ROOT" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMODALCPP_BUILD_TESTS=ON \
  -DCMAKE_INSTALL_PREFIX="$prefix" >/dev/null
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs"

echo "== [${SECONDS} s] install into $prefix and build the consumer project examples/cpp against it"
rm -rf "$prefix"
cmake --install "$build" >/dev/null
cmake -S "$MODALCPP_ROOT/examples/cpp" -B "$build-consumer" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$build-consumer" -j "$jobs"
ctest --test-dir "$build-consumer" --output-on-failure
