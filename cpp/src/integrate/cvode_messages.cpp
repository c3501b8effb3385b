// CVODE's flags in words and its statistics (cvode_messages.hpp).
#include "integrate/cvode_messages.hpp"

#include <cvode/cvode.h>

#include <cstdlib>
#include <sstream>

namespace modalcpp::detail {

std::string cvode_flag_name(long flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string s = name ? name : ("CVODE flag " + std::to_string(flag));
  std::free(name);
  return s;
}

std::string cvode_advice(int flag, long max_num_steps) {
  std::ostringstream s;
  switch (flag) {
    case CV_TOO_MUCH_WORK:
      s << "raise max_num_steps (it counts steps per output interval, or between stops when "
           "every step is recorded; currently "
        << max_num_steps << ")";
      break;
    case CV_TOO_MUCH_ACC:
      s << "loosen rtol / atol (more accuracy than double precision allows was asked for)";
      break;
    case CV_ERR_FAILURE:
    case CV_CONV_FAILURE:
      s << "check the model (units, stiffness, a non-finite input) or try the other "
           "variant (bdf / adams) or a looser rtol";
      break;
    case CV_TOO_CLOSE:
      s << "use a larger output_dt or t_end";
      break;
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR:
    case CV_RTFUNC_FAIL:
    case CV_LSETUP_FAIL:
    case CV_LSOLVE_FAIL:
      s << "the right-hand side, root function or linear solver failed: check that the "
           "model inputs are finite";
      break;
    default:
      s << "check the options (rtol, atol, max_order, output_dt) and the model inputs";
  }
  return s.str();
}

void add_cvode_segment_stats(void* mem, SolverStats& st) {
  long nsteps = 0, nfevals = 0, nlinsetups = 0, netfails = 0;
  int qlast = 0, qcur = 0;
  sunrealtype hinused = 0, hlast = 0, hcur = 0, tcur = 0;
  if (CVodeGetIntegratorStats(mem, &nsteps, &nfevals, &nlinsetups, &netfails, &qlast, &qcur,
                              &hinused, &hlast, &hcur, &tcur) == CV_SUCCESS) {
    st.steps += nsteps;
    st.rhs_evaluations += nfevals;
    st.error_test_failures += netfails;
    if (nsteps > 0) {
      st.last_order = qlast;
      st.last_step = hlast;
    }
  }
  long nniters = 0, nncfails = 0;
  if (CVodeGetNonlinSolvStats(mem, &nniters, &nncfails) == CV_SUCCESS) {
    st.nonlinear_iterations += nniters;
    st.nonlinear_convergence_failures += nncfails;
  }
  long nje = 0, nfels = 0;
  if (CVodeGetNumJacEvals(mem, &nje) == CV_SUCCESS) st.jacobian_evaluations += nje;
  if (CVodeGetNumLinRhsEvals(mem, &nfels) == CV_SUCCESS) st.rhs_evaluations += nfels;
}

}  // namespace modalcpp::detail
