"""The modal railway wheel and the Hertzian contact (paper Eq. 26-29)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._arrays import as_float_array, as_scalar, error_renamed
from ._fe_args import fe_wheel_impl
from ._spelling import band_limit, one_of, renamed, required

class ModalWheel(_core.ModalWheel):
    """A wheel by its modes at the contact point: one rigid-body mode
    (omega = 0, shape ``1/sqrt(mass)``) plus flexible radial modes of natural frequency
    ``frequencies_hz`` (Hz) or ``omega`` (rad/s; exactly one of the two), modal mass
    ``modal_masses`` (kg; shape ``1/sqrt(m_n)``) and damping ratio ``damping`` (-, scalar
    or one per mode). ``mass`` (kg) is the rigid-body mass.

    Ranges of validity (ValueError naming the parameter, its value and the range):
    ``mass`` in [1, 1e5] kg, ``frequencies_hz`` in [1, 1e5] Hz, ``modal_masses`` in
    [1e-2, 1e12] kg, ``damping`` in [0, 1].

    Attributes: ``omega`` (rad/s, mode 0 rigid), ``contact_shapes`` (m/sqrt(kg)),
    ``damping``, ``is_rigid``, ``mode_count``, ``residual_flexibility`` (m/N, 0 unless
    set).

    Parameters
    ----------
    mass : float
        Rigid-body mass (kg), > 0.
    frequencies_hz : array_like, shape (n,)
        Natural frequencies of the flexible modes (Hz); or give ``omega``.
    modal_masses : array_like, shape (n,)
        Modal masses (kg), > 0.
    damping : float or array_like, shape (n,)
        Damping ratios (dimensionless), one for all or one per mode.
    omega : array_like, shape (n,)
        Natural angular frequencies (rad/s); exactly one of this and ``frequencies_hz``.

    Raises
    ------
    TypeError
        If neither or both of ``frequencies_hz`` and ``omega`` are given.
    ValueError
        If a value is out of range or the lengths differ.

    Examples
    --------
    >>> wheel = mc.ModalWheel(600.0, frequencies_hz=[1150.0, 2200.0],
    ...                       modal_masses=[110.0, 150.0], damping=1e-3)
    >>> wheel.mode_count, wheel.is_rigid.tolist()
    (3, [True, False, False])
    """

    def __init__(self, mass: float, frequencies_hz: ArrayLike | None = None,
                 modal_masses: ArrayLike | None = None, damping: ArrayLike | None = None, *,
                 omega: ArrayLike | None = None) -> None:
        name, values = one_of("omega", omega, "frequencies_hz", frequencies_hz)
        f = as_float_array(values, name, 1)
        mm = as_float_array(required("modal_masses", modal_masses), "modal_masses", 1)
        z = as_float_array(required("damping", damping), "damping", (0, 1))
        z = np.full(f.size, float(z)) if z.ndim == 0 else z
        m = as_scalar(mass, "mass")
        if name == "omega":
            _core.ModalWheel.__init__(self, _core.ModalWheel.from_modal_masses(m, f, mm, z))
        else:
            super().__init__(m, f, mm, z)

    @classmethod
    def _wrap(cls, impl: _core.ModalWheel) -> ModalWheel:
        obj = cls.__new__(cls)
        _core.ModalWheel.__init__(obj, impl)
        return obj

    @classmethod
    def from_modes(cls, omega: ArrayLike | None = None, contact_shapes: ArrayLike | None = None,
                   damping: ArrayLike | None = None, load_shapes: ArrayLike | None = None,
                   residual_flexibility: float = 0.0,
                   load_residual_flexibility: float | None = None, *,
                   frequencies_hz: ArrayLike | None = None) -> ModalWheel:
        """Modes solved elsewhere (e.g. :func:`modalcpp.solve_modes` on an FE model, read
        at the contact DOF): ``omega`` (rad/s) or ``frequencies_hz`` (Hz), exactly one, at
        least one exactly 0 (the rigid mode); ``contact_shapes`` (mass-normalised shape at
        the contact point, m/sqrt(kg)), ``damping`` (-, scalar or one per mode).
        ``load_shapes``: the shapes where the static load acts, when not at the contact
        point (e.g. the hub); W at the load and at the contact must balance on the rigid
        modes. ``residual_flexibility`` (m/N, >= 0) and ``load_residual_flexibility``
        (m/N; None: equal to ``residual_flexibility``, a load at the contact point): the
        static flexibility of the modes above the band, see
        :meth:`with_residual_flexibility`.

        Ranges of validity (ValueError naming the parameter): ``omega`` exactly 0 (a rigid
        mode) or in [2 pi, 2 pi 1e5] rad/s (``frequencies_hz``: 0 or in [1, 1e5] Hz);
        ``|contact_shapes|`` and ``|load_shapes|`` <= 10 m/sqrt(kg), the rigid-body mass
        1 / sum(phi_r^2) over the rigid modes in [1, 1e5] kg; ``damping`` in [0, 1];
        ``residual_flexibility`` in [0, 1e-6] m/N, ``load_residual_flexibility`` in
        [-1e-6, 1e-6] m/N.

        Parameters
        ----------
        omega : array_like, shape (n,)
            Natural angular frequencies (rad/s), at least one 0 (the rigid mode).
        contact_shapes : array_like, shape (n,)
            Mass-normalised shapes at the contact point (m/sqrt(kg)).
        damping : float or array_like
            Damping ratios (dimensionless).
        load_shapes : array_like, shape (n,), optional
            Mass-normalised shapes where the static load acts (m/sqrt(kg)).
        residual_flexibility : float
            Contact-point residual flexibility r_cc (m/N), >= 0.
        load_residual_flexibility : float, optional
            Residual flexibility r_cl at the load (m/N); default ``residual_flexibility``.
        frequencies_hz : array_like, shape (n,)
            Natural frequencies (Hz); exactly one of this and ``omega``.

        Returns
        -------
        ModalWheel

        Raises
        ------
        TypeError
            If neither or both of ``omega`` and ``frequencies_hz`` are given.
        ValueError
            If no mode is rigid, a shape is missing, or the lengths differ.

        Examples
        --------
        >>> w = mc.ModalWheel.from_modes(omega=[0.0, 7000.0], contact_shapes=[0.04, 0.09],
        ...                              damping=1e-3)
        >>> w.mode_count
        2
        """
        name, values = one_of("omega", omega, "frequencies_hz", frequencies_hz)
        om = as_float_array(values, name, 1)
        if name == "frequencies_hz":
            om = 2 * np.pi * om  # the C++ constructor's kTwoPi * f, bit for bit
        z = as_float_array(required("damping", damping), "damping", (0, 1))
        z = np.full(om.size, float(z)) if z.ndim == 0 else z
        phi = as_float_array(required("contact_shapes", contact_shapes), "contact_shapes", 1)
        if load_shapes is None:
            impl = _core.ModalWheel.from_modes(om, phi, z)
        else:
            psi = as_float_array(load_shapes, "load_shapes", 1)
            impl = _core.ModalWheel.from_modes(om, phi, z, psi)
        rc = as_scalar(residual_flexibility, "residual_flexibility")
        rl = rc if load_residual_flexibility is None else as_scalar(
            load_residual_flexibility, "load_residual_flexibility")
        if rc != 0.0 or rl != 0.0:
            try:
                impl = impl.with_residual_flexibility(rc, rl)
            except ValueError as err:
                raise error_renamed(err, {"contact": "residual_flexibility",
                                    "load": "load_residual_flexibility"}) from None
        return cls._wrap(impl)

    def with_residual_flexibility(self, contact: float, load: float | None = None) -> ModalWheel:
        """A copy with the residual static flexibility of the modes above the band:
        ``contact`` r_cc (m/N, >= 0, the contact point's displacement per unit contact
        force) and ``load`` r_cl (m/N, per unit load at the load DOFs; None: equal to
        ``contact``, a load at the contact point). In :class:`ImpactModel` it acts in
        series with the Hertz spring; :meth:`receptance` includes r_cc. Ranges: ``contact``
        in [0, 1e-6] m/N, ``load`` in [-1e-6, 1e-6] m/N.

        Parameters
        ----------
        contact : float
            r_cc (m/N), >= 0.
        load : float, optional
            r_cl (m/N); default ``contact``.

        Returns
        -------
        ModalWheel

        Examples
        --------
        >>> mc.ModalWheel.representative().with_residual_flexibility(1e-10).residual_flexibility
        1e-10
        """
        c = as_scalar(contact, "contact")
        cl = c if load is None else as_scalar(load, "load")
        return ModalWheel._wrap(_core.ModalWheel.with_residual_flexibility(self, c, cl))

    @classmethod
    @renamed(load_dof="load_dofs",
             residual_flexibility="include_residual (the switch; residual_flexibility now "
                                  "only names the value in m/N)")
    def from_fe(cls, M, K, contact_dof, load_dofs=None, max_frequency_hz: float | None = None,
                damping=1e-3, dofs: dict | None = None, include_residual: bool = True, *,
                max_omega: float | None = None) -> ModalWheel:
        """The modal wheel of a free-free FE model: mass ``M`` (kg) and stiffness ``K``
        (N/m), scipy.sparse or dense; ``contact_dof`` the vertical DOF of the contact
        point; ``load_dofs`` where the static load acts (int, sequence of ints shared
        equally, e.g. the hub nodes, or None: at the contact); either may be a name in
        ``dofs``; the band of modes up to ``max_frequency_hz`` (Hz) or ``max_omega``
        (rad/s), at most one (default 5000 Hz); ``damping`` ratio (-, scalar or one per
        mode). ``include_residual`` (default True): the wheel carries the residual static
        flexibility of the modes above the band (inertia-relief, see
        :attr:`modalcpp.FeWheel.residual_flexibility`). :class:`modalcpp.FeWheel` keeps
        the FE model for the static deformation and the transforms.

        Parameters
        ----------
        M, K : sparse matrix or ndarray, shape (n, n)
            Mass (kg) and stiffness (N/m) matrices.
        contact_dof : int or str
            The vertical DOF of the contact point.
        load_dofs : int, sequence of int or str, optional
            Where the static load acts; default the contact DOF.
        max_frequency_hz : float, optional
            Top of the band (Hz); default 5000 Hz.
        damping : float or array_like
            Damping ratios (dimensionless).
        dofs : dict, optional
            DOF names to indices.
        include_residual : bool
            Whether the wheel carries the residual flexibility of the modes above the band.
        max_omega : float, optional
            Top of the band (rad/s); at most one of this and ``max_frequency_hz``.

        Returns
        -------
        ModalWheel

        Raises
        ------
        TypeError
            If both ``max_frequency_hz`` and ``max_omega`` are given.
        ValueError
            If the matrices or DOFs are not valid.
        """
        impl = fe_wheel_impl(M, K, contact_dof, load_dofs, None,
                             band_limit(max_frequency_hz, max_omega), damping, dofs,
                             include_residual)
        return cls._wrap(impl.modal_wheel)

    @classmethod
    def representative(cls) -> ModalWheel:
        """The built-in default: a REPRESENTATIVE wheel, not a measured one. 600 kg, twelve
        radial modes 1150-4950 Hz with modal masses 110-320 kg and damping 1e-2 (first),
        1e-3 (second), 1e-4 (others); the table is :meth:`representative_table`.

        Returns
        -------
        ModalWheel

        Examples
        --------
        >>> mc.ModalWheel.representative().mode_count
        13
        """
        return cls._wrap(_core.ModalWheel.representative())

    @staticmethod
    def representative_table() -> dict:
        """The representative wheel's table, the constructor's arguments (the C++ library's
        single copy): ``mass`` (kg), ``frequencies_hz`` (Hz), ``modal_masses`` (kg) and
        ``damping`` (-) of the twelve flexible modes, so that
        ``ModalWheel(**ModalWheel.representative_table())`` is the representative wheel.

        Returns
        -------
        dict
            ``mass``, ``frequencies_hz``, ``modal_masses``, ``damping``.

        Examples
        --------
        >>> mc.ModalWheel.representative_table()["mass"]
        600.0
        """
        return _core.ModalWheel.representative_table()

    def receptance(self, f_hz) -> np.ndarray:
        """Complex radial point receptance at the contact point (m/N), Eq. 26, rigid mode
        included, plus the residual flexibility (if any).

        Parameters
        ----------
        f_hz : float or array_like
            Frequencies (Hz), > 0.

        Returns
        -------
        ndarray of complex
            Receptance (m/N), one value per frequency.

        Examples
        --------
        >>> mc.ModalWheel.representative().receptance([100.0, 1000.0]).shape
        (2,)
        """
        return self.receptance_array(np.atleast_1d(as_float_array(f_hz, "f_hz", (0, 1))))

    def __reduce__(self):
        # from_modes stores omega, phi, zeta and psi as given: the same wheel bit for bit.
        psi = None if self.load_at_contact else self.load_shapes
        return (ModalWheel.from_modes, (self.omega, self.contact_shapes, self.damping, psi,
                                        self.residual_flexibility,
                                        self.load_residual_flexibility))

    def __repr__(self) -> str:
        return f"ModalWheel(modes={self.mode_count}, rigid={int(np.sum(self.is_rigid))})"


class HertzContact(_core.HertzContact):
    """Non-linear Hertzian spring ``f = c_h delta^1.5`` for ``delta > 0``, else 0 (Eq. 29).

    ``c_h`` in N/m^1.5, range of validity [1e8, 1e13] (a polymer tyre to stiffer than
    any engineering pair); the default 9.41e10 is steel on steel with a 0.46 m wheel and a
    0.30 m rail-head radius.

    Parameters
    ----------
    c_h : float
        Hertz constant (N/m^1.5), > 0; the default 9.41e10 is steel on steel with a
        0.46 m wheel and a 0.30 m rail-head radius.

    Examples
    --------
    >>> contact = mc.HertzContact()
    >>> round(contact.force(1e-4))
    94100
    """

    def __init__(self, c_h: float = 9.41e10) -> None:
        if isinstance(c_h, _core.HertzContact):
            super().__init__(c_h)
        else:
            super().__init__(as_scalar(c_h, "c_h"))

    def force(self, delta):
        """The contact force: 0 out of contact (``delta <= 0``), NaN for a NaN compression.

        Parameters
        ----------
        delta : float or array_like
            Compression (m).

        Returns
        -------
        float or ndarray
            Force (N), the shape of ``delta``.

        Examples
        --------
        >>> mc.HertzContact(1e10).force([-1e-5, 1e-4]).tolist()
        [0.0, 10000.0]
        """
        d = as_float_array(delta, "delta", (0, 1))
        out = self.force_array(np.atleast_1d(d))
        return float(out[0]) if d.ndim == 0 else out

    def stiffness(self, delta):
        """The tangent stiffness df/ddelta = 1.5 c_h sqrt(delta): 0 out of contact, NaN for
        a NaN compression.

        Parameters
        ----------
        delta : float or array_like
            Compression (m).

        Returns
        -------
        float or ndarray
            Stiffness (N/m), the shape of ``delta``.

        Examples
        --------
        >>> mc.HertzContact(1e10).stiffness(1e-4)
        150000000.0
        """
        d = as_float_array(delta, "delta", (0, 1))
        out = self.stiffness_array(np.atleast_1d(d))
        return float(out[0]) if d.ndim == 0 else out

    def series_force(self, u: float, c: float) -> tuple[float, float]:
        """The Hertz spring in series with a flexibility ``c`` (m/N, >= 0): given the free
        compression ``u`` (m), the force f (N) solving ``f = c_h (u - c f)^1.5`` (0 for
        ``u <= 0``) and the Hertz compression ``delta = u - c f`` (m), as ``(f, delta)``.
        This is the equation :class:`ImpactModel` solves per right-hand side with residual
        flexibilities (safeguarded Newton).

        Parameters
        ----------
        u : float
            Free compression (m).
        c : float
            Series flexibility (m/N), >= 0.

        Returns
        -------
        tuple of float
            (f in N, delta in m).

        Examples
        --------
        >>> mc.HertzContact(1e10).series_force(1e-4, 0.0)
        (10000.0, 0.0001)
        """
        return self.series_force_scalar(as_scalar(u, "u"), as_scalar(c, "c"))

    def series_stiffness(self, delta: float, c: float) -> float:
        """df/du of :meth:`series_force` at its Hertz compression ``delta`` (m):
        ``k / (1 + k c)`` with ``k`` the Hertz tangent.

        Parameters
        ----------
        delta : float
            Hertz compression (m).
        c : float
            Series flexibility (m/N).

        Returns
        -------
        float
            Stiffness (N/m).

        Examples
        --------
        >>> mc.HertzContact(1e10).series_stiffness(1e-4, 0.0)
        150000000.0
        """
        return self.series_stiffness_scalar(as_scalar(delta, "delta"), as_scalar(c, "c"))

    def __reduce__(self):
        return (HertzContact, (self.c_h,))

    def __repr__(self) -> str:
        return f"HertzContact(c_h={self.c_h:.4g})"
