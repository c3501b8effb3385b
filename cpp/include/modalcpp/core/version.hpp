#pragma once
// The single source of the version: CMake, scikit-build-core and modalcpp.__version__ read it.
#define MODALCPP_VERSION_MAJOR 0
#define MODALCPP_VERSION_MINOR 2
#define MODALCPP_VERSION_PATCH 0
#define MODALCPP_VERSION "0.2.0"

namespace modalcpp {
/// The library version, e.g. "0.2.0".
inline constexpr const char* version() { return MODALCPP_VERSION; }
}  // namespace modalcpp
