// The paper's Example 3 with the installed modalcpp: the representative wheel rolling over
// a 20 mrad parabolic dipped joint at 120 km/h on the UIC60 equivalent track, integrated
// with RK4 and with CVODE; prints the peak force of both and the CVODE statistics.
#include <cmath>
#include <cstdio>
#include <modalcpp/modalcpp.hpp>

int main() {
  using namespace modalcpp;
  const double speed = 120.0 / 3.6;
  const ImpactModel model(ModalWheel::representative(), TwoLayerTrack::uic60_medium(),
                          HertzContact(9.41e10), Excitation::dipped_joint(0.02, 0.5, 0.6),
                          1e5, speed, 0.0);
  const double t_end = 0.03;

  Rk4Options rk4;
  rk4.dt = 1e-6;
  const ImpactResult a = model.simulate_rk4(t_end, rk4);

  CvodeOptions cv;
  cv.rtol = 1e-10;
  const ImpactResult b = model.simulate_cvode(t_end, cv);

  std::printf("RK4   dt = 1e-6 s : peak %.3f N at %.5f ms (%ld steps, %.1f ms wall)\n",
              a.peak_force, a.peak_time * 1e3, a.stats.steps, a.stats.wall_time * 1e3);
  std::printf("CVODE BDF 1e-10   : peak %.3f N at %.5f ms (%ld steps, %ld rhs, %ld Jacobians, "
              "%ld breakpoint stops)\n",
              b.peak_force, b.peak_time * 1e3, b.stats.steps, b.stats.rhs_evaluations,
              b.stats.jacobian_evaluations, b.stats.breakpoint_stops);
  const double rel = std::abs(a.peak_force / b.peak_force - 1.0);
  std::printf("relative difference of the peaks: %.2e; contact losses: %zu\n", rel,
              a.contact_loss_intervals.size());

  // Bad input is an exception with the argument's name, never a crash.
  try {
    rk4.dt = -1.0;
    model.simulate_rk4(t_end, rk4);
  } catch (const InvalidArgument& e) {
    std::printf("as expected: %s\n", e.what());
  }
  return (rel < 1e-5 && a.peak_force > 2e5) ? 0 : 1;
}
