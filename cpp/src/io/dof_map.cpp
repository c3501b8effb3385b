#include "modalcpp/io/dof_map.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "io/text_parsing.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

using detail::text::fail_at;
using detail::text::lower;
using detail::text::parse_index;

DofMap read_dof_map_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) check::fail("path", "cannot open '" + path + "' for reading");
  std::string line;
  long number = 0;
  bool header = false;
  DofMap map;
  const auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t\r");
    const auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  while (std::getline(in, line)) {
    ++number;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    const auto comma = line.find(',');
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos) {
      fail_at(path, number, "expected 'name,dof' (two comma-separated fields), got '" + line + "'");
    }
    const std::string name = trim(line.substr(0, comma)), dof = trim(line.substr(comma + 1));
    if (!header) {
      if (lower(name) != "name" || lower(dof) != "dof") {
        fail_at(path, number, "expected the header line 'name,dof', got '" + line + "'");
      }
      header = true;
      continue;
    }
    long long index = 0;
    if (name.empty()) fail_at(path, number, "empty DOF name");
    if (!parse_index(dof, index)) {
      fail_at(path, number, "DOF index '" + dof + "' is not a non-negative integer (0-based)");
    }
    map[name].push_back(static_cast<Eigen::Index>(index));
  }
  if (!header) fail_at(path, number + 1, "no header line 'name,dof' found");
  return map;
}

void write_dof_map_csv(const std::string& path, const DofMap& dofs) {
  for (const auto& [name, indices] : dofs) {
    if (name.empty() || name.find_first_of(",\n\r#") != std::string::npos ||
        std::isspace(static_cast<unsigned char>(name.front())) ||
        std::isspace(static_cast<unsigned char>(name.back()))) {
      check::fail("dofs", "name '" + name + "' must be non-empty without commas, newlines, "
                          "'#' or leading/trailing blanks");
    }
    for (Eigen::Index i : indices) {
      if (i < 0) check::fail("dofs", "index " + std::to_string(i) + " of '" + name + "' is negative");
    }
  }
  std::ofstream out(path);
  if (!out) check::fail("path", "cannot open '" + path + "' for writing");
  out << "name,dof\n";
  for (const auto& [name, indices] : dofs) {
    for (Eigen::Index i : indices) out << name << "," << i << "\n";
  }
  if (!out) check::fail("path", "writing '" + path + "' failed");
}

}  // namespace modalcpp
