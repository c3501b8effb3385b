#pragma once
// modalcpp impact module: what the wheel/rail impact models are (the paper's Example 3;
// several wheels on one track): state, right-hand side, Jacobian, quiet start, stability
// limit and results. How they are integrated is the integrate module's.
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/impact/multi_wheel_model.hpp"
#include "modalcpp/impact/impact_result.hpp"
#include "modalcpp/impact/quiet_start.hpp"
