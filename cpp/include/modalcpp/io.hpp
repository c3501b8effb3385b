#pragma once
// modalcpp io module: fE model files: Matrix Market matrices and named-DOF maps.
#include "modalcpp/io/dof_map.hpp"
#include "modalcpp/io/matrix_market.hpp"
