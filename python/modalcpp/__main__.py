"""Command line of modalcpp: ``python -m modalcpp COMMAND --help``.

  reproduce   the paper's figures (Examples 1-3), the large-model figures and summary.json
  impact      one wheel/rail impact case: figure, time history (CSV, NPZ), JSON summary
  accuracy    RK4 and CVODE accuracy studies of one case: tables, figures, a verdict
  modes       the band of modes of FE matrices (Matrix Market): table, NPZ, receptance plot
  sweep       a study of impact cases over a grid (threads, processes or Dask, resumable):
              results.csv and peak-force figures
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys

from .cases import JOINTS, PARAMETER_LABELS, ImpactCase


def _reproduce(args: argparse.Namespace) -> int:
    from .reproduce import reproduce

    summary = reproduce(args.out, method=args.method, fe_model=args.fe_model)
    for key in ("example1", "example2"):
        s = summary[key]
        print(f"{key}: omega = {', '.join(f'{w:.4f}' for w in s['omega'])} rad/s; "
              f"rms error first/last cycle of mode 1 = "
              f"{max(s['rms_error_first_cycle']):.3e} / {max(s['rms_error_last_cycle']):.3e} m")
    e3 = summary["example3"]
    print(f"example3: peak force {e3['peak_force_N'] / 1e3:.2f} kN at {e3['peak_time_s'] * 1e3:.3f} ms, "
          f"contact losses {len(e3['contact_loss_intervals_s'])}, RK4 vs CVODE peak "
          f"difference {e3['rk4_vs_cvode_peak_relative_difference']:.1e}")
    dt = summary["discrete_track"]
    print(f"discrete track: {dt['modes_up_to_5kHz']} modes up to 5 kHz, pinned-pinned "
          f"{dt['pinned_pinned_peak_hz']:.0f} Hz (estimate {dt['pinned_pinned_estimate_hz']:.0f} Hz), "
          f"dipped-joint peak {dt['dipped_joint_peak_force_N'] / 1e3:.2f} kN; level rail: " +
          ", ".join(f"{k}: line at {v['line_hz']:.1f} Hz (V/d {v['V_over_d_hz']:.1f} Hz)"
                    for k, v in dt["level_rail_lines"].items()))
    fe = summary["fe_wheel"]
    if "skipped" in fe:
        print(f"FE wheel: skipped ({fe['skipped']})")
    else:
        print("FE wheel loaded at the hub, max |f_c - W| by start: " +
              ", ".join(f"{k} {v / 1e3:.3g} kN" for k, v in fe["max_force_error_N"].items()))
    st = summary["study"]
    print(f"study: peak force (kN) at {', '.join(f'{v:g}' for v in st['grid']['speed_kmh'])} "
          "km/h: " + "; ".join(
              f"{a:g} mrad {', '.join(f'{p / 1e3:.0f}' for p in row)}"
              for a, row in zip(st["grid"]["angle_mrad"], st["peak_force_N"])))
    print(f"wrote figures and summary.json to {args.out}")
    return 0


def add_case_options(p: argparse.ArgumentParser) -> None:
    d = ImpactCase()
    g = p.add_argument_group("impact case (defaults: the paper's Example 3)")
    g.add_argument("--speed-kmh", type=float, default=d.speed_kmh, help="train speed, km/h (%(default)s)")
    g.add_argument("--joint", choices=JOINTS, default=d.joint, help="irregularity type (%(default)s)")
    g.add_argument("--angle-mrad", type=float, default=d.angle_mrad,
                   help="dipped joint: total dip angle, mrad (%(default)s)")
    g.add_argument("--half-length-mm", type=float, default=d.half_length_mm,
                   help="dipped joint: length bent down each side, mm (%(default)s)")
    g.add_argument("--shape", choices=("parabolic", "straight"), default=d.shape,
                   help="dipped joint shape (%(default)s)")
    g.add_argument("--height-mm", type=float, default=d.height_mm,
                   help="step joint: height, mm, + up (%(default)s)")
    g.add_argument("--width-mm", type=float, default=d.width_mm, help="gap joint: width, mm (%(default)s)")
    g.add_argument("--flat-length-mm", type=float, default=d.flat_length_mm,
                   help="wheel flat: chord length, mm (%(default)s)")
    g.add_argument("--rounded", action="store_true", help="wheel flat: worn (cosine) shape")
    g.add_argument("--position-mm", type=float, default=None,
                   help="joint position along the rail, mm (default: half-length + 100 mm)")
    g.add_argument("--load", type=float, default=d.load, help="static wheel load, N (%(default)s)")
    g.add_argument("--c-h", type=float, default=d.c_h, help="Hertz constant, N/m^1.5 (%(default)s)")
    g.add_argument("--track", choices=("uic60_medium", "lumped"), default=d.track,
                   help="track model (%(default)s)")
    g.add_argument("--t-end", type=float, default=None,
                   help="simulated time, s (default: until the wheel is 0.4 m past the joint)")
    add_renamed_options(p, {"--half-length": "--half-length-mm", "--position": "--position-mm"})


class _Renamed(argparse.Action):
    """An option renamed in 0.2.0: one clear line naming the new one (and, without this,
    argparse would take the old spelling as an abbreviation of the new one, in the new
    option's unit)."""

    def __init__(self, option_strings, dest, new: str, **kwargs):
        self.new = new
        super().__init__(option_strings, dest, nargs="?", help=argparse.SUPPRESS, **kwargs)

    def __call__(self, parser, namespace, values, option_string=None):
        parser.error(f"{option_string}: renamed to {self.new}")


def add_renamed_options(p: argparse.ArgumentParser, renames: dict[str, str]) -> None:
    """Old option -> new option (with its unit or meaning): refused, naming the new one."""
    for old, new in renames.items():
        p.add_argument(old, action=_Renamed, new=new, dest=f"_renamed_{old.strip('-')}",
                       default=None)


def case_from_args(args: argparse.Namespace) -> ImpactCase:
    return ImpactCase(speed_kmh=args.speed_kmh, joint=args.joint, angle_mrad=args.angle_mrad,
                      half_length_mm=args.half_length_mm, shape=args.shape,
                      height_mm=args.height_mm, width_mm=args.width_mm,
                      flat_length_mm=args.flat_length_mm, rounded=args.rounded,
                      position_mm=args.position_mm, load=args.load, c_h=args.c_h,
                      track=args.track, t_end=args.t_end)


def _impact(args: argparse.Namespace) -> int:
    from . import figures

    case = case_from_args(args)
    model = case.model()
    kw = {"output_dt": args.output_dt}
    if args.accuracy is not None:  # the step / tolerance is chosen: --dt / --rtol unused
        kw["accuracy"] = args.accuracy
        if args.method == "cvode":
            kw["variant"] = args.variant
    elif args.method == "rk4":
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
    if res.error_estimate is not None:
        print(f"estimated force-history error {res.error_estimate:.2e} of the peak "
              f"(target {args.accuracy:g})")
    print(f"wrote {', '.join(p.name for p in paths.values())}, impact_force.png to {out}")
    return 0


def _accuracy(args: argparse.Namespace) -> int:
    from . import accuracy

    case = case_from_args(args)
    model = case.model()
    t_end = case.duration()
    out = pathlib.Path(args.out)
    reference = accuracy.make_reference(model, t_end, args.output_dt, rtol=args.reference_rtol)
    conv = accuracy.convergence_study(model, t_end, args.dts, reference=reference,
                                      accuracy=args.accuracy)
    tols = [accuracy.tolerance_study(model, t_end, args.rtols, variant=v, reference=reference)
            for v in args.variants]
    wp = accuracy.work_precision(model, t_end, args.dts, args.rtols, variants=args.variants,
                                 reference=reference)
    paths = accuracy.write_tables(out, conv, tols, wp)
    accuracy.work_precision_figure(wp, out / "work_precision.png")
    accuracy.convergence_figure(conv, out / "convergence.png")
    print(f"reference: {reference.description}; its estimated peak-force error "
          f"{reference.estimated_peak_force_error:.1e}")
    print(f"{'RK4 dt (s)':>12} {'peak err':>10} {'max err':>10} {'order':>6} {'rhs evals':>10}")
    for r in conv.rows:
        print(f"{r.dt:>12.3g} {r.peak_force_error:>10.2e} {r.max_force_error:>10.2e} "
              f"{r.observed_order:>6.2f} {r.rhs_evaluations:>10d}")
    for st in tols:
        print(f"{st.method + ' rtol':>12} {'peak err':>10} {'err/rtol':>10} {'rhs evals':>10}")
        for r in st.rows:
            print(f"{r.rtol:>12.0e} {r.peak_force_error:>10.2e} {r.peak_error_ratio:>10.2e} "
                  f"{r.rhs_evaluations:>10d}")
    print(conv.verdict)
    rec = wp.recommend(args.accuracy)
    print(rec.text)
    rows = _target_runs(model, t_end, args, reference)
    accuracy._write_csv(out / "target_runs.csv", rows)
    print(f"wrote {', '.join(sorted(paths))}, target_runs.csv, work_precision.png, "
          f"convergence.png to {out}")
    return 0


def _target_runs(model, t_end: float, args: argparse.Namespace, reference) -> list[dict]:
    """recommend(model, --accuracy): simulate(accuracy=--accuracy) with RK4 and each CVODE
    variant on the study's grid; the chosen setting, the estimate, the error against the
    study's reference, the cost."""
    from . import accuracy

    rec = accuracy.recommend(model, args.accuracy, t_end=t_end, output_dt=args.output_dt,
                             variants=args.variants)
    print(f"simulate(accuracy={args.accuracy:g}) (force-history target, estimate checked "
          f"against the reference):")
    rows = []
    for run in rec.target_runs:
        true = accuracy.compare(reference.result, run.result).force.max_rel
        setting = f"dt={run.dt:.3g} s" if run.method == "rk4" else f"rtol={run.rtol:.3g}"
        print(f"  {run.method:>11} {setting:>15}: estimate {run.error_estimate:.2e}, "
              f"error vs reference {true:.2e}, {run.rhs_evaluations} rhs evaluations in "
              f"{len(run.trials)} runs, {run.wall_time * 1e3:.1f} ms")
        rows.append({"method": run.method, "reached": True, "dt": run.dt, "rtol": run.rtol,
                     "error_estimate": run.error_estimate, "error_vs_reference": true,
                     "runs": len(run.trials), "rhs_evaluations": run.rhs_evaluations,
                     "wall_time": run.wall_time, "message": run.description})
    for failure in rec.failures:
        print(f"  {failure}")
        rows.append({"method": failure.split(":", 1)[0], "reached": False, "dt": None,
                     "rtol": None, "error_estimate": None, "error_vs_reference": None,
                     "runs": None, "rhs_evaluations": None, "wall_time": None,
                     "message": failure})
    print(rec.text)
    return rows


def _modes(args: argparse.Namespace) -> int:
    import numpy as np

    from .fe_io import read_dof_map, read_matrix_market, resolve_dofs
    from .sparse_modes import solve_sparse_modes

    M = read_matrix_market(args.mass)
    K = read_matrix_market(args.stiffness)
    dofs = read_dof_map(args.dofs) if args.dofs else None
    dof = None
    if args.dof is not None:
        idx = resolve_dofs(args.dof, dofs, n=M.shape[0], name="--dof")
        if idx.size != 1:
            raise ValueError(f"--dof: {args.dof!r} names {idx.size} DOFs; give a single DOF")
        dof = int(idx[0])
    if args.damping < 0:
        raise ValueError(f"--damping: must be non-negative, got {args.damping}")
    if args.max_frequency_hz is not None and not args.max_frequency_hz > 0:
        raise ValueError(f"--max-frequency-hz: must be positive, got {args.max_frequency_hz}")
    w = args.max_frequency_hz
    modes = solve_sparse_modes(M, K, count=args.count, max_frequency_hz=w)
    r = modes.report
    print(f"{M.shape[0]} DOFs; {modes.count} modes "
          + (f"up to {args.max_frequency_hz:g} Hz" if w is not None else f"(the lowest {args.count})")
          + f"; Sturm count {r.sturm_count}; {r.attempts} attempt(s), {r.factorizations} "
          f"factorisations; max residual {r.max_residual:.1e}, max |P^T M P - I| "
          f"{r.max_orthogonality_error:.1e}")
    print(f"{'mode':>5} {'f (Hz)':>14} {'rigid':>6} {'residual':>10}")
    for k, (f, rig, res) in enumerate(zip(modes.frequency_hz, modes.is_rigid, modes.residuals)):
        print(f"{k:>5} {f:>14.6g} {'yes' if rig else '':>6} {res:>10.1e}")
    print("solver log:")
    for line in r.log.strip().splitlines():
        print(f"  {line}")
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    np.savez(out / "modes.npz", omega=modes.omega, frequency_hz=modes.frequency_hz,
             shapes=modes.shapes, is_rigid=modes.is_rigid, residuals=modes.residuals)
    written = ["modes.npz"]
    if dof is not None and modes.count > 0:
        f_top = args.max_frequency_hz or 1.2 * modes.frequency_hz.max()
        flex = modes.frequency_hz[~modes.is_rigid]
        f_low = 0.1 * flex.min() if flex.size else f_top / 1000
        f = np.geomspace(min(f_low, f_top / 100), f_top, 2000)
        H = modes.receptance(f, dof, dof, damping=args.damping)
        np.savetxt(out / "receptance.csv", np.column_stack([f, np.abs(H), np.angle(H, deg=True)]),
                   delimiter=",", header="f_hz,abs_m_per_N,phase_deg", comments="")
        written.append("receptance.csv")
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib is not installed: skipped the receptance plot (the values are "
                  "in receptance.csv)")
        else:
            fig, ax = plt.subplots(figsize=(7, 4))
            ax.loglog(f, np.abs(H))
            ax.set_xlabel("frequency (Hz)")
            ax.set_ylabel("|receptance| (m/N)")
            ax.set_title(f"point receptance at DOF {args.dof} ({modes.count} modes, "
                         f"damping {args.damping:g})")
            ax.grid(True, which="both", alpha=0.3)
            fig.tight_layout()
            fig.savefig(out / "receptance.png", dpi=120)
            plt.close(fig)
            written.append("receptance.png")
    print(f"wrote {', '.join(written)} to {out}")
    return 0


def parse_values(text: str, name: str) -> list[float]:
    """A swept parameter's values: ``start:stop:count`` (equally spaced, both ends
    included), ``a,b,c`` or one number."""
    import numpy as np

    try:
        if ":" in text:
            parts = text.split(":")
            if len(parts) != 3:
                raise ValueError("give start:stop:count")
            count = int(parts[2])
            if count < 1:
                raise ValueError("count must be >= 1")
            return np.linspace(float(parts[0]), float(parts[1]), count).tolist()
        return [float(v) for v in text.split(",")]
    except ValueError as e:
        raise ValueError(f"{name}: {text!r} is not start:stop:count, a,b,c or a number ({e})") \
            from None


class _Renamed(argparse.Action):
    """A renamed option: refused with an error that names the new spelling."""

    def __init__(self, option_strings, dest, new: str, **kwargs) -> None:
        super().__init__(option_strings, dest, nargs="?", **kwargs)
        self.new = new

    def __call__(self, parser, namespace, values, option_string=None) -> None:
        parser.error(f"{option_string}: renamed to {self.new}")


class _SweptValues(argparse.Action):
    """Stores the values and remembers the order in which the parameters were given."""

    def __call__(self, parser, namespace, values, option_string=None):
        try:
            setattr(namespace, self.dest, parse_values(values, option_string))
        except ValueError as e:
            parser.error(str(e))
        order = [k for k in (namespace.swept_order or []) if k != self.dest]
        namespace.swept_order = order + [self.dest]


def _sweep(args: argparse.Namespace) -> int:
    import itertools

    from . import figures
    from .sweep import sweep

    out = pathlib.Path(args.out)
    names = args.swept_order or []
    grid = {k: getattr(args, k) for k in names}
    base = ImpactCase(joint=args.joint, shape=args.shape, rounded=args.rounded,
                      track=args.track, t_end=args.t_end)
    options = {"output_dt": args.output_dt} if args.output_dt is not None else {}
    if args.method == "rk4":
        options["dt"] = args.dt
    else:
        options.update(variant=args.variant, rtol=args.rtol)
    client = pool = None
    if args.scheduler is not None:
        try:
            from distributed import Client
        except ImportError:
            raise ValueError("--scheduler: needs dask.distributed: pip install "
                             "'modalcpp[dask]'") from None
        client = executor = Client(args.scheduler)
    elif args.processes is not None:
        if args.processes < 1:
            raise ValueError(f"--processes: must be >= 1, got {args.processes}")
        import concurrent.futures
        import multiprocessing

        # spawn: fresh interpreters, not forks of this one (its BLAS and other threads)
        pool = executor = concurrent.futures.ProcessPoolExecutor(
            args.processes, mp_context=multiprocessing.get_context("spawn"))
    elif args.threads < 1:
        raise ValueError(f"--threads: must be >= 1, got {args.threads}")
    else:
        executor = None if args.threads == 1 else args.threads
    try:
        table = sweep(base, grid, t_end=None, method=args.method, executor=executor,
                      store=out / "store", progress=not args.quiet, **options)
    finally:
        if client is not None:
            client.close()
        if pool is not None:
            pool.shutdown()
    written = ["results.csv"]
    table.to_csv(out / "results.csv", index=False)
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        pass
    else:
        table.to_parquet(out / "results.parquet", index=False)
        written.append("results.parquet")
    varied = [k for k in names if len(set(grid[k])) > 1]
    pairs = list(itertools.combinations(varied, 2)) or [(k, None) for k in varied]
    for x, by in pairs:
        name = f"peak_force_vs_{x}" + (f"_by_{by}.png" if by else ".png")
        figures.sweep_figure(table, x, by, out / name, PARAMETER_LABELS)
        written.append(name)
    failed = int((table.status != "ok").sum())
    print(f"{len(table)} cases: {table.attrs['computed']} computed, "
          f"{len(table) - table.attrs['computed']} from the store, {failed} failed")
    if failed:
        first = table[table.status != "ok"].iloc[0]
        print(f"first failure: {first.error}")
    print(f"wrote {', '.join(written)} to {out} (store: {out / 'store'})")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m modalcpp", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    rep = sub.add_parser("reproduce", help="write the paper's figures and summary.json")
    rep.add_argument("--out", default="out", help="output directory (%(default)s)")
    rep.add_argument("--method", choices=("rk4", "cvode"), default="rk4",
                     help="integrator drawn in fig7 (both are run and compared) (%(default)s)")
    rep.add_argument("--fe-model", default="examples/models/disc_wheel",
                     help="FE wheel model folder for fig10 (skipped if absent) (%(default)s)")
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
    s.add_argument("--accuracy", type=float, default=None,
                   help="target for the force history (max |F - F_true| / peak): chooses "
                        "and checks the RK4 step or CVODE tolerance (--dt, --rtol unused) "
                        "and reports the error estimate")
    imp.add_argument("--out", default="out/impact", help="output directory")
    imp.set_defaults(func=_impact)

    acc = sub.add_parser("accuracy", help="RK4/CVODE accuracy studies of one impact case",
                         formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    add_case_options(acc)
    a = acc.add_argument_group("studies")
    a.add_argument("--dts", type=float, nargs="+", default=[1.6e-5, 8e-6, 4e-6, 2e-6, 1e-6],
                   help="RK4 steps, s, strictly decreasing")
    a.add_argument("--rtols", type=float, nargs="+",
                   default=[1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10], help="CVODE tolerances")
    a.add_argument("--variants", nargs="+", choices=("bdf", "adams"), default=["bdf", "adams"])
    a.add_argument("--target", action=_Renamed, new="--accuracy", help=argparse.SUPPRESS)
    a.add_argument("--accuracy", type=float, default=1e-4,
                   help="requested relative accuracy: of the peak force for the verdict on "
                        "the studies, of the force history for simulate(accuracy=...) runs")
    a.add_argument("--reference-rtol", type=float, default=1e-12,
                   help="CVODE BDF tolerance of the reference run")
    a.add_argument("--output-dt", type=float, default=1.6e-5,
                   help="common output grid, s (a multiple of every dt)")
    acc.add_argument("--out", default="out/accuracy", help="output directory")
    acc.set_defaults(func=_accuracy)

    mod = sub.add_parser("modes", help="band of modes of FE matrices (Matrix Market files)",
                         formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    mod.add_argument("mass", help="mass matrix M, Matrix Market .mtx (kg)")
    mod.add_argument("stiffness", help="stiffness matrix K, Matrix Market .mtx (N/m)")
    band = mod.add_mutually_exclusive_group(required=True)
    band.add_argument("--max-frequency-hz", type=float, default=None,
                      help="all modes up to this frequency, Hz")
    band.add_argument("--count", type=int, default=None, help="the lowest COUNT modes")
    mod.add_argument("--dofs", default=None, help="named-DOF map, .json or .csv")
    mod.add_argument("--dof", default=None,
                     help="DOF (name from --dofs, or 0-based index) for the point receptance")
    mod.add_argument("--damping", type=float, default=0.02,
                     help="modal damping ratio of the receptance, -")
    mod.add_argument("--out", default="out/modes", help="output directory")
    mod.set_defaults(func=_modes)

    swp = sub.add_parser(
        "sweep", help="a study over a grid of impact cases (threads, processes or Dask, "
                      "resumable)",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
        description="Every combination of the given parameter values (start:stop:count, "
                    "a,b,c or one number; the others keep the Example 3 defaults), each case "
                    "until the wheel is 0.4 m past the joint unless --t-end. Cases are kept "
                    "in OUT/store as they finish: rerun the same command to resume. Writes "
                    "results.csv (and results.parquet with pyarrow) and one figure per pair "
                    "of swept parameters: peak force against the first, one line per value "
                    "of the second.")
    swp.set_defaults(func=_sweep, swept_order=None)
    g = swp.add_argument_group("swept parameters (start:stop:count, a,b,c or one number)")
    for field, label in PARAMETER_LABELS.items():
        g.add_argument("--" + field.replace("_", "-"), dest=field, action=_SweptValues,
                       metavar="VALUES", help=label)
    d = ImpactCase()
    c = swp.add_argument_group("fixed case options")
    c.add_argument("--joint", choices=JOINTS, default=d.joint, help="irregularity type")
    c.add_argument("--shape", choices=("parabolic", "straight"), default=d.shape,
                   help="dipped joint shape")
    c.add_argument("--rounded", action="store_true", help="wheel flat: worn (cosine) shape")
    c.add_argument("--track", choices=("uic60_medium", "lumped"), default=d.track,
                   help="track model")
    c.add_argument("--t-end", type=float, default=None,
                   help="simulated time of every case, s (default: each case until the wheel "
                        "is 0.4 m past the joint)")
    s = swp.add_argument_group("integrator")
    s.add_argument("--method", choices=("rk4", "cvode"), default="rk4")
    s.add_argument("--dt", type=float, default=1e-6, help="RK4 step, s")
    s.add_argument("--variant", choices=("bdf", "adams"), default="bdf", help="CVODE method")
    s.add_argument("--rtol", type=float, default=1e-8, help="CVODE relative tolerance")
    s.add_argument("--output-dt", type=float, default=None,
                   help="output interval, s (default: dt for RK4, 1e-5 s for CVODE)")
    r = swp.add_argument_group("where the cases run")
    w = r.add_mutually_exclusive_group()
    w.add_argument("--threads", type=int, default=1,
                   help="threads in this process (the integrators release the GIL)")
    w.add_argument("--processes", type=int, default=None, metavar="N",
                   help="a pool of N worker processes on this machine")
    w.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="a Dask scheduler, e.g. tcp://10.0.0.5:8786 (pip install "
                        "'modalcpp[dask]')")
    add_renamed_options(swp, {
        "--workers": "--threads (threads in this process; --processes N for worker "
                     "processes, --scheduler for Dask)",
        "--half-length": "--half-length-mm", "--position": "--position-mm"})
    swp.add_argument("--quiet", action="store_true", help="no progress bar")
    swp.add_argument("--out", default="out/sweep", help="output directory (and its store)")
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
