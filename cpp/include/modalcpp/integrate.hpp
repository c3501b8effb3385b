#pragma once
// modalcpp integrate module: how models are integrated. The interface a model implements
// (ContactSystem), the RK4 and CVODE integrators that drive it, their settings, result
// (Trajectory) and statistics, and the RK4 stability limit.
#include "modalcpp/integrate/contact_system.hpp"
#include "modalcpp/integrate/integrators.hpp"
#include "modalcpp/integrate/rk4_stability.hpp"
#include "modalcpp/integrate/settings.hpp"
#include "modalcpp/integrate/solver_stats.hpp"
#include "modalcpp/integrate/trajectory.hpp"
