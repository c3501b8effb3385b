#pragma once
// The single source of the version: CMake, scikit-build-core and modalcpp.__version__ read it.
#define MODALCPP_VERSION_MAJOR 0
#define MODALCPP_VERSION_MINOR 1
#define MODALCPP_VERSION_PATCH 0
#define MODALCPP_VERSION "0.1.0"

namespace modalcpp {
inline constexpr const char* version() { return MODALCPP_VERSION; }
}  // namespace modalcpp
