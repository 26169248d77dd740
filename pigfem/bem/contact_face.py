"""The rim face of the BEM lubrication model: film-height residual and its Jacobian.

The contact face (chamfer and land) of a clamped plane-strain BEM body carries tractions
that depend on the film height ``h`` at its nodes. Because the BEM is linear, the radial
displacement of the face is ``u_y = C t`` with a compliance ``C`` computed once (one LU
factorization, one solve per contact traction component), and the coupled problem is the
small dense system ``R(h) = h + y + C t(h) - r = 0`` (thesis Eq. 7.2).

Two traction laws:

- ``"coulomb"``: pressure ``Pa + Pf`` along the inward normal; tangentially the asperity
  friction ``mu_dry Pa`` and the fluid shear ``eta u / h + (h/2) dPf/dx``, opposing the pig's
  motion;
- ``"thesis"``: thesis Eq. (7.3)-(7.4) as written, ``fx = -nx (mu_dry Pa + Pf)``,
  ``fy = -ny (Pa + Pf)``: no friction on the flat land, where ``nx = 0``.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import solve_banded

from pigfem.bem.assembly import BoundaryConditions, assemble, shear_modulus, solve_system
from pigfem.bem.geometry import BoundaryMesh
from pigfem.core.errors import InputError
from pigfem.lubrication.reynolds import reynolds_pressure

__all__ = [
    "CAVITATION_WIDTH",
    "FILM_FLOOR",
    "LAWS",
    "ContactFace",
    "node_integrals",
    "reynolds_sensitivity",
]

#: floor of the fluid film thickness in units of sigma (the thesis replaces h < 0 by sigma/10)
FILM_FLOOR = 0.1
#: width of the rounded cavitation clip, as a fraction of the asperity pressure at h = 0
CAVITATION_WIDTH = 1e-3
#: traction laws on the contact face
LAWS = ("coulomb", "thesis")


def _end_weights(mesh: BoundaryMesh, first_el: int, node_a: int, node_b: int, xi_end: float):
    """Weights of two nodes giving the linear extrapolation of a field to an element end."""
    xk = mesh.xi[first_el]
    n2 = (xi_end - xk[0]) / (xk[1] - xk[0])
    return {node_a: 1.0 - n2, node_b: n2}


def reynolds_sensitivity(x, H, p, eta, usum):
    """``dp/dH`` of the conservative FV Reynolds scheme (interior nodes x all nodes)."""
    dx = np.diff(x)
    hm = 0.5 * (H[1:] + H[:-1])
    k = hm**3 / (12.0 * eta * dx)
    dk = 3.0 * hm**2 / (12.0 * eta * dx)
    dp = np.diff(p)
    n = len(x)
    m = n - 2
    # F_i = q_{i+1/2} - q_{i-1/2}, q_f = -k_f dp_f + usum/2 hm_f
    ab = np.zeros((3, m))
    ab[1] = k[:-1] + k[1:]
    ab[0, 1:] = -k[1:-1]
    ab[2, :-1] = -k[1:-1]
    dq = 0.5 * (-dk * dp + 0.5 * usum)  # dq_f / dH_left = dq_f / dH_right
    FH = np.zeros((m, n))
    i = np.arange(m)
    FH[i, i + 1] += dq[1:]
    FH[i, i + 2] += dq[1:]
    FH[i, i] -= dq[:-1]
    FH[i, i + 1] -= dq[:-1]
    # F(p, H) = 0 gives dp/dH = -F_p^-1 F_H
    return -solve_banded((1, 1), ab, FH)


def node_integrals(mesh: BoundaryMesh) -> np.ndarray:
    """``int N_n dS`` for every node [m] (exact for linear shape functions)."""
    xk = mesh.xi
    # N_2 = (xi - xi_1) / (xi_2 - xi_1) integrates to -2 xi_1 / (xi_2 - xi_1) over [-1, 1]
    d = xk[:, 1] - xk[:, 0]
    i2 = (0.0 - 2.0 * xk[:, 0]) / d
    i1 = 2.0 - i2
    w = 0.5 * mesh.lengths[:, None] * np.stack([i1, i2], axis=1)
    return np.bincount(mesh.conn.ravel(), weights=w.ravel(), minlength=mesh.n_nodes)


class ContactFace:
    """Residual ``R(h)`` [m] of the film height on a clamped BEM body's contact face.

    Parameters
    ----------
    mesh : BoundaryMesh
        The body; polygon edges ``contact_edges`` form the face, ``clamp_edges`` are fixed.
    E, nu : float
        Young's modulus [Pa] and Poisson's ratio [-].
    contact_edges, clamp_edges : tuple of int
        Polygon edge indices.
    wall : float
        Radial position of the rigid wall ``r`` [m].
    face_ends : tuple of float
        Axial positions [m] of the face's two ends (Reynolds boundaries, ambient pressure).
    law : {"coulomb", "thesis"}
        Traction law (module docstring).
    """

    def __init__(self, mesh, E, nu, contact_edges, clamp_edges, wall, face_ends, law):
        if law not in LAWS:
            raise InputError(f"traction law must be one of {LAWS}, got {law!r}")
        self.mesh, self.wall, self.law = mesh, float(wall), law
        n = mesh.n_nodes
        contact = mesh.nodes_on(contact_edges)
        contact = contact[np.argsort(mesh.nodes[contact, 0])]  # increasing x
        self.contact, self.nc = contact, len(contact)
        self.clamp = mesh.nodes_on(clamp_edges)
        bc = BoundaryConditions.traction_free(n).with_displacement(self.clamp, 0.0)
        known = bc.displacement_known.ravel()
        mats = assemble(mesh, nu)
        gmod = shear_modulus(E, nu)
        A = np.where(known[None, :], -mats.G / gmod, mats.H)
        cdofs = np.stack([2 * contact, 2 * contact + 1], axis=1).ravel()
        self.X = solve_system(A, mats.G[:, cdofs] / gmod)  # unknowns per unit traction
        self.C = self.X[2 * contact + 1]  # u_y at the contact nodes, shape (nc, 2 nc)
        self.xs, self.ys = mesh.nodes[contact, 0], mesh.nodes[contact, 1]
        self.normal = mesh.normals[contact]
        tangent = np.stack([self.normal[:, 1], -self.normal[:, 0]], axis=1)
        self.tangent = tangent * np.sign(tangent[:, :1])  # along +x
        # Reynolds grid: the face ends (values extrapolated on their elements) + the nodes
        x_lo, x_hi = sorted(face_ends)
        ext = np.zeros((self.nc + 2, self.nc))
        ext[1:-1] = np.eye(self.nc)
        pos = {node: j for j, node in enumerate(contact)}
        face_el = np.flatnonzero(np.isin(mesh.edge_of_element, contact_edges))
        for row, x_end in ((0, x_lo), (self.nc + 1, x_hi)):
            d = np.abs(mesh.ends[face_el, :, 0] - x_end)
            el_local, side = np.unravel_index(np.argmin(d), d.shape)
            el = face_el[el_local]
            a, b = mesh.conn[el]
            for node, w in _end_weights(mesh, el, a, b, 2.0 * side - 1.0).items():
                ext[row, pos[node]] += w
        self.ext = ext
        self.xg = np.concatenate([[x_lo], self.xs, [x_hi]])
        self.set_params(None)

    def set_params(self, inp) -> None:
        """Set the load parameters (an object with ``sigma, eta, u, mu_dry, asperity_scale``)."""
        self.inp = inp

    def _film(self, h):
        """Fluid film thickness ``h`` smoothly floored at ``FILM_FLOOR sigma``, and its slope."""
        hc = FILM_FLOOR * self.inp.sigma
        z = (h - hc) / hc
        return hc + hc * np.logaddexp(0.0, z), 0.5 * (1.0 + np.tanh(0.5 * z))

    def tractions(self, h):
        """Contact tractions [Pa] (nc, 2) and the pressures behind them."""
        inp = self.inp
        hf, _ = self._film(h)
        H, _ = self._film(self.ext @ h)
        # the wall moves at -u past the disk
        praw = reynolds_pressure(self.xg, H, inp.eta, -inp.u, 0.0, 0.0)
        pg, _ = self._cavitation(praw)
        pf = pg[1:-1]
        pa = inp.asperity_scale * np.exp(-h / inp.sigma)
        if self.law == "thesis":
            nx, ny = self.normal[:, 0], self.normal[:, 1]
            tr = np.stack([-nx * (inp.mu_dry * pa + pf), -ny * (pa + pf)], axis=1)
        else:
            dpdx = np.gradient(pg, self.xg)[1:-1]
            ft = inp.mu_dry * pa * self.direction + inp.eta * inp.u / hf + 0.5 * hf * dpdx
            tr = -(pa + pf)[:, None] * self.normal - ft[:, None] * self.tangent
        return tr, pa, pf, praw, H

    def _cavitation(self, p):
        """Half-Sommerfeld ``max(p, 0)``, rounded (C1) on ``0 < p < CAVITATION_WIDTH Pa(0)``.

        On the rounding interval ``f = 2 p^2 / w - p^3 / w^2``, which meets ``0`` and ``p``
        with matching slopes, so ``f`` is exactly ``max(p, 0)`` outside it.
        """
        w = CAVITATION_WIDTH * self.inp.asperity_scale
        q = np.clip(p / w, 0.0, 1.0)
        f = np.where(p >= w, p, w * (2.0 * q**2 - q**3))
        slope = np.where(p >= w, 1.0, 4.0 * q - 3.0 * q**2)
        return f, slope

    @property
    def direction(self) -> float:
        """Sign of the pig's motion (friction opposes it); +1 at rest."""
        return -1.0 if self.inp.u < 0 else 1.0

    def residual(self, h):
        """``R = h + y + u_y(t(h)) - r`` [m] and the state behind it."""
        state = self.tractions(h)
        return h + self.ys + self.C @ state[0].ravel() - self.wall, state

    def jacobian(self, h, state):
        """``dR/dh`` (the lagged shear from ``dPf/dx`` left out)."""
        inp = self.inp
        _, pa, _, pg, H = state
        hf, dhf = self._film(h)
        _, dH = self._film(self.ext @ h)
        dpg = reynolds_sensitivity(self.xg, H, pg, inp.eta, -inp.u)
        _, slope = self._cavitation(pg[1:-1])
        dpf = slope[:, None] * (dpg * dH[None, :]) @ self.ext
        dpa = np.diag(-pa / inp.sigma)
        if self.law == "thesis":
            nx, ny = self.normal[:, 0:1], self.normal[:, 1:2]
            dtr = np.stack([-nx * (inp.mu_dry * dpa + dpf), -ny * (dpa + dpf)], axis=1)
        else:
            dft = inp.mu_dry * self.direction * dpa - np.diag(inp.eta * inp.u * dhf / hf**2)
            dtr = -self.normal[:, :, None] * (dpf + dpa)[:, None, :]
            dtr -= self.tangent[:, :, None] * dft[:, None, :]
        return np.eye(self.nc) + self.C @ dtr.reshape(2 * self.nc, self.nc)

    def forces(self, tr):
        """Contact load and clamp reaction [N/m], each ``(axial, radial)``."""
        nint = node_integrals(self.mesh)
        clamp_t = (self.X @ tr.ravel()).reshape(self.mesh.n_nodes, 2)[self.clamp]
        load = (nint[self.contact, None] * tr).sum(axis=0)
        reaction = (nint[self.clamp, None] * clamp_t).sum(axis=0)
        return load, reaction
