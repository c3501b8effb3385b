"""Independent numpy/scipy reference of the modal-wheel / two-layer-track impact model.

Written from the physics (paper section 3.3; Hertz contact after K.L. Johnson, Contact
Mechanics, 1985; the wheel-centre trajectory over a joint as in T.X. Wu, D.J. Thompson,
J. Sound Vib. 267 (2003) 485-496),
without reading or importing the C++ engine, so that it can serve as an independent
check of it and as the scipy/numpy side of a benchmark.

Sign convention: vertical displacements positive DOWN; a rail profile ``z`` positive
UP; the excitation ``r`` positive when the wheel centre must go down (a dip).

Model
-----
* Modal wheel, modes n = 0..M-1 (mode 0 rigid, ``omega[0] == 0``)::

      y_n'' + 2 zeta_n omega_n y_n' + omega_n**2 y_n = phi_n (W - f_c),   x_w = sum phi_n y_n

* Track: any linear state space ``x_t' = A x_t + B f_c``, ``x_r = C . x_t`` (``f_c`` pushes
  the rail down).  ``two_layer_track`` (rail mass on pad over sleeper mass on ballast,
  states ``[x_r, v_r, x_s, v_s]``) and ``lumped_track`` (one mass, spring, damper).
* Hertz contact: ``f_c = c_h * delta**1.5`` if ``delta > 0`` else 0,
  ``delta = x_w - x_r - r(x)``; the wheel is at ``x = start + speed * t``.
* Excitation ``r(x)``: ``level_rail()``, ``sinusoid(A, wavelength)`` (given directly as r),
  or the wheel-centre trajectory ``r = R - h`` with
  ``h(x) = max_{|xi-x|<=R} z(xi) + sqrt(R**2 - (x-xi)**2)`` of a rail profile
  (``parabolic_dip_trajectory``, ``v_dip_trajectory``, or ``EnvelopeTrajectory`` for any
  ``Profile``).  The envelope is computed by brute force: the profile is sampled on a
  dense grid, piece by piece (pieces split at the profile's breakpoints), the best sample
  in the window is found for every evaluation point and refined on the continuous
  profile by a vectorised bisection on the sign of d/dxi of the window function (or a
  golden-section search when the profile gives no ``dz``), to rounding level (~1e-16 m).  The result is stored as a
  cubic Hermite interpolant (scipy ``CubicHermiteSpline``, slopes from the envelope
  theorem ``dr/dx = (x - xi*) / sqrt(R**2 - (x - xi*)**2)``) on a grid of spacing ``dx``
  with extra nodes where the contact point crosses a profile breakpoint, and split at
  every kink of r (a concave vertex of the profile, e.g. the dip bottom), where the two
  one-sided slopes are kept.  Kink positions are ``excitation.kinks``.
* Initial state (static equilibrium at t = 0): ``f_c = W``, ``delta0 = (W/c_h)**(2/3)``,
  track at its static deflection under W (``A x_t0 = -B W``; for the two-layer track
  ``x_s0 = W/k_b``, ``x_r0 = x_s0 + W/k_p``), ``x_w0 = x_r0 + r(start) + delta0``,
  ``y_0 = x_w0 / phi_0``, flexible ``y_n = 0``, velocities 0 except the rigid mode velocity
  giving ``x_w' = speed * r'(start)``.

State vector: ``s = [y (M), y' (M), x_t (n_t)]``; the system is
``s' = A s + g W + h f_c(cvec . s - r)`` (see ``assemble``).

API
---
``default_wheel() -> Wheel(omega, phi, zeta)`` (representative wheel, 600 kg rigid mode +
12 flexible radial modes 1.15-4.95 kHz; NOT measured data).
``two_layer_track(m_r, k_p, c_p, m_s, k_b, c_b) -> Track(A, B, C)``;
``lumped_track(mass, stiffness, damping) -> Track(A, B, C)``;
``track_receptance(track, omega)``, ``wheel_receptance(wheel, omega)``.
``parabolic_dip_trajectory(total_angle, half_length, position, R)``,
``v_dip_trajectory(...)``, ``sinusoid(amplitude, wavelength)``, ``level_rail()``:
objects with ``r(x)``, ``slope(x)`` (vectorised), ``r_scalar(x)`` (fast scalar) and
``kinks`` (tuple of x positions where r' jumps).
``simulate(t_end, method="rk4"|"RK45"|"DOP853"|"LSODA"|"BDF"|"Radau", dt=1e-6, rtol=1e-8,
atol=None, speed=120/3.6, start=0.0, excitation=None (default: 20 mrad parabolic dip, half
length 0.5 m, at 0.6 m), track=None (two-layer default), wheel=None (default_wheel()),
load=1e5, c_h=9.41e10, t_eval=None, max_step=1e-4, state0=None) -> dict`` with keys
``time, force, wheel (x_w), rail (x_r), r, delta, state, nfev, wall_time, method,
contact_lost (any delta <= 0 on the output grid), min_force, peak_force, peak_time (largest
output sample), peak_force_refined, peak_time_refined (parabola through the top 3 samples),
kink_times`` (+ ``njev, nlu`` for scipy methods).
  - ``rk4``: classical RK4 at fixed step ``t_end / round(t_end/dt)``; a step containing a
    kink time of the excitation is split into two RK4 sub-steps at the kink; output at
    every step (``t_eval`` must then lie on the step grid).
  - scipy methods: ``solve_ivp`` restarted at every kink time, dense output evaluated at
    ``t_eval`` (default: the same grid as rk4 with step ``dt``); analytic Jacobian for
    the implicit methods; per-state ``atol`` (default scaled from ``rtol``).
``rk4(t_end, dt=1e-6, **kw) -> (t, f_c, x_w, x_r, r)``.
``peak(t, f) -> (t_peak, f_peak)`` parabola-refined maximum of a sampled signal.
Running ``python3 reference_impact.py`` prints a default-case report.
"""
from __future__ import annotations

import bisect
import math
import time as _time
from collections import namedtuple

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicHermiteSpline
from scipy.optimize import brentq

__all__ = [
    "W_DEFAULT", "C_H_DEFAULT", "R_WHEEL", "SPEED_DEFAULT",
    "Wheel", "Track", "default_wheel", "two_layer_track", "lumped_track",
    "track_static", "track_receptance", "wheel_receptance",
    "Profile", "ParabolicDipProfile", "VDipProfile", "EnvelopeTrajectory",
    "parabolic_dip_trajectory", "v_dip_trajectory", "sinusoid", "level_rail",
    "Sinusoid", "LevelRail", "default_excitation",
    "assemble", "initial_state", "simulate", "rk4", "peak",
]

W_DEFAULT = 1.0e5          # N, static wheel load
C_H_DEFAULT = 9.41e10      # N/m^1.5, Hertz constant
R_WHEEL = 0.46             # m, wheel rolling radius
SPEED_DEFAULT = 120.0 / 3.6  # m/s

Wheel = namedtuple("Wheel", "omega phi zeta")
Track = namedtuple("Track", "A B C")

# --------------------------------------------------------------------------- wheel
_FLEX_F_HZ = np.array([1150, 1560, 1980, 2380, 2700, 3050, 3390, 3700, 4010, 4320, 4640, 4950],
                      dtype=float)
_FLEX_MASS = np.array([320, 250, 180, 140, 220, 120, 160, 110, 200, 130, 170, 150], dtype=float)
_FLEX_ZETA = np.array([1e-2, 1e-3] + [1e-4] * 10)


def default_wheel(rigid_mass=600.0, flexible=True):
    """Representative (not measured) modal wheel: rigid mode + 12 radial modes.

    Returns ``Wheel(omega [rad/s], phi [1/sqrt(kg)], zeta)``; mode 0 is rigid.
    """
    omega = [0.0]
    phi = [1.0 / math.sqrt(rigid_mass)]
    zeta = [0.0]
    if flexible:
        omega += list(2.0 * np.pi * _FLEX_F_HZ)
        phi += list(1.0 / np.sqrt(_FLEX_MASS))
        zeta += list(_FLEX_ZETA)
    return Wheel(np.array(omega), np.array(phi), np.array(zeta))


def wheel_receptance(wheel, omega):
    """Contact-point receptance sum phi^2 / (omega_n^2 - omega^2 + 2 i zeta omega_n omega)."""
    w = np.atleast_1d(np.asarray(omega, dtype=float))[:, None]
    om, ph, ze = (np.asarray(a, dtype=float)[None, :] for a in wheel)
    return np.sum(ph ** 2 / (om ** 2 - w ** 2 + 2j * ze * om * w), axis=1)


# --------------------------------------------------------------------------- track
def two_layer_track(m_r=39.8, k_p=5.81e8, c_p=7.35e4, m_s=362.0, k_b=1.72e8, c_b=2.33e5):
    """Rail mass on pad over sleeper mass on ballast; states [x_r, v_r, x_s, v_s].

    m_r x_r'' = f_c - k_p (x_r - x_s) - c_p (v_r - v_s)
    m_s x_s'' = k_p (x_r - x_s) + c_p (v_r - v_s) - k_b x_s - c_b v_s
    """
    A = np.array([
        [0.0, 1.0, 0.0, 0.0],
        [-k_p / m_r, -c_p / m_r, k_p / m_r, c_p / m_r],
        [0.0, 0.0, 0.0, 1.0],
        [k_p / m_s, c_p / m_s, -(k_p + k_b) / m_s, -(c_p + c_b) / m_s],
    ])
    B = np.array([0.0, 1.0 / m_r, 0.0, 0.0])
    C = np.array([1.0, 0.0, 0.0, 0.0])
    return Track(A, B, C)


def lumped_track(mass=245.0, stiffness=1.5e8, damping=5.51e4):
    """One mass, spring and damper (defaults: Jenkins' typical British P2 values)."""
    A = np.array([[0.0, 1.0], [-stiffness / mass, -damping / mass]])
    B = np.array([0.0, 1.0 / mass])
    C = np.array([1.0, 0.0])
    return Track(A, B, C)


def track_static(track, load=W_DEFAULT):
    """Static track state under a constant downward force ``load`` (A x = -B W)."""
    A, B, _ = track
    return np.linalg.solve(A, -np.asarray(B) * load)


def track_receptance(track, omega):
    """Rail receptance at the contact point C (i omega I - A)^-1 B."""
    A, B, C = (np.asarray(a, dtype=float) for a in track)
    out = []
    for w in np.atleast_1d(np.asarray(omega, dtype=float)):
        out.append(C @ np.linalg.solve(1j * w * np.eye(A.shape[0]) - A, B))
    return np.array(out)


# --------------------------------------------------------------------------- profiles
class Profile:
    """Rail profile z(x) (positive up), zero outside ``support``.

    Subclasses give ``z(x)`` (vectorised), ``breakpoints`` (sorted x where z is not
    smooth, including the support ends) and ``slopes_at(xb) -> (left, right)``.
    """
    support = (0.0, 0.0)
    breakpoints = ()

    def z(self, x):  # pragma: no cover - interface
        raise NotImplementedError

    def slopes_at(self, xb):  # pragma: no cover - interface
        raise NotImplementedError


class ParabolicDipProfile(Profile):
    """z = -d (1 - |x - xj|/L)^2 for |x - xj| <= L, d = total_angle * L / 4."""

    def __init__(self, total_angle=0.02, half_length=0.5, position=0.6):
        self.total_angle = float(total_angle)
        self.L = float(half_length)
        self.xj = float(position)
        self.depth = self.total_angle * self.L / 4.0
        self.support = (self.xj - self.L, self.xj + self.L)
        self.breakpoints = (self.xj - self.L, self.xj, self.xj + self.L)

    def z(self, x):
        s = np.abs(np.asarray(x, dtype=float) - self.xj)
        return np.where(s <= self.L, -self.depth * (1.0 - np.minimum(s, self.L) / self.L) ** 2, 0.0)

    def dz(self, x):
        u = np.asarray(x, dtype=float) - self.xj
        s = np.abs(u)
        return np.where(s <= self.L, 2.0 * self.depth / self.L * (1.0 - np.minimum(s, self.L) / self.L)
                        * np.sign(u), 0.0)

    def slopes_at(self, xb):
        if xb == self.xj:
            a = 2.0 * self.depth / self.L
            return (-a, a)
        return (0.0, 0.0)


class VDipProfile(Profile):
    """Straight V: z = -d (1 - |x - xj|/L) for |x - xj| <= L, d = total_angle * L / 2."""

    def __init__(self, total_angle=0.02, half_length=0.5, position=0.6):
        self.total_angle = float(total_angle)
        self.L = float(half_length)
        self.xj = float(position)
        self.depth = self.total_angle * self.L / 2.0
        self.support = (self.xj - self.L, self.xj + self.L)
        self.breakpoints = (self.xj - self.L, self.xj, self.xj + self.L)

    def z(self, x):
        s = np.abs(np.asarray(x, dtype=float) - self.xj)
        return np.where(s <= self.L, -self.depth * (1.0 - np.minimum(s, self.L) / self.L), 0.0)

    def dz(self, x):
        u = np.asarray(x, dtype=float) - self.xj
        return np.where(np.abs(u) <= self.L, self.depth / self.L * np.sign(u), 0.0)

    def slopes_at(self, xb):
        a = self.depth / self.L
        if xb == self.xj:
            return (-a, a)
        if xb == self.xj - self.L:
            return (0.0, -a)
        return (a, 0.0)


# --------------------------------------------------------------------------- envelope
_GOLD = (math.sqrt(5.0) - 1.0) / 2.0


def _golden_max(fun, a, b, iters=60):
    """Vectorised golden-section maximisation of fun on [a, b] (arrays)."""
    a = a.copy()
    b = b.copy()
    c = b - _GOLD * (b - a)
    d = a + _GOLD * (b - a)
    fc = fun(c)
    fd = fun(d)
    for _ in range(iters):
        left = fc > fd                  # maximum in [a, d]
        b = np.where(left, d, b)
        a = np.where(left, a, c)
        new = np.where(left, b - _GOLD * (b - a), a + _GOLD * (b - a))
        fn = fun(new)
        c, d, fc, fd = (np.where(left, new, d), np.where(left, c, new),
                        np.where(left, fn, fd), np.where(left, fc, fn))
    xm = 0.5 * (a + b)
    return xm, fun(xm)


class EnvelopeTrajectory:
    """Wheel-centre trajectory r = R - h of a rigid wheel of radius R over a Profile.

    Parameters: ``ds`` profile sampling step of the brute force, ``dx`` interpolation grid
    step, ``chunk`` evaluation points per vectorised block.
    """

    def __init__(self, profile, R=R_WHEEL, ds=2e-4, dx=2e-4, chunk=512):
        self.profile = profile
        self.R = float(R)
        self.ds = float(ds)
        self.chunk = int(chunk)
        lo, hi = profile.support
        R = self.R
        self.domain = (lo - R, hi + R)   # outside: z = 0 over the whole window, r = 0
        bps = sorted(profile.breakpoints)
        edges = [lo - 2.0 * R] + list(bps) + [hi + 2.0 * R]
        self._pieces = [(edges[i], edges[i + 1]) for i in range(len(edges) - 1)
                        if edges[i + 1] > edges[i]]
        # piece index of the left/right side of each breakpoint
        self._bp_side = {}
        for xb in bps:
            left = [i for i, (a, b) in enumerate(self._pieces) if b <= xb]
            right = [i for i, (a, b) in enumerate(self._pieces) if a >= xb]
            self._bp_side[xb] = (left, right)
        # kinks (concave vertices) and smooth breakpoints (contact point crossing a vertex)
        kinks, smooth = [], []
        for xb in bps:
            sl, sr = profile.slopes_at(xb)
            if sr > sl:      # concave vertex: the wheel touches both sides, r' jumps
                kinks.append(self._find_kink(xb))
            else:            # convex or C1 vertex: the foot point sits on xb
                for s in {sl, sr}:
                    smooth.append(xb - R * s / math.sqrt(1.0 + s * s))
        self.kinks = tuple(sorted(kinks))
        self._build(dx, smooth)

    # -- brute force ---------------------------------------------------------------
    def _g(self, x, xi):
        u = x - xi
        return self.profile.z(xi) + np.sqrt(np.maximum(self.R * self.R - u * u, 0.0))

    def _piece_max(self, x, piece):
        """Max over xi in piece ∩ [x-R, x+R] of z(xi) + sqrt(R^2-(x-xi)^2): (value, argmax)."""
        a, b = piece
        R = self.R
        n = max(int(math.ceil((b - a) / self.ds)), 1)
        h = (b - a) / n
        xs = a + h * np.arange(n + 1)
        xs[-1] = b
        zs = self.profile.z(xs)
        # windows clipped to the piece
        wa = np.maximum(x - R, a)
        wb = np.minimum(x + R, b)
        valid = wb >= wa
        i0 = np.clip(np.ceil((wa - a) / h - 1e-12).astype(int), 0, n)
        i1 = np.clip(np.floor((wb - a) / h + 1e-12).astype(int), 0, n)
        val = np.full(x.shape, -np.inf)
        arg = np.full(x.shape, np.nan)
        rows = np.flatnonzero(valid)          # points whose window meets this piece
        for k0 in range(0, rows.size, self.chunk):
            sl = rows[k0:k0 + self.chunk]
            width = int(np.max(i1[sl] - i0[sl])) + 1
            off = np.arange(width)
            idx = i0[sl, None] + off[None, :]
            mask = idx <= i1[sl, None]
            np.minimum(idx, n, out=idx)
            g = x[sl, None] - xs[idx]
            g *= g
            np.subtract(R * R, g, out=g)
            np.maximum(g, 0.0, out=g)
            np.sqrt(g, out=g)
            g += zs[idx]
            g[~mask] = -np.inf
            m = sl.size
            j = np.argmax(g, axis=1)
            gbest = g[np.arange(m), j]
            ok = np.isfinite(gbest)
            xk = xs[idx[np.arange(m), j]]
            # refine on the continuous profile inside window ∩ piece: bisection on the sign of
            # the derivative (profiles with dz), else golden section
            lo_b = np.maximum(xk - h, wa[sl])
            hi_b = np.minimum(xk + h, wb[sl])
            lo_b = np.where(ok, lo_b, 0.0)
            hi_b = np.where(ok, np.maximum(hi_b, lo_b), 0.0)
            xx = x[sl]
            if hasattr(self.profile, "dz"):
                xm, gm = self._bisect_stationary(xx, lo_b, hi_b, piece)
            else:
                xm, gm = _golden_max(lambda t: self._g(xx, t), lo_b, hi_b)
            # never worse than the samples or the bracket ends
            cands = [(xm, gm), (xk, gbest), (lo_b, self._g(xx, lo_b)), (hi_b, self._g(xx, hi_b))]
            bx, bg = cands[0]
            for cx, cg in cands[1:]:
                better = cg > bg
                bx = np.where(better, cx, bx)
                bg = np.where(better, cg, bg)
            val[sl] = np.where(ok, bg, -np.inf)
            arg[sl] = np.where(ok, bx, np.nan)
        return val, arg

    def _dg(self, x, xi, piece):
        """d/dxi of z(xi) + sqrt(R^2-(x-xi)^2), z' taken inside the piece."""
        a, b = piece
        # one-sided profile slope at the piece ends: evaluate just inside the piece
        eps = 1e-13 * max(1.0, abs(a), abs(b))
        xin = np.clip(xi, a + eps, b - eps) if b - a > 4 * eps else xi
        u = x - xi
        return self.profile.dz(xin) + u / np.sqrt(np.maximum(self.R * self.R - u * u, 1e-300))

    def _bisect_stationary(self, x, lo_b, hi_b, piece, iters=80):
        """Maximiser on [lo_b, hi_b] of the (piecewise concave) window function, located by
        bisection on the sign of its derivative (accurate to rounding in xi)."""
        ga = self._dg(x, lo_b, piece)
        gb = self._dg(x, hi_b, piece)
        a = lo_b.copy()
        b = hi_b.copy()
        for _ in range(iters):
            m = 0.5 * (a + b)
            pos = self._dg(x, m, piece) > 0.0
            a = np.where(pos, m, a)
            b = np.where(pos, b, m)
        xm = 0.5 * (a + b)
        xm = np.where(ga <= 0.0, lo_b, np.where(gb >= 0.0, hi_b, xm))
        return xm, self._g(x, xm)

    def envelope(self, x, pieces=None):
        """Brute-force h(x) and maximiser xi*(x), optionally over a subset of pieces."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        if pieces is None:
            pieces = range(len(self._pieces))
        best = np.full(x.shape, -np.inf)
        barg = np.full(x.shape, np.nan)
        for p in pieces:
            v, a = self._piece_max(x, self._pieces[p])
            better = v > best
            best = np.where(better, v, best)
            barg = np.where(better, a, barg)
        # outside the domain the window sees only level rail (z = 0): h = R, xi* = x
        out = (x <= self.domain[0]) | (x >= self.domain[1])
        best = np.where(out, self.R, best)
        barg = np.where(out, x, barg)
        return best, barg

    def r_brute(self, x):
        """r = R - h by brute force (no interpolation), and dr/dx."""
        h, xi = self.envelope(x)
        x = np.atleast_1d(np.asarray(x, dtype=float))
        u = x - xi
        return self.R - h, u / np.sqrt(self.R ** 2 - u * u)

    def _find_kink(self, xb):
        left, right = self._bp_side[xb]

        def D(x):
            hl, _ = self.envelope([x], left)
            hr, _ = self.envelope([x], right)
            return float(hl[0] - hr[0])

        w = 0.25 * self.R
        return brentq(D, xb - w, xb + w, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)

    # -- interpolant ---------------------------------------------------------------
    def _build(self, dx, smooth):
        x0, x1 = self.domain
        n = max(int(math.ceil((x1 - x0) / dx)), 1)
        grid = np.linspace(x0, x1, n + 1)
        special = np.array(sorted(set([p for p in smooth if x0 < p < x1] + list(self.kinks))))
        if special.size:
            near = np.min(np.abs(grid[:, None] - special[None, :]), axis=1) < 1e-3 * dx
            grid = np.sort(np.concatenate([grid[~near], special]))
        h, xi = self.envelope(grid)
        u = grid - xi
        r = self.R - h
        m = u / np.sqrt(self.R ** 2 - u * u)
        r[0] = r[-1] = 0.0   # exactly level at the domain ends
        m[0] = m[-1] = 0.0
        self._splines = []
        bounds = [x0] + list(self.kinks) + [x1]
        for k in range(len(bounds) - 1):
            a, b = bounds[k], bounds[k + 1]
            i_a = int(np.searchsorted(grid, a))
            i_b = int(np.searchsorted(grid, b))
            xs = grid[i_a:i_b + 1].copy()
            rs = r[i_a:i_b + 1].copy()
            ms = m[i_a:i_b + 1].copy()
            # one-sided values/slopes at the kinks
            for end, xk, side in ((0, a, 1), (-1, b, 0)):
                if xk in self.kinks:
                    pcs = self._bp_side[self._kink_vertex(xk)][side]
                    hk, xik = self.envelope([xk], pcs)
                    uk = xk - xik[0]
                    rs[end] = self.R - hk[0]
                    ms[end] = uk / math.sqrt(self.R ** 2 - uk * uk)
            self._splines.append(CubicHermiteSpline(xs, rs, ms))
        # flat arrays for the fast scalar evaluator
        xs_all, coef = [], []
        for sp in self._splines:
            xs_all.extend(sp.x[:-1].tolist())
            coef.extend(sp.c.T.tolist())
        self._xs = xs_all
        self._coef = coef
        self._x1 = x1
        self.grid = grid

    def _kink_vertex(self, xk):
        bps = sorted(self.profile.breakpoints)
        return min(bps, key=lambda b: abs(b - xk))

    # -- evaluation ----------------------------------------------------------------
    def _eval(self, x, nu):
        x = np.asarray(x, dtype=float)
        out = np.zeros(x.shape)
        x0, x1 = self.domain
        inside = (x > x0) & (x < x1)
        bounds = np.array(self.kinks)
        seg = np.searchsorted(bounds, x, side="right")
        for k, sp in enumerate(self._splines):
            sel = inside & (seg == k)
            if np.any(sel):
                out[sel] = sp(x[sel], nu)
        return out

    def r(self, x):
        return self._eval(x, 0)

    def slope(self, x):
        return self._eval(x, 1)

    def r_scalar(self, x):
        if x <= self._xs[0] or x >= self._x1:
            return 0.0
        i = bisect.bisect_right(self._xs, x) - 1
        c0, c1, c2, c3 = self._coef[i]
        t = x - self._xs[i]
        return ((c0 * t + c1) * t + c2) * t + c3


class Sinusoid:
    """r(x) = amplitude * sin(2 pi x / wavelength), given directly as r."""

    def __init__(self, amplitude=1e-5, wavelength=0.05):
        self.A = float(amplitude)
        self.k = 2.0 * math.pi / float(wavelength)
        self.kinks = ()

    def r(self, x):
        return self.A * np.sin(self.k * np.asarray(x, dtype=float))

    def slope(self, x):
        return self.A * self.k * np.cos(self.k * np.asarray(x, dtype=float))

    def r_scalar(self, x):
        return self.A * math.sin(self.k * x)


class LevelRail:
    """r = 0."""
    kinks = ()

    def r(self, x):
        return np.zeros(np.shape(x))

    def slope(self, x):
        return np.zeros(np.shape(x))

    def r_scalar(self, x):
        return 0.0


def parabolic_dip_trajectory(total_angle=0.02, half_length=0.5, position=0.6, R=R_WHEEL, **kw):
    return EnvelopeTrajectory(ParabolicDipProfile(total_angle, half_length, position), R, **kw)


def v_dip_trajectory(total_angle=0.02, half_length=0.5, position=0.6, R=R_WHEEL, **kw):
    return EnvelopeTrajectory(VDipProfile(total_angle, half_length, position), R, **kw)


def sinusoid(amplitude=1e-5, wavelength=0.05):
    return Sinusoid(amplitude, wavelength)


def level_rail():
    return LevelRail()


_DEFAULT_EXC = {}


def default_excitation():
    """20 mrad parabolic dipped joint, half length 0.5 m, at x = 0.6 m (cached)."""
    if "exc" not in _DEFAULT_EXC:
        _DEFAULT_EXC["exc"] = parabolic_dip_trajectory(0.02, 0.5, 0.6, R_WHEEL)
    return _DEFAULT_EXC["exc"]


# --------------------------------------------------------------------------- assembly
Model = namedtuple("Model", "A g h cvec M nt wheel track load c_h")


def assemble(wheel=None, track=None, load=W_DEFAULT, c_h=C_H_DEFAULT):
    """Linear part of s' = A s + g W + h f_c,  delta = cvec . s - r."""
    wheel = default_wheel() if wheel is None else Wheel(*(np.asarray(a, dtype=float) for a in wheel))
    track = two_layer_track() if track is None else Track(*(np.asarray(a, dtype=float) for a in track))
    om, ph, ze = wheel
    M = om.size
    At, Bt, Ct = track
    nt = At.shape[0]
    n = 2 * M + nt
    A = np.zeros((n, n))
    A[:M, M:2 * M] = np.eye(M)
    A[M:2 * M, :M] = -np.diag(om ** 2)
    A[M:2 * M, M:2 * M] = -np.diag(2.0 * ze * om)
    A[2 * M:, 2 * M:] = At
    g = np.zeros(n)
    g[M:2 * M] = ph
    h = np.zeros(n)
    h[M:2 * M] = -ph
    h[2 * M:] = Bt
    cvec = np.zeros(n)
    cvec[:M] = ph
    cvec[2 * M:] = -Ct
    return Model(A, g, h, cvec, M, nt, wheel, track, float(load), float(c_h))


def initial_state(model, excitation, speed=SPEED_DEFAULT, start=0.0):
    om, ph, _ = model.wheel
    if om[0] != 0.0:
        raise ValueError("mode 0 of the wheel must be the rigid mode (omega 0)")
    W, M = model.load, model.M
    delta0 = (W / model.c_h) ** (2.0 / 3.0)
    xt0 = track_static(model.track, W)
    xr0 = float(model.track.C @ xt0)
    r0 = float(excitation.r(np.array([start]))[0])
    dr0 = float(excitation.slope(np.array([start]))[0])
    xw0 = xr0 + r0 + delta0
    s = np.zeros(2 * M + model.nt)
    s[0] = xw0 / ph[0]
    s[M] = speed * dr0 / ph[0]
    s[2 * M:] = xt0
    return s


def _atol_vector(model, rtol, x_scale=1e-5, v_scale=1e-2):
    ph = model.wheel.phi
    M = model.M
    at = np.empty(2 * M + model.nt)
    at[:M] = rtol * x_scale / ph
    at[M:2 * M] = rtol * v_scale / ph
    At = model.track.A
    # track: alternate displacement / velocity scales by row type (rows of A with a 1
    # picking a later state are displacement rows)
    for i in range(model.nt):
        at[2 * M + i] = rtol * x_scale
    for i in range(model.nt):
        row = At[i]
        if np.count_nonzero(row) == 1 and row[i] == 0 and np.max(np.abs(row)) == 1.0:
            j = int(np.argmax(np.abs(row)))
            at[2 * M + j] = rtol * v_scale
    return at


def peak(t, f):
    """Maximum of a sampled signal refined by a parabola through the top 3 samples."""
    t = np.asarray(t)
    f = np.asarray(f)
    i = int(np.argmax(f))
    if 0 < i < f.size - 1:
        f0, f1, f2 = f[i - 1], f[i], f[i + 1]
        den = f0 - 2 * f1 + f2
        if den < 0:
            p = 0.5 * (f0 - f2) / den
            hstep = 0.5 * (t[i + 1] - t[i - 1])
            return t[i] + p * hstep, f1 - 0.25 * (f0 - f2) * p
    return t[i], f[i]


# --------------------------------------------------------------------------- simulate
def simulate(t_end=0.03, method="rk4", dt=1e-6, rtol=1e-8, atol=None, speed=SPEED_DEFAULT,
             start=0.0, excitation=None, track=None, wheel=None, load=W_DEFAULT,
             c_h=C_H_DEFAULT, t_eval=None, max_step=1e-4, state0=None):
    """Simulate the impact; see the module docstring.  Returns a dict."""
    if excitation is None:
        excitation = default_excitation()
    model = assemble(wheel, track, load, c_h)
    if state0 is None:
        state0 = initial_state(model, excitation, speed, start)
    s0 = np.array(state0, dtype=float)
    kink_times = sorted((xk - start) / speed for xk in getattr(excitation, "kinks", ())
                        if 0.0 < (xk - start) / speed < t_end)
    tic = _time.perf_counter()
    if method.lower() == "rk4":
        t, S, nfev = _run_rk4(model, excitation, s0, t_end, dt, speed, start, kink_times)
        if t_eval is not None:
            te = np.asarray(t_eval, dtype=float)
            hstep = t[1] - t[0]
            idx = np.rint(te / hstep).astype(int)
            if np.any(np.abs(idx * hstep - te) > 1e-9 * hstep):
                raise ValueError("rk4: t_eval must lie on the step grid")
            t, S = t[idx], S[idx]
        extra = {}
    else:
        if t_eval is None:
            N = max(int(round(t_end / dt)), 1)
            t_eval = np.linspace(0.0, t_end, N + 1)
        t_eval = np.asarray(t_eval, dtype=float)
        if atol is None:
            atol = _atol_vector(model, rtol)
        t, S, nfev, extra = _run_scipy(model, excitation, s0, t_end, method, rtol, atol, speed,
                                       start, kink_times, t_eval, max_step)
    wall = _time.perf_counter() - tic
    x = start + speed * t
    r = excitation.r(x)
    delta = S @ model.cvec - r
    dpos = np.maximum(delta, 0.0)
    force = model.c_h * dpos * np.sqrt(dpos)
    M = model.M
    xw = S[:, :M] @ model.wheel.phi
    xr = S[:, 2 * M:] @ model.track.C
    tp, fp = peak(t, force)
    i = int(np.argmax(force))
    out = dict(time=t, force=force, wheel=xw, rail=xr, r=r, delta=delta, state=S, nfev=int(nfev),
               wall_time=wall, method=method, contact_lost=bool(np.any(delta <= 0.0)),
               min_force=float(force.min()), peak_force=float(force[i]),
               peak_time=float(t[i]), peak_force_refined=float(fp), peak_time_refined=float(tp),
               kink_times=kink_times)
    out.update(extra)
    return out


def rk4(t_end=0.03, dt=1e-6, **kw):
    """Classical RK4; returns (t, f_c, x_w, x_r, r)."""
    res = simulate(t_end, method="rk4", dt=dt, **kw)
    return res["time"], res["force"], res["wheel"], res["rail"], res["r"]


def _run_rk4(model, exc, s0, t_end, dt, speed, start, kink_times):
    N = max(int(round(t_end / dt)), 1)
    hstep = t_end / N
    t = np.arange(N + 1) * hstep
    t[-1] = t_end
    th = np.arange(2 * N + 1) * (0.5 * hstep)
    rr = exc.r(start + speed * th).tolist()
    Aext = np.vstack([model.A, model.cvec])
    n = model.A.shape[0]
    base = model.g * model.load
    hv = model.h
    ch = model.c_h
    sqrt = math.sqrt

    def f(s, r):
        z = Aext @ s
        d = float(z[n]) - r
        fc = ch * d * sqrt(d) if d > 0.0 else 0.0
        return z[:n] + base + hv * fc

    def step(s, h, r1, r2, r3):
        k1 = f(s, r1)
        k2 = f(s + (0.5 * h) * k1, r2)
        k3 = f(s + (0.5 * h) * k2, r2)
        k4 = f(s + h * k3, r3)
        return s + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)

    split = {}
    for tk in kink_times:
        q = tk / hstep
        nk = int(math.floor(q))
        frac = q - nk
        if 1e-9 < frac < 1.0 - 1e-9:
            split.setdefault(nk, []).append(tk)
    S = np.empty((N + 1, n))
    S[0] = s = s0
    rs = exc.r_scalar
    nfev = 0
    for i in range(N):
        if i in split:
            ta = t[i]
            for tb in sorted(split[i]) + [t[i + 1]]:
                hh = tb - ta
                s = step(s, hh, rs(start + speed * ta), rs(start + speed * (ta + 0.5 * hh)),
                         rs(start + speed * tb))
                nfev += 4
                ta = tb
        else:
            s = step(s, hstep, rr[2 * i], rr[2 * i + 1], rr[2 * i + 2])
            nfev += 4
        S[i + 1] = s
    return t, S, nfev


def _run_scipy(model, exc, s0, t_end, method, rtol, atol, speed, start, kink_times, t_eval,
               max_step):
    A = model.A
    cvec = model.cvec
    Aext = np.vstack([A, cvec])
    n = A.shape[0]
    base = model.g * model.load
    hv = model.h
    ch = model.c_h
    rs = exc.r_scalar
    sqrt = math.sqrt

    def fun(t, s):
        z = Aext @ s
        d = float(z[n]) - rs(start + speed * t)
        fc = ch * d * sqrt(d) if d > 0.0 else 0.0
        return z[:n] + base + hv * fc

    def jac(t, s):
        d = float(cvec @ s) - rs(start + speed * t)
        k = 1.5 * ch * sqrt(d) if d > 0.0 else 0.0
        return A + np.outer(hv, cvec) * k

    implicit = method in ("BDF", "LSODA", "Radau")
    bounds = [0.0] + list(kink_times) + [t_end]
    S = np.empty((t_eval.size, n))
    filled = np.zeros(t_eval.size, dtype=bool)
    s = s0.copy()
    nfev = njev = nlu = 0
    for k in range(len(bounds) - 1):
        ta, tb = bounds[k], bounds[k + 1]
        kw = dict(method=method, rtol=rtol, atol=atol, dense_output=True, max_step=max_step)
        if implicit:
            kw["jac"] = jac
        sol = solve_ivp(fun, (ta, tb), s, **kw)
        if not sol.success:
            raise RuntimeError(f"solve_ivp {method} failed: {sol.message}")
        nfev += sol.nfev
        njev += sol.njev
        nlu += sol.nlu
        sel = (~filled) & (t_eval >= ta) & (t_eval <= tb)
        if np.any(sel):
            S[sel] = sol.sol(t_eval[sel]).T
            filled |= sel
        s = sol.y[:, -1].copy()
    return t_eval, S, nfev, dict(njev=int(njev), nlu=int(nlu))


# --------------------------------------------------------------------------- report
def _report():
    exc = default_excitation()
    print(f"kinks at x = {exc.kinks}")
    for method, kw in (("rk4", dict(dt=1e-6)), ("DOP853", dict(rtol=1e-10)),
                       ("RK45", dict(rtol=1e-8)), ("LSODA", dict(rtol=1e-8)),
                       ("BDF", dict(rtol=1e-8))):
        res = simulate(0.03, method=method, excitation=exc, **kw)
        print(f"{method:7s} {kw}: peak {res['peak_force']:.6f} N at {res['peak_time'] * 1e3:.4f} ms"
              f" (refined {res['peak_force_refined']:.6f} N at {res['peak_time_refined'] * 1e3:.5f} ms),"
              f" min {res['min_force']:.3f} N, contact lost {res['contact_lost']},"
              f" nfev {res['nfev']}, wall {res['wall_time']:.2f} s")


if __name__ == "__main__":
    _report()
