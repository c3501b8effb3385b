"""Command line of modalcpp: ``python -m modalcpp COMMAND --help``.

  reproduce   the paper's figures (Examples 1-3) and summary.json
  impact      one wheel/rail impact case: figure, time history (CSV, NPZ), JSON summary
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys

from .cases import JOINTS, ImpactCase


def _reproduce(args: argparse.Namespace) -> int:
    from .reproduce import reproduce

    summary = reproduce(args.out, method=args.method)
    for key in ("example1", "example2"):
        s = summary[key]
        print(f"{key}: omega = {', '.join(f'{w:.4f}' for w in s['omega'])} rad/s; "
              f"rms error first/last cycle of mode 1 = "
              f"{max(s['rms_error_first_cycle']):.3e} / {max(s['rms_error_last_cycle']):.3e} m")
    e3 = summary["example3"]
    print(f"example3: peak force {e3['peak_force_N'] / 1e3:.2f} kN at {e3['peak_time_s'] * 1e3:.3f} ms, "
          f"contact losses {len(e3['contact_loss_intervals_s'])}, RK4 vs CVODE peak "
          f"difference {e3['rk4_vs_cvode_peak_relative_difference']:.1e}")
    print(f"wrote figures and summary.json to {args.out}")
    return 0


def add_case_options(p: argparse.ArgumentParser) -> None:
    d = ImpactCase()
    g = p.add_argument_group("impact case (defaults: the paper's Example 3)")
    g.add_argument("--speed-kmh", type=float, default=d.speed_kmh, help="train speed, km/h (%(default)s)")
    g.add_argument("--joint", choices=JOINTS, default=d.joint, help="irregularity type (%(default)s)")
    g.add_argument("--angle-mrad", type=float, default=d.angle_mrad,
                   help="dipped joint: total dip angle, mrad (%(default)s)")
    g.add_argument("--half-length", type=float, default=d.half_length,
                   help="dipped joint: length bent down each side, m (%(default)s)")
    g.add_argument("--shape", choices=("parabolic", "straight"), default=d.shape,
                   help="dipped joint shape (%(default)s)")
    g.add_argument("--height-mm", type=float, default=d.height_mm,
                   help="step joint: height, mm, + up (%(default)s)")
    g.add_argument("--width-mm", type=float, default=d.width_mm, help="gap joint: width, mm (%(default)s)")
    g.add_argument("--flat-length-mm", type=float, default=d.flat_length_mm,
                   help="wheel flat: chord length, mm (%(default)s)")
    g.add_argument("--rounded", action="store_true", help="wheel flat: worn (cosine) shape")
    g.add_argument("--position", type=float, default=None,
                   help="joint position along the rail, m (default: half-length + 0.1 m)")
    g.add_argument("--load", type=float, default=d.load, help="static wheel load, N (%(default)s)")
    g.add_argument("--c-h", type=float, default=d.c_h, help="Hertz constant, N/m^1.5 (%(default)s)")
    g.add_argument("--track", choices=("uic60_medium", "lumped"), default=d.track,
                   help="track model (%(default)s)")
    g.add_argument("--t-end", type=float, default=None,
                   help="simulated time, s (default: until the wheel is 0.4 m past the joint)")


def case_from_args(args: argparse.Namespace) -> ImpactCase:
    return ImpactCase(speed_kmh=args.speed_kmh, joint=args.joint, angle_mrad=args.angle_mrad,
                      half_length=args.half_length, shape=args.shape, height_mm=args.height_mm,
                      width_mm=args.width_mm, flat_length_mm=args.flat_length_mm,
                      rounded=args.rounded, position=args.position, load=args.load, c_h=args.c_h,
                      track=args.track, t_end=args.t_end)


def _impact(args: argparse.Namespace) -> int:
    from . import figures

    case = case_from_args(args)
    model = case.model()
    kw = {"output_dt": args.output_dt}
    if args.method == "rk4":
        kw["dt"] = args.dt
    else:
        kw.update(variant=args.variant, rtol=args.rtol)
    res = model.simulate(case.duration(), args.method, **kw)
    out = pathlib.Path(args.out)
    paths = res.save(out)
    summary = json.loads(paths["json"].read_text())
    summary["case"] = case.as_dict()
    paths["json"].write_text(json.dumps(summary, indent=2))
    figures.impact_force_figure(res, out / "impact_force.png",
                                f"{case.joint} at {case.speed_kmh:g} km/h ({res.stats.method})")
    print(f"peak force {res.peak_force:.1f} N at {res.peak_time * 1e3:.4f} ms "
          f"({res.peak_force / case.load:.3f} x static load); "
          f"contact losses: {len(res.contact_loss_intervals)}; {res.stats.method}, "
          f"{res.stats.steps} steps, {res.stats.rhs_evaluations} rhs evaluations")
    print(f"wrote {', '.join(p.name for p in paths.values())}, impact_force.png to {out}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m modalcpp", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    rep = sub.add_parser("reproduce", help="write the paper's figures and summary.json")
    rep.add_argument("--out", default="out", help="output directory (%(default)s)")
    rep.add_argument("--method", choices=("rk4", "cvode"), default="rk4",
                     help="integrator drawn in fig7 (both are run and compared) (%(default)s)")
    rep.set_defaults(func=_reproduce)

    imp = sub.add_parser("impact", help="simulate one wheel/rail impact case",
                         formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    add_case_options(imp)
    s = imp.add_argument_group("integrator")
    s.add_argument("--method", choices=("rk4", "cvode"), default="rk4")
    s.add_argument("--dt", type=float, default=1e-6, help="RK4 step, s")
    s.add_argument("--variant", choices=("bdf", "adams"), default="bdf", help="CVODE method")
    s.add_argument("--rtol", type=float, default=1e-8, help="CVODE relative tolerance")
    s.add_argument("--output-dt", type=float, default=1e-6, help="output interval, s")
    imp.add_argument("--out", default="out/impact", help="output directory")
    imp.set_defaults(func=_impact)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, TypeError) as exc:  # bad input: one clear line, no traceback
        parser.exit(2, f"error: {exc}\n")


if __name__ == "__main__":
    sys.exit(main())
