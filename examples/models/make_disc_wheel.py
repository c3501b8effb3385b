"""Generate the disc-wheel FE MODEL shipped in examples/models/disc_wheel/.

A MODEL for tests and demos, not a real wheel: a free-free annular steel disc in plane
stress (in-plane motion only: radial and circumferential), a thin web (0.1 m hub radius
to 0.40 m, 25 mm thick) and a thick rim (0.40 to 0.46 m, 130 mm wide), meshed with
bilinear quadrilaterals on a polar grid that is uniform in theta (so the pairs of modes
with n nodal diameters are exactly degenerate). Consistent mass, 2 x 2 Gauss integration.

Units: SI (kg, N/m, m). Coordinates: x horizontal, y vertical pointing DOWN (positive
down, like the rest of modalcpp), origin at the centre. DOF 2 i is the x displacement of
node i and DOF 2 i + 1 its y displacement; node i = ring * N_THETA + j sits at radius
RADII[ring] and angle theta_j = 2 pi j / N_THETA measured from +x towards +y (down), so
j = N_THETA / 4 is the bottom of the wheel.

Named DOFs: "contact" is the vertical DOF of the outer-rim node at the bottom (where the
wheel touches the rail); "hub" are the vertical DOFs of all inner-ring nodes (the axle
load, shared equally).

Run: python3 examples/models/make_disc_wheel.py [OUTDIR]   (deterministic; numpy, scipy)
"""

from __future__ import annotations

import json
import pathlib
import sys

import numpy as np
import scipy.io
import scipy.sparse as sp

E = 2.1e11           # Pa
NU = 0.3             # -
RHO = 7850.0         # kg/m^3
HUB_RADIUS = 0.10    # m
WEB_OUTER = 0.40     # m, where the rim starts
RIM_OUTER = 0.46     # m, rolling radius
WEB_THICKNESS = 0.025  # m (plane-stress thickness of the web)
RIM_WIDTH = 0.13       # m (plane-stress thickness of the rim)
N_THETA = 128          # elements around
N_WEB = 11             # radial elements in the web
N_RIM = 4              # radial elements in the rim

# Radial node positions (m): the web graded towards the hub, the rim uniform.
_web = HUB_RADIUS * (WEB_OUTER / HUB_RADIUS) ** (np.arange(N_WEB + 1) / N_WEB)
RADII = np.concatenate([_web, np.linspace(WEB_OUTER, RIM_OUTER, N_RIM + 1)[1:]])


def element_matrices(xy: np.ndarray, thickness: float) -> tuple[np.ndarray, np.ndarray]:
    """8 x 8 stiffness and consistent mass of a bilinear plane-stress quad (corners xy,
    counter-clockwise in the (x, y) plane), DOF order [u1, v1, u2, v2, ...]."""
    d = E / (1.0 - NU**2) * np.array([[1.0, NU, 0.0], [NU, 1.0, 0.0], [0.0, 0.0, (1.0 - NU) / 2]])
    g = 1.0 / np.sqrt(3.0)
    ke = np.zeros((8, 8))
    me = np.zeros((8, 8))
    for xi in (-g, g):
        for eta in (-g, g):
            n = 0.25 * np.array([(1 - xi) * (1 - eta), (1 + xi) * (1 - eta),
                                 (1 + xi) * (1 + eta), (1 - xi) * (1 + eta)])
            dn = 0.25 * np.array([[-(1 - eta), (1 - eta), (1 + eta), -(1 + eta)],
                                  [-(1 - xi), -(1 + xi), (1 + xi), (1 - xi)]])
            jac = dn @ xy
            det = np.linalg.det(jac)
            if det <= 0.0:
                raise RuntimeError("element with non-positive Jacobian")
            dxy = np.linalg.solve(jac, dn)
            b = np.zeros((3, 8))
            b[0, 0::2] = dxy[0]
            b[1, 1::2] = dxy[1]
            b[2, 0::2] = dxy[1]
            b[2, 1::2] = dxy[0]
            ke += thickness * det * b.T @ d @ b
            nn = np.zeros((2, 8))
            nn[0, 0::2] = n
            nn[1, 1::2] = n
            me += RHO * thickness * det * nn.T @ nn
    return ke, me


def assemble() -> tuple[sp.csc_matrix, sp.csc_matrix, np.ndarray]:
    rings = RADII.size
    theta = 2.0 * np.pi * np.arange(N_THETA) / N_THETA
    nodes = np.array([[r * np.cos(t), r * np.sin(t)] for r in RADII for t in theta])
    rows, cols, kv, mv = [], [], [], []
    for ring in range(rings - 1):
        thickness = WEB_THICKNESS if RADII[ring + 1] <= WEB_OUTER + 1e-12 else RIM_WIDTH
        for j in range(N_THETA):
            jn = (j + 1) % N_THETA
            corners = [ring * N_THETA + j, (ring + 1) * N_THETA + j,
                       (ring + 1) * N_THETA + jn, ring * N_THETA + jn]
            ke, me = element_matrices(nodes[corners], thickness)
            dofs = np.array([[2 * c, 2 * c + 1] for c in corners]).ravel()
            rows.append(np.repeat(dofs, 8))
            cols.append(np.tile(dofs, 8))
            kv.append(ke.ravel())
            mv.append(me.ravel())
    n = 2 * nodes.shape[0]
    r, c = np.concatenate(rows), np.concatenate(cols)
    K = sp.csc_matrix((np.concatenate(kv), (r, c)), shape=(n, n))
    M = sp.csc_matrix((np.concatenate(mv), (r, c)), shape=(n, n))
    # exact symmetry (assembly round-off)
    K = ((K + K.T) * 0.5).tocsc()
    M = ((M + M.T) * 0.5).tocsc()
    return M, K, nodes


def named_dofs() -> dict[str, list[int]]:
    outer = RADII.size - 1
    contact_node = outer * N_THETA + N_THETA // 4   # theta = pi/2: the bottom (y down)
    hub = [2 * j + 1 for j in range(N_THETA)]        # inner ring, vertical DOFs
    return {"contact": [2 * contact_node + 1], "hub": hub}


def write(outdir: pathlib.Path) -> None:
    outdir.mkdir(parents=True, exist_ok=True)
    M, K, nodes = assemble()
    comment = "disc_wheel MODEL (not a real wheel), generated by examples/models/make_disc_wheel.py"
    scipy.io.mmwrite(str(outdir / "mass.mtx"), M, comment=comment + "; mass matrix, kg",
                     field="real", precision=17, symmetry="symmetric")
    scipy.io.mmwrite(str(outdir / "stiffness.mtx"), K, comment=comment + "; stiffness matrix, N/m",
                     field="real", precision=17, symmetry="symmetric")
    dofs = named_dofs()
    (outdir / "dofs.json").write_text(json.dumps(dofs, indent=1) + "\n")
    with open(outdir / "dofs.csv", "w") as f:
        f.write("name,dof\n")
        for name, idx in dofs.items():
            for i in idx:
                f.write(f"{name},{i}\n")
    print(f"{outdir}: {M.shape[0]} DOFs, {nodes.shape[0]} nodes, nnz(K) = {K.nnz}, "
          f"mass = {M.sum() / 2:.2f} kg")


if __name__ == "__main__":
    here = pathlib.Path(__file__).resolve().parent
    write(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else here / "disc_wheel")
