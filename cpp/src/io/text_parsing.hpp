#pragma once
// Internal to modalcpp: the line and number parsing shared by the Matrix Market and DOF-map
// readers. Not installed.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "modalcpp/core/errors.hpp"

namespace modalcpp::detail::text {

// InvalidArgument "path:LINE: what".
[[noreturn]] inline void fail_at(const std::string& path, long line, const std::string& what) {
  throw InvalidArgument(path + ":" + std::to_string(line) + ": " + what);
}

inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

inline bool blank(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); });
}

// Whitespace-separated words.
inline std::vector<std::string> split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

// A finite double filling the whole string.
inline bool parse_double(const std::string& s, double& out) {
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && errno != ERANGE && std::isfinite(out);
}

// A non-negative decimal integer filling the whole string.
inline bool parse_index(const std::string& s, long long& out) {
  if (s.empty() || !std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); })) {
    return false;
  }
  errno = 0;
  out = std::strtoll(s.c_str(), nullptr, 10);
  return errno != ERANGE;
}

}  // namespace modalcpp::detail::text
