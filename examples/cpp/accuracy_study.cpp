// CVODE-versus-RK4 accuracy checks on the default impact case: a 20 mrad parabolic
// dipped joint (half length 0.5 m) at 120 km/h, representative wheel, UIC60 track with
// medium pads, 100 kN static load.
//
//   accuracy_study [t_end_ms]      (default 30 ms)
//
// Prints an RK4 convergence study against a tight CVODE BDF reference, CVODE tolerance
// studies (BDF and Adams) and work/precision data against one common RK4 reference,
// which RK4 step / CVODE tolerance reach 1e-3, 1e-4 and 1e-6 relative peak-force
// accuracy at the lowest cost, a BDF tolerance study with a 100x tighter atol, and
// runs to accuracy targets 1e-3, 1e-4, 1e-6 (simulate_to_accuracy: the setting chosen,
// its error estimate, its error against the common reference, the cost).
// Exit status 0 when the RK4 study converged.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <modalcpp/accuracy.hpp>
#include <modalcpp/contact.hpp>
#include <modalcpp/excitation.hpp>
#include <modalcpp/impact.hpp>
#include <modalcpp/track.hpp>
#include <modalcpp/wheel.hpp>

namespace acc = modalcpp::accuracy;
using modalcpp::CvodeVariant;

namespace {

void print_notes(const std::vector<std::string>& notes) {
  for (const std::string& n : notes) std::printf("  note: %s\n", n.c_str());
}

void print_tolerance(const acc::ToleranceStudy& t) {
  std::printf("\nCVODE tolerance study (%s), reference %s\n", t.method.c_str(),
              t.reference.description.c_str());
  std::printf("  %8s %11s %8s %11s %8s %7s %6s %5s %9s\n", "rtol", "peak err", "/rtol",
              "max err", "/rtol", "steps", "rhs", "jac", "wall ms");
  for (const acc::ToleranceRow& r : t.rows) {
    if (r.failed) {
      std::printf("  %8.0e failed: %s\n", r.rtol, r.failure.c_str());
      continue;
    }
    std::printf("  %8.0e %11.3e %8.3g %11.3e %8.3g %7ld %6ld %5ld %9.2f\n", r.rtol,
                r.peak_force_error, r.peak_error_ratio, r.max_force_error, r.max_error_ratio,
                r.steps, r.rhs_evaluations, r.jacobian_evaluations, r.wall_time * 1e3);
  }
  std::printf("  verdict: %s\n", t.verdict.c_str());
  print_notes(t.notes);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const double t_end = (argc > 1 ? std::atof(argv[1]) : 30.0) * 1e-3;
    const modalcpp::ImpactModel model(
        modalcpp::ModalWheel::representative(), modalcpp::TwoLayerTrack::uic60_medium(),
        modalcpp::HertzContact(9.41e10),
        modalcpp::Excitation::dipped_joint(0.02, 0.5, 0.51235), 1e5, 120.0 / 3.6);
    std::printf("dipped joint 20 mrad, L = 0.5 m at x = 0.51235 m, 120 km/h, t_end = %g ms\n",
                t_end * 1e3);

    // 1. RK4 convergence against an independent CVODE BDF reference (rtol 1e-12).
    const acc::ConvergenceStudy cs =
        acc::convergence_study(model, t_end, {1.6e-5, 8e-6, 4e-6, 2e-6, 1e-6});
    std::printf("\nRK4 convergence study, reference %s (%.0f ms)\n",
                cs.reference.description.c_str(), cs.reference.wall_time * 1e3);
    std::printf("  %8s %11s %11s %11s %7s %7s %8s %9s\n", "dt (s)", "peak err", "max err",
                "rms err", "order", "p(peak)", "rhs", "wall ms");
    for (const acc::ConvergenceRow& r : cs.rows) {
      std::printf("  %8.2e %11.3e %11.3e %11.3e %7.2f %7.2f %8ld %9.2f\n", r.dt,
                  r.peak_force_error, r.max_force_error, r.rms_force_error, r.observed_order,
                  r.observed_order_peak, r.rhs_evaluations, r.wall_time * 1e3);
    }
    std::printf("  verdict: %s\n", cs.verdict.c_str());
    print_notes(cs.notes);

    // 2. Work / precision against ONE common reference (RK4, self-checked).
    const acc::WorkPrecision wp = acc::work_precision(
        model, t_end, {3.2e-5, 1.6e-5, 8e-6, 4e-6, 2e-6, 1e-6, 5e-7},
        {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10}, {CvodeVariant::bdf, CvodeVariant::adams});
    std::printf("\nwork / precision, reference %s: est. peak err %.2e, max err %.2e (%.0f ms)\n",
                wp.reference.description.c_str(), wp.reference.estimated_peak_force_error,
                wp.reference.estimated_max_force_error, wp.reference.wall_time * 1e3);
    std::printf("  %-24s %11s %11s %9s %9s %9s\n", "run", "peak err", "max err", "rhs", "jac",
                "wall ms");
    for (const acc::WorkPrecisionPoint& p : wp.points) {
      if (p.failed) {
        std::printf("  %-24s failed: %s\n", p.label.c_str(), p.failure.c_str());
        continue;
      }
      std::printf("  %-24s %11.3e %11.3e %9ld %9ld %9.2f\n", p.label.c_str(),
                  p.peak_force_error, p.max_force_error, p.rhs_evaluations,
                  p.jacobian_evaluations, p.wall_time * 1e3);
    }
    print_notes(wp.notes);
    std::printf("\nrecommendations (cost = rhs evaluations):\n");
    for (double target : {1e-3, 1e-4, 1e-6}) {
      std::printf("  %s\n", wp.recommend(target).text.c_str());
    }
    std::printf("recommendations (cost = wall time):\n");
    for (double target : {1e-3, 1e-4, 1e-6}) {
      std::printf("  %s\n", wp.recommend(target, acc::CostMeasure::wall_time).text.c_str());
    }

    // 3. CVODE tolerance studies on the same reference (its grid is reused).
    for (CvodeVariant v : {CvodeVariant::bdf, CvodeVariant::adams}) {
      print_tolerance(acc::tolerance_study(model, t_end, {1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10},
                                           v, wp.reference));
    }
    // The default atol, not rtol, limits CVODE on this model: 100x tighter atol.
    acc::ToleranceOptions tight_atol;
    tight_atol.atol_scale = 1e-2;
    std::printf("\n(atol = default_atol(rtol) * 0.01)");
    print_tolerance(acc::tolerance_study(model, t_end, {1e-6, 1e-7, 1e-8, 1e-9}, CvodeVariant::bdf,
                                         wp.reference, tight_atol));

    // 4. One run to a target each, with its error estimate (run_to_accuracy), on the
    // common reference's grid, against that reference.
    std::printf("\nruns to an accuracy target (force history, grid %.3g s):\n", wp.output_dt);
    for (double target : {1e-3, 1e-4, 1e-6}) {
      for (acc::TargetMethod method : {acc::TargetMethod::rk4, acc::TargetMethod::cvode}) {
        acc::AccuracyTarget t;
        t.accuracy = target;
        t.method = method;
        t.output_dt = wp.output_dt;
        const acc::TargetRun run = acc::run_to_accuracy(model, t_end, t);
        const double err = acc::compare(wp.reference.result, run.result).force.max_rel;
        std::printf("  target %.0e: %-48s; error vs reference %.2e, %ld rhs in %zu runs\n",
                    target, run.description.substr(0, run.description.find(" (")).c_str(), err,
                    run.rhs_evaluations, run.trials.size());
      }
    }
    return cs.converged ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "accuracy_study: %s\n", e.what());
    return 2;
  }
}
