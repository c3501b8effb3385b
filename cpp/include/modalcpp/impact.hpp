#pragma once
// modalcpp impact module: the wheel/rail impact model (the paper's Example 3), its RK4 and
// CVODE integrators and their result.
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/impact/impact_result.hpp"
#include "modalcpp/impact/quiet_start.hpp"
