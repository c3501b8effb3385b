#pragma once
// modalcpp impact module: the wheel/rail impact model (the paper's Example 3), its RK4 and
// CVODE integrators, their result and the RK4 stability limit.
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/impact/multi_wheel_model.hpp"
#include "modalcpp/impact/impact_result.hpp"
#include "modalcpp/impact/quiet_start.hpp"
#include "modalcpp/impact/rk4_stability.hpp"
