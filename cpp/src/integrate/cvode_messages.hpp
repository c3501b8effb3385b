#pragma once
// Internal to modalcpp: CVODE's flags in words, what to change for each, the statistics
// of a CVODE segment (cvode_driver.cpp). Not installed.
#include <string>

#include "modalcpp/integrate/solver_stats.hpp"

namespace modalcpp::detail {

// CVODE's name of a return flag ("CV_TOO_MUCH_WORK"), or "CVODE flag <n>".
std::string cvode_flag_name(long flag);
// What to change after a failure with `flag` (the end of the error message).
std::string cvode_advice(int flag, long max_num_steps);
// Adds the counters of the current CVODE segment (they restart at every CVodeReInit).
void add_cvode_segment_stats(void* cvode, SolverStats& stats);

}  // namespace modalcpp::detail
