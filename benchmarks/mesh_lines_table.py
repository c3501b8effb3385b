"""Issue 25's measurements: does the moving contact on the discrete track see the mesh?

    python benchmarks/mesh_lines_table.py [--quick]

1. Static receptance under the load along one bay (241 positions, bay 10 of a 30-bay
   track) at 12, 24, 48 and 96 elements per bay against 192: the modal track's 0 Hz
   receptance (modes + residual, as the impact model sees it) on the coarse meshes, and
   the continuous beam's flexibility ``beam_static_flexibility`` (FE + element-interior
   correction) on every mesh; "before" is the FE model's ``static_flexibility`` (what the
   modal track with the residual band alone reproduces).
2. Level rail on the discrete track (30 bays, ``modal_track(5000)``, representative wheel,
   100 kN, RK4 at 2 us, 60 ms, force recorded every 10 us, ``ImpactResult.spectrum()``:
   Hann window, mean removed), at 40 and 30 m/s: the lines at V/d, V/le and 2 V/le, the rms
   above 2.5 kHz (sqrt(sum a^2 / 2) of the spectrum's lines), and every harmonic of V/d up
   to 5 kHz compared between 48 and 96 elements per bay and, up to 1 kHz, against "before"
   (the same modal track without the element-interior correction: the residual band only,
   which is the previous model bit for bit).
3. The default dipped joint (20 mrad, 120 km/h) on the default discrete track (60 bays, 48
   elements per bay, 5 kHz), RK4 at 1 us: the peak before and after.

``--quick`` skips the 192-element reference of the modal track and the 96-element level
rail runs. Times are wall times on a shared machine (the load average is printed).
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

import modalcpp as mc

W, DT, T_END = 1e5, 2e-6, 0.06


def band_only(t: mc.ModalTrack) -> mc.ModalTrack:
    """The same modal track without the element-interior correction (the previous model)."""
    return mc.ModalTrack(t.omega, t.damping, t.rail_shapes, t.element_length, t.shear_parameter,
                         t.excitation_origin, t.end_margin, t.residual_band)


def static_table(quick: bool) -> None:
    print("\n1. static receptance under the load along bay 10 (241 positions), "
          "max |c / c_192 - 1|")
    xs = 10 * 0.6 + 0.6 * np.linspace(0.0, 1.0, 241)
    ref_track = mc.DiscreteSupportTrack(bays=30, elements_per_bay=192)
    ref = np.array([ref_track.beam_static_flexibility(x) for x in xs])
    ref_fe = np.array([ref_track.static_flexibility(x) for x in xs])
    print(f"   192 el./bay: FE {ref_fe.min():.6e}..{ref_fe.max():.6e}, beam "
          f"{ref.min():.6e}..{ref.max():.6e} m/N")
    print("   el./bay | before (FE, = modal + band) | after: modal track 0 Hz | after: beam "
          "flexibility")
    for epb in (12, 24, 48, 96):
        tr = mc.DiscreteSupportTrack(bays=30, elements_per_bay=epb)
        fe = np.array([tr.static_flexibility(x) for x in xs])
        beam = np.array([tr.beam_static_flexibility(x) for x in xs])
        modal = "(skipped)"
        if not quick or epb <= 48:
            mt = tr.modal_track(5000.0)
            h0 = np.array([mt.receptance(0.0, x=x)[0].real for x in xs])
            modal = f"{np.abs(h0 / ref - 1).max() * 100:.2g} %"
        print(f"   {epb:7d} | {np.abs(fe / ref_fe - 1).max() * 100:.3g} % | {modal} | "
              f"{np.abs(beam / ref - 1).max() * 100:.2g} %")


def level_rail(track: mc.ModalTrack, speed: float):
    res = mc.ImpactModel(mc.ModalWheel.representative(), track, load=W, speed=speed).simulate(
        T_END, "rk4", dt=DT, output_dt=1e-5)
    return res.spectrum()


def line(f: np.ndarray, a: np.ndarray, fr: float) -> float:
    return float(a[int(round(fr / (f[1] - f[0])))]) if fr < f[-1] else float("nan")


def level_rail_table(quick: bool) -> None:
    print("\n2. level rail, 30 bays, modal_track(5000): lines (N)")
    meshes = (12, 24, 48) if quick else (12, 24, 48, 96)
    for speed in (40.0, 30.0):
        spectra = {}
        for epb in meshes:
            t0 = time.perf_counter()
            new = mc.DiscreteSupportTrack(bays=30, elements_per_bay=epb).modal_track(5000.0)
            le = new.element_length
            for name, trk in (("before", band_only(new)), ("after", new)):
                f, a = level_rail(trk, speed)
                spectra[(epb, name)] = (f, a)
                hf = f > 2500.0
                print(f"   {speed:.0f} m/s, {epb:3d} el./bay, {name:6s}: V/d {line(f, a, speed / 0.6):7.1f}"
                      f", V/le ({speed / le:.0f} Hz) {line(f, a, speed / le):7.1f}, 2 V/le "
                      f"{line(f, a, 2 * speed / le):7.1f}, rms > 2.5 kHz "
                      f"{np.sqrt(np.sum(a[hf] ** 2) / 2):6.1f}")
            print(f"      ({time.perf_counter() - t0:.1f} s)")
        fd = speed / 0.6
        harmonics = np.arange(1, int(5000.0 / fd) + 1) * fd
        f, a48 = spectra[(48, "after")]
        sleeper = line(f, a48, fd)
        if (96, "after") in spectra:
            a96 = spectra[(96, "after")][1]
            d = np.array([abs(line(f, a48, h) - line(f, a96, h)) for h in harmonics]) / sleeper
            k = int(np.argmax(d))
            print(f"   {speed:.0f} m/s: harmonics of V/d up to 5 kHz, 48 vs 96 el./bay (after): "
                  f"max {d.max() * 100:.2f} % of the sleeper-passing line (at {harmonics[k]:.0f} Hz)")
            a96b = spectra[(96, "before")][1]
            a48b = spectra[(48, "before")][1]
            d = np.array([abs(line(f, a48b, h) - line(f, a96b, h)) for h in harmonics]) / sleeper
            k = int(np.argmax(d))
            print(f"   {speed:.0f} m/s: the same before: max {d.max() * 100:.2f} % "
                  f"(at {harmonics[k]:.0f} Hz)")
        a48b = spectra[(48, "before")][1]
        low = harmonics[harmonics <= 1000.0]
        d = np.array([abs(line(f, a48, h) - line(f, a48b, h)) for h in low]) / sleeper
        print(f"   {speed:.0f} m/s: harmonics up to 1 kHz, after vs before (48 el./bay): max "
              f"{d.max() * 100:.3f} % of the sleeper-passing line")


def dipped_joint_table() -> None:
    print("\n3. default dipped joint on the default discrete track (RK4, 1 us)")
    new = mc.DiscreteSupportTrack().modal_track(5000.0)
    case = mc.ImpactCase()  # the default case, as `python -m modalcpp reproduce` runs it
    peaks = {}
    for name, trk in (("before", band_only(new)), ("after", new)):
        res = mc.ImpactModel(mc.ModalWheel.representative(), trk, mc.HertzContact(case.c_h),
                             case.excitation(), load=case.load, speed=case.speed).simulate(
            case.duration(), "rk4", dt=1e-6, output_dt=1e-6)
        peaks[name] = res.peak_force
        print(f"   {name}: peak {res.peak_force / 1e3:.3f} kN")
    print(f"   change {(peaks['after'] / peaks['before'] - 1) * 100:+.3f} % "
          f"({(peaks['after'] - peaks['before']) / 1e3:+.3f} kN)")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true")
    args = p.parse_args()
    print(f"load average {os.getloadavg()}")
    static_table(args.quick)
    level_rail_table(args.quick)
    dipped_joint_table()
    print(f"load average {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
