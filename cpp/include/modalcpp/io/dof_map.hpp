#pragma once
// Named DOFs of an FE model (which index is the contact point, the hub, ...).
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace modalcpp {

// Named DOFs: name -> DOF indices (0-based). CSV with a header line "name,dof" and one
// row per (name, index); a name may repeat (a group, e.g. the hub nodes).
using DofMap = std::map<std::string, std::vector<Eigen::Index>>;
/// Read a DOF map (name, index) from a CSV file.
DofMap read_dof_map_csv(const std::string& path);
/// Write a DOF map (name, index) to a CSV file.
void write_dof_map_csv(const std::string& path, const DofMap& dofs);

}  // namespace modalcpp
