#pragma once
// modalcpp core module: constants, errors, argument checks, the ranges of validity of the
// physical parameters, the version and build information, the sparse matrix type and the
// paper's small example systems.
#include "modalcpp/core/build_info.hpp"
#include "modalcpp/core/constants.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/examples.hpp"
#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/sparse_matrix.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/version.hpp"
