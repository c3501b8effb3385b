#pragma once
// modalcpp modal module: modes and modal superposition: dense and sparse (band) eigen-
// solutions, the paper's initial-condition transforms and distances, closed-form free and
// forced responses.
#include "modalcpp/modal/band_limit.hpp"
#include "modalcpp/modal/initial_conditions.hpp"
#include "modalcpp/modal/modes.hpp"
#include "modalcpp/modal/response.hpp"
#include "modalcpp/modal/sparse_modes.hpp"
