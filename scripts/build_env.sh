# Sourced by the build scripts: compile through ccache when it is installed (setup.sh
# installs it), with the cache under build/ccache. The wheel, the Release ctest build and
# the other-Debian SUNDIALS check compile mostly the same translation units, so in one CI
# run only the first compiles them (the sanitizer build has flags of its own).
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_DIR="${CCACHE_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build/ccache}"
  export CCACHE_NOHASHDIR=1   # the same sources built in different build dirs share entries
  export CMAKE_CXX_COMPILER_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}"
  export CMAKE_C_COMPILER_LAUNCHER="${CMAKE_C_COMPILER_LAUNCHER:-ccache}"
  # One compiler name for every build: ccache keys on it, and CMake's Makefile builds
  # would pick /usr/bin/c++ where scikit-build-core's Ninja build picks g++.
  if [ -z "${CXX:-}" ] && command -v g++ >/dev/null 2>&1; then export CXX=g++; fi
  if [ -z "${CC:-}" ] && command -v gcc >/dev/null 2>&1; then export CC=gcc; fi
fi
