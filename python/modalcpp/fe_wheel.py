"""A wheel from a free-free finite element model: its band of modes, the modal wheel of
the impact model, the static deformation under the axle load and its transforms into
modal coordinates (``METHODS``; :mod:`modalcpp.quiet_start` compares the starts they
give).

Needs scipy (sparse matrices; Matrix Market files through ``scipy.io``).
"""

from __future__ import annotations

import pathlib

import numpy as np

from . import _core
from ._arrays import ArrayView, as_scalar
from ._fe_args import fe_wheel_impl
from ._spelling import band_limit, renamed
from .fe_io import read_dof_map, read_matrix_market
from .wheel import ModalWheel

#: The transforms of the static state X0 into wheel modal displacements y0:
#: ``modal_equilibrium``: the exact equilibrium of the modal wheel (P^T M X_el on the
#: flexible modes, rigid part putting the modal contact point at x_w0; the default quiet
#: start of ImpactModel); ``mass``: the paper's y0 = P^T M X0 of the full static state;
#: ``least_squares``: (P^T P)^-1 P^T X0 (Code_Aster's unweighted fit); ``rigid_only``:
#: the paper's simplification (rigid displacement only, flexible modes zero).
METHODS = ("modal_equilibrium", "mass", "least_squares", "rigid_only")


class FeWheel:
    """A wheel given by its FE mass ``M`` (kg) and stiffness ``K`` (N/m), free-free.

    ``contact_dof``: the vertical (radial) DOF of the contact point (positive down); an
    index, or a name in ``dofs`` (a named-DOF map, e.g. from :func:`load_fe_model`).
    ``load_dofs``: where the static load W acts (an int, a sequence of ints, e.g. the hub
    nodes, or None: at the contact point), shared by ``load_weights`` (summing to 1;
    default equal shares). The band: modes up to ``max_frequency_hz`` (Hz) or
    ``max_omega`` (rad/s), at most one of the two (default 5000 Hz), by sparse
    shift-invert Lanczos with a Sturm-sequence check. ``damping``: modal damping ratio
    (-, scalar, or one per mode of the band, rigid modes included).
    ``include_residual`` (default True): the modal wheel carries the residual static
    flexibility of the modes above the band at the contact point
    (:attr:`residual_flexibility`), in series with the Hertz spring in
    :class:`modalcpp.ImpactModel`; False: the band's modes only.

    Attributes: ``residual_flexibility`` r_cc and ``load_residual_flexibility`` r_cl (m/N,
    the FE model's, computed whether or not the modal wheel carries them),
    ``static_flexibility`` (m/N, the full model's at the contact point),
    ``include_residual`` (bool); ``omega`` (rad/s), ``frequency_hz`` (Hz), ``shapes``,
    ``is_rigid``, ``residuals`` of the band (read-only views).

    Parameters
    ----------
    M, K : scipy.sparse matrix or array_like, shape (n, n)
        Mass (kg) and stiffness (N/m) matrices, free-free.
    contact_dof : int or str
        The contact point's vertical DOF (or its name in ``dofs``).
    load_dofs : int, sequence of int or str, optional
        Where the static load acts; default the contact point.
    load_weights : array_like, optional
        Shares of the load (dimensionless), summing to 1; default equal.
    max_frequency_hz : float, optional
        Top of the band (Hz); default 5000 Hz.
    damping : float or array_like
        Modal damping ratio(s) (dimensionless).
    dofs : dict, optional
        DOF names to indices.
    include_residual : bool
        Whether the modal wheel carries the residual flexibility.
    max_omega : float, optional
        Top of the band (rad/s); at most one of this and ``max_frequency_hz``.
    """

    @renamed(load_dof="load_dofs",
             residual_flexibility="include_residual (the switch; residual_flexibility now "
                                  "only names the value in m/N)")
    def __init__(self, M, K, contact_dof, load_dofs=None, load_weights=None,
                 max_frequency_hz: float | None = None, damping=1e-3, dofs: dict | None = None,
                 include_residual: bool = True, *, max_omega: float | None = None) -> None:
        self._impl = fe_wheel_impl(M, K, contact_dof, load_dofs, load_weights,
                                   band_limit(max_frequency_hz, max_omega), damping, dofs,
                                   include_residual)
        self._args = (M, K, contact_dof, load_dofs, load_weights, max_frequency_hz, damping,
                      dofs, include_residual)
        self._kwargs = {} if max_omega is None else {"max_omega": max_omega}
        self._views: dict = {}

    def __reduce__(self):
        # From the constructor's arguments (the band is solved again, deterministically),
        # include_residual included.
        return (_rebuild, (self._args, self._kwargs))

    dof = property(lambda self: self._impl.dof, doc="number of DOFs n")
    contact_dof = property(lambda self: self._impl.contact_dof,
                           doc="the index of the contact point's vertical DOF")
    load_dofs = property(lambda self: list(self._impl.load_dofs),
                         doc="the indices of the DOFs where the static load acts (a list)")
    # Read-only views of the C++ arrays, the same object on every access (no copy).
    load_weights = ArrayView("shares of W at the load DOFs (-), summing to 1")
    omega = ArrayView("rad/s, ascending")
    frequency_hz = ArrayView("Hz")
    shapes = ArrayView("(n, m), P^T M P = I")
    is_rigid = ArrayView("(m,) bool")
    residuals = ArrayView("(m,) relative residual of each mode of the band (-)")
    sturm_count = property(lambda self: self._impl.sturm_count,
                           doc="the number of eigenvalues below the band's top by the Sturm "
                               "sequence (inertia) count")
    include_residual = property(lambda self: self._impl.include_residual,
                                doc="whether the modal wheel carries the residual flexibility")
    residual_flexibility = property(
        lambda self: self._impl.residual_flexibility,
        doc="r_cc (m/N): the residual static flexibility at the contact point, "
            "inertia-relief style (the free-free body's elastic flexibility, its rigid-body "
            "inertia balancing the load, less the band's flexible modes)")
    load_residual_flexibility = property(
        lambda self: self._impl.load_residual_flexibility,
        doc="r_cl (m/N): the contact point's residual displacement per unit load at the "
            "load DOFs")
    static_flexibility = property(
        lambda self: self._impl.static_flexibility,
        doc="the full FE model's static (inertia-relief) flexibility at the contact point "
            "(m/N)")
    solve_log = property(lambda self: self._impl.solve_log,
                         doc="what the eigensolver did, one line per attempt (str)")

    @property
    def mode_count(self) -> int:
        """The number of modes of the band, rigid modes included."""
        return int(self.omega.size)

    def modal_wheel(self) -> ModalWheel:
        """The modal wheel for :class:`modalcpp.ImpactModel`: contact shapes P(contact, :),
        load shapes (the weighted hub rows of P), damping."""
        return ModalWheel._wrap(self._impl.modal_wheel)

    def load_vector(self, load: float = 1e5) -> np.ndarray:
        """F (N): +W shared at the load DOFs, -W (the contact force, up) at the contact.

        Parameters
        ----------
        load : float
            Static wheel load W (N).

        Returns
        -------
        ndarray, shape (n,)
            Nodal forces (N).
        """
        return np.array(self._impl.load_vector(as_scalar(load, "load")))

    def solve_static(self, load: float = 1e5):
        """The static solution: ``displacement`` (m), ``residual`` ||K x - F|| / ||F||,
        ``balance`` (rigid-mode imbalance of F, relative) and ``refinements``.

        Parameters
        ----------
        load : float
            Static wheel load W (N).

        Returns
        -------
        FeStaticSolution
        """
        return self._impl.solve_static(as_scalar(load, "load"))

    def static_deformation(self, load: float = 1e5) -> np.ndarray:
        """X_el (m): the elastic deformation under W (at the load and the contact),
        relative to the rigid-body motion (M-orthogonal to the rigid modes).

        Parameters
        ----------
        load : float
            Static wheel load W (N).

        Returns
        -------
        ndarray, shape (n,)
            Displacements (m).
        """
        return np.array(self.solve_static(load).displacement)

    def static_state(self, x_w0: float, load: float = 1e5) -> np.ndarray:
        """X_el plus the rigid translation that puts the contact DOF at ``x_w0`` (m).

        Parameters
        ----------
        x_w0 : float
            Contact-point displacement (m).
        load : float
            Static wheel load W (N).

        Returns
        -------
        ndarray, shape (n,)
            Displacements (m).
        """
        return np.array(self._impl.static_state(as_scalar(x_w0, "x_w0"), as_scalar(load, "load")))

    def initial_modal(self, method: str = "modal_equilibrium", x_w0: float = 0.0,
                      load: float = 1e5) -> np.ndarray:
        """Wheel modal displacements of the static state by ``method`` (one of
        ``METHODS``).

        Parameters
        ----------
        method : str
            One of ``METHODS``: "modal_equilibrium", "mass", "least_squares", "rigid_only".
        x_w0 : float
            Contact-point displacement (m).
        load : float
            Static wheel load W (N).

        Returns
        -------
        ndarray
            Modal displacements (m sqrt(kg)).
        """
        if not isinstance(method, str):
            raise TypeError(f"method: expected one of {METHODS}, got {type(method).__name__}")
        return np.array(self._impl.initial_modal(method, as_scalar(x_w0, "x_w0"),
                                                 as_scalar(load, "load")))

    def __repr__(self) -> str:
        return (f"FeWheel(dof={self.dof}, modes={self.mode_count}, "
                f"rigid={int(self.is_rigid.sum())}, loads={len(self.load_dofs)})")


def _rebuild(args: tuple, kwargs: dict) -> FeWheel:
    """Unpickling: the FeWheel of these constructor arguments."""
    return FeWheel(*args, **kwargs)


def load_fe_model(folder) -> tuple:
    """Read an FE model folder: ``mass.mtx``, ``stiffness.mtx`` (Matrix Market) and
    ``dofs.json`` or ``dofs.csv`` (name -> DOF indices). Returns ``(M, K, dofs)``."""
    d = pathlib.Path(folder)
    names = [d / "dofs.json", d / "dofs.csv"]
    dof_file = next((f for f in names if f.is_file()), None)
    for f in (d / "mass.mtx", d / "stiffness.mtx", dof_file):
        if f is None or not f.is_file():
            raise ValueError(f"folder: {f or names[0]} does not exist (an FE model folder holds "
                             "mass.mtx, stiffness.mtx and dofs.json or dofs.csv)")
    return (read_matrix_market(d / "mass.mtx"), read_matrix_market(d / "stiffness.mtx"),
            read_dof_map(dof_file))
