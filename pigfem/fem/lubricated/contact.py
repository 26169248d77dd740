"""The lubricated contact of a finite element body with a sliding rigid wall.

A boundary group of a :class:`~pigfem.fem.solid.SolidProblem` faces a rigid straight wall
(:class:`~pigfem.fem.contact.RigidFlat` or :class:`~pigfem.fem.contact.RigidCylinder`) that
slides along itself. The film between them is solved on the body's own deformed boundary
nodes (:mod:`pigfem.fem.lubricated.film`): gap ``g`` to the wall, position ``s`` along it,
film pressure from Reynolds with Swift-Stieber cavitation, asperity pressure from
Greenwood-Williamson. Both pressures act as a follower pressure on the current surface,
the fluid shear and the asperity friction as a traction along the wall, on the current area.

The coupling is monolithic: the film pressure is a function of the displacement through
the Reynolds solve, ``p = p(h(u), s(u))``, so the contact force and its exact tangent
(with the dense film sensitivities ``dp/dh`` and ``dp/ds`` -- the Schur complement of the
Reynolds unknowns in the Newton system on ``(u, p)``) go to the body as one state force
(:meth:`~pigfem.fem.solid.SolidProblem.add_state_force`). One Newton iteration solves the
equilibrium and the Reynolds equation together; the Reynolds unknowns never lag.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy import sparse

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.forms import FacetForms, scatter_matrix, scatter_vector
from pigfem.fem.lubricated.film import Lubricant, film_thickness, solve_film
from pigfem.fem.lubricated.grid import gradient_matrix, path_order, place_columns

__all__ = ["TRACTIONS", "FilmState", "LubricatedContact"]

#: where the film acts: the follower pressure on the body's current surface normal with
#: the body-side shear, or (lubrication approximation, node to wall like the dry contact)
#: the pressure along the wall normal on the current nodal area with the wall-side shear
TRACTIONS = ("surface", "wall")
#: largest value of an off-facet shape function on a facet: zero up to the round-off of
#: the inverse map that places the facet points in a curved (MeshTri2) element
_OFF_FACET_TOL = 1e-9


@dataclass(frozen=True)
class FilmState:
    """The film of one state, nodes ordered along the wall.

    Arrays over the boundary nodes: ``s`` position along the wall [m], ``gap`` to the wall
    [m] (between the mean planes), ``h`` film thickness [m], ``p_fluid``, ``p_asperity``
    [Pa], ``shear`` traction on the body along ``+s`` [Pa], ``cavitated`` mask.
    Resultants per radian (axisymmetric) or per metre (plane strain): ``normal_force``
    (fluid + asperity), ``fluid_force``, ``asperity_force``, ``friction_force`` (the
    tangential force on the body along ``+s``), ``fluid_friction``, ``asperity_friction``.
    """

    s: np.ndarray
    gap: np.ndarray
    h: np.ndarray
    p_fluid: np.ndarray
    p_asperity: np.ndarray
    shear: np.ndarray
    cavitated: np.ndarray
    normal_force: float
    fluid_force: float
    asperity_force: float
    friction_force: float
    fluid_friction: float
    asperity_friction: float

    @property
    def pressure(self) -> np.ndarray:
        """Fluid plus asperity pressure [Pa]."""
        return self.p_fluid + self.p_asperity

    @property
    def h_min(self) -> float:
        """Smallest film thickness [m]."""
        return float(self.h.min())

    def h_central(self) -> float:
        """Film thickness at the peak of the total pressure [m]."""
        return float(self.h[int(np.argmax(self.pressure))])

    def contact_length(self, cut: float) -> float:
        """Length along the wall where the asperity pressure exceeds ``cut`` [Pa] [m].

        The ends are placed where the interpolated ``p_asperity`` crosses ``cut``.
        """
        pa, s = self.p_asperity, self.s
        on = np.flatnonzero(pa > cut)
        if on.size == 0:
            return 0.0

        def cross(i, j):
            if not 0 <= j < s.size:
                return s[i]
            la, lb = np.log(pa[i]), np.log(max(pa[j], 1e-300))
            t = (la - np.log(cut)) / (la - lb)
            return s[i] + t * (s[j] - s[i])

        return float(cross(on[-1], on[-1] + 1) - cross(on[0], on[0] - 1))


class LubricatedContact:
    """Lubricated contact of a boundary group with a sliding rigid wall (a state force).

    Parameters
    ----------
    problem : SolidProblem
        The body; the contact force is registered with it.
    boundary : str or array_like
        Boundary group (or facet indices) facing the wall; its nodes form the film grid.
    obstacle : RigidFlat or RigidCylinder
        The wall (``line(load_factor)`` gives its normal into the body and offset).
    lubricant : Lubricant
        Viscosity, wall speed along ``s``, roughness, boundary pressures.
    E_star : float, optional
        Plane-strain modulus of the asperity law [Pa] (default from the body's moduli).

    Notes
    -----
    With the nodal film pressure :math:`p_a` and shear :math:`\\tau_a` interpolated by the
    boundary shape functions, the force on the body is (Bonet & Wood 2008, Sec. 8.3.1 for
    the follower part; per radian in axisymmetry)

    .. math:: f_b = -\\int p\\, N_b\\, r_c \\operatorname{cof}(F) N\\, dS
              + \\int \\tau\\, N_b\\, t\\, r_c |\\operatorname{cof}(F) N|\\, dS,

    .. math:: \\tau = \\frac{\\eta u}{h} - \\frac h2 \\frac{dp_f}{ds}
              + \\mu_{dry} P_a \\operatorname{sign}(u)

    (body at rest, wall moving with ``u`` along the tangent ``t``; thesis Eq. 5.17-5.18).
    The tangent is exact in the pressure (follower geometry plus the chain rule through
    :math:`dp/dh`, :math:`dp/ds`) and in the local parts of the shear; the dependence of
    the shear on the current area and of the nodal gradient on the grid is left out (a
    higher-order term: the Newton rate stays nearly quadratic).
    """

    def __init__(
        self,
        problem,
        boundary,
        obstacle,
        lubricant: Lubricant,
        *,
        E_star=None,
        traction: str = "surface",
    ):
        from skfem import FacetBasis

        from pigfem.fem.contact import RigidCylinder, RigidFlat

        if not isinstance(obstacle, (RigidFlat, RigidCylinder)):
            raise InputError("obstacle must be a RigidFlat or a RigidCylinder")
        if not isinstance(lubricant, Lubricant):
            raise InputError("lubricant must be a Lubricant")
        if traction not in TRACTIONS:
            raise InputError(f"traction must be one of {TRACTIONS}, got {traction!r}")
        self.problem, self.obstacle, self.lubricant = problem, obstacle, lubricant
        self.traction = traction
        # the shear on the body surface goes with its own normal; the wall-side shear with
        # the wall normal (film momentum: both give the same total force)
        self._poiseuille = -0.5 if traction == "surface" else 0.5
        facets = problem._facets(boundary)
        fb = FacetBasis(problem.mesh, problem.uelement, facets=facets, intorder=problem.intorder)
        self.ff = FacetForms(fb, problem.kinematics, problem.ndofs)
        dofs = problem.ubasis.get_dofs(facets)
        self.dofs = np.vstack([dofs.all("u^1"), dofs.all("u^2")])
        self.X = problem.ubasis.doflocs[:, self.dofs[0]]
        n_nodes = self.dofs.shape[1]
        # scalar shape function of each r-component facet DOF, and its node index
        where = -np.ones(problem.ndofs, dtype=np.int64)
        where[self.dofs[0]] = np.arange(n_nodes)
        V = self.ff.V
        is_r = np.all(V[:, 1] == 0.0, axis=(1, 2)) & np.any(V[:, 0] != 0.0, axis=(1, 2))
        self._rloc = np.flatnonzero(is_r)
        # a facet basis holds all the element's functions; those of nodes off the facet
        # vanish on it (Lagrange), so they drop out of the film interpolation
        self._Nr = V[self._rloc, 0].copy()  # (nr, nf, nq)
        node = where[self.ff.dofs[self._rloc]]  # (nr, nf)
        off = node < 0
        if np.abs(self._Nr[off]).max(initial=0.0) > _OFF_FACET_TOL:
            raise InputError("internal: a facet function off the contact nodes is nonzero")
        self._Nr[off] = 0.0
        self._node = np.where(off, 0, node)
        if E_star is None:
            G, K = problem.model.shear_modulus, problem.model.bulk
            nu = 0.5 if not np.isfinite(K) else (3 * K - 2 * G) / (2 * (3 * K + G))
            E_star = 2.0 * G / (1.0 - nu)
        if not (np.isfinite(E_star) and E_star > 0):
            raise InputError(f"E_star must be finite and > 0 Pa, got {E_star}")
        self.E_star = float(E_star)
        n, _ = obstacle.line(0.0)
        t = np.array([n[1], -n[0]])
        self.order = path_order(problem.mesh, facets, self.X, t)
        self._cols = np.concatenate([self.dofs[0], self.dofs[1]])
        pos = -np.ones(problem.ndofs, dtype=np.int64)
        pos[self._cols] = np.arange(self._cols.size)
        row = pos[self.ff.dofs]
        self._row_on = row >= 0
        self._row = np.where(self._row_on, row, 0)
        self.iterations = 0
        self.coupling = None
        self.window = None
        problem.add_state_force(self.force)

    # ------------------------------------------------------------------ film
    def set_lubricant(self, **changes) -> None:
        """Replace fields of the lubricant (e.g. ``speed``) for the next solve."""
        self.lubricant = replace(self.lubricant, **changes)

    def _geometry(self, x, load_factor):
        n, c = self.obstacle.line(load_factor)
        t = np.array([n[1], -n[0]])
        xc = self.X + x[self.dofs]
        o = self.order
        return n, t, (n @ xc - c)[o], (t @ xc)[o]

    def set_window(self, x, load_factor: float = 1.0) -> tuple[int, int]:
        """Limit the film to the nodes around the closest approach that face the wall.

        From the node nearest to the wall, the window extends along the path while the
        positions along the wall keep increasing: where the surface folds back (a corner
        dragged back by friction, a face turning away) the film ends and the nodes beyond
        see the boundary pressure. Returns the first and last node (wall order).
        """
        _, _, g, s = self._geometry(x, load_factor)
        i = int(np.argmin(g))
        lo = i
        while lo > 0 and s[lo - 1] < s[lo]:
            lo -= 1
        hi = i
        while hi < s.size - 1 and s[hi + 1] > s[hi]:
            hi += 1
        if hi - lo < 2:
            raise InputError("the film window around the closest node has fewer than 3 nodes")
        self.window = (lo, hi)
        return self.window

    def _film_on_window(self, s, h, lub):
        """The film solved on the window, embedded in all nodes (ambient outside)."""
        from pigfem.fem.lubricated.film import FilmSolution

        lo, hi = self.window if self.window is not None else (0, s.size - 1)
        if (lo, hi) == (0, s.size - 1):
            return solve_film(s, h, lub), slice(None)
        w = slice(lo, hi + 1)
        sub = solve_film(s[w], h[w], lub)
        p = np.where(np.arange(s.size) < lo, lub.p_start, lub.p_end)
        p[w] = sub.pressure
        cav = np.zeros(s.size, dtype=bool)
        cav[w] = sub.cavitated
        return FilmSolution(p, cav, None, None, sub.sweeps), w

    def _film_jacobian(self, s, h, film, window):
        """:func:`film_jacobian` on the window, identity rows for the nodes outside."""
        from pigfem.fem.lubricated.film import film_jacobian

        if window == slice(None):
            return film_jacobian(s, h, film.pressure, film.cavitated, self.lubricant)
        n = s.size
        idx = np.arange(n)[window]
        A, Rh, Rs = film_jacobian(
            s[window], h[window], film.pressure[window], film.cavitated[window], self.lubricant
        )
        out = []
        for M, eye in ((A, True), (Rh, False), (Rs, False)):
            M = M.tocoo()
            rows, cols, vals = idx[M.row], idx[M.col], M.data
            if eye:
                rest = np.setdiff1d(np.arange(n), idx)
                rows = np.concatenate([rows, rest])
                cols = np.concatenate([cols, rest])
                vals = np.concatenate([vals, np.ones(rest.size)])
            out.append(sparse.csr_matrix((vals, (rows, cols)), shape=(n, n)))
        return tuple(out)

    def _nodal(self, x, load_factor, derivatives):
        lub = self.lubricant
        n, t, g, s = self._geometry(x, load_factor)
        h, dh = film_thickness(g, lub.sigma) if lub.Ks > 0 else (g, np.ones_like(g))
        film, window = self._film_on_window(s, h, lub)
        pf = film.pressure
        pa, dpa = lub.asperity(g, self.E_star)
        D = gradient_matrix(s, window)
        dpf = D @ pf
        sgn = float(np.sign(lub.speed))
        tau = lub.eta * lub.speed / h + self._poiseuille * h * dpf + lub.mu_dry * sgn * pa
        self._window_slice = window
        return n, t, g, s, h, dh, film, pa, dpa, D, dpf, tau

    def film(self, x, load_factor: float = 1.0) -> FilmState:
        """The :class:`FilmState` of a full DOF vector ``x``.

        The resultants are the wall-normal and tangential components of the nodal forces
        the film puts on the body, split into fluid and asperity parts.
        """
        lub = self.lubricant
        n, t, g, s, h, _, film, pa, _, _, dpf, tau = self._nodal(x, load_factor, False)
        sgn = float(np.sign(lub.speed))
        visc = lub.eta * lub.speed / h + self._poiseuille * h * dpf

        def resultant(p, shear):
            F = self._resultant(x, p, shear)
            return float(n @ F), float(t @ F)

        fluid_n, fluid_t = resultant(film.pressure, visc)
        asp_n, asp_t = resultant(pa, lub.mu_dry * sgn * pa)
        return FilmState(
            s=s,
            gap=g,
            h=h,
            p_fluid=film.pressure,
            p_asperity=pa,
            shear=tau,
            cavitated=film.cavitated,
            normal_force=fluid_n + asp_n,
            fluid_force=fluid_n,
            asperity_force=asp_n,
            friction_force=fluid_t + asp_t,
            fluid_friction=fluid_t,
            asperity_friction=asp_t,
        )

    def _resultant(self, x, p_wall, tau_wall):
        """Total force (2,) on the body of nodal pressure and shear given in wall order."""
        o = self.order
        p_nodes, t_nodes = np.empty_like(p_wall), np.empty_like(tau_wall)
        p_nodes[o], t_nodes[o] = p_wall, tau_wall
        f = self._load_vector(x, p_nodes, t_nodes)
        return np.array([f[self.dofs[0]].sum(), f[self.dofs[1]].sum()])

    def _load_vector(self, x, p_nodes, tau_nodes, surface=None):
        ff = self.ff
        if self.traction == "wall":
            n, _ = self.obstacle.line(1.0)
            t = np.array([n[1], -n[0]])
            w = self._current_weights(x)
            f = np.zeros(ff.ndofs)
            for c in (0, 1):
                np.add.at(f, self.dofs[c], (p_nodes * n[c] + tau_nodes * t[c]) * w)
            return f
        n, _ = self.obstacle.line(1.0)
        t = np.array([n[1], -n[0]])
        a, _ = surface if surface is not None else self._surface(x)
        area = np.linalg.norm(a, axis=0)
        pq = self._at_quadrature(p_nodes)
        tq = self._at_quadrature(tau_nodes)
        fe = -np.einsum("aiEq,iEq,Eq->aE", ff.V, pq * a, ff.ds)
        fe += np.einsum("aiEq,i,Eq->aE", ff.V, t, tq * area * ff.ds)
        return scatter_vector(ff.dofs, fe, ff.ndofs)

    # ------------------------------------------------------------------ forces
    def _surface(self, x):
        """``r_c cof(F) N`` at the facet quadrature points and its variation per DOF."""
        ff = self.ff
        ue = x[ff.dofs]
        H = np.einsum("aE,aijEq->ijEq", ue, ff.G)
        u = np.einsum("aE,aiEq->iEq", ue, ff.V)
        F = np.eye(2)[:, :, None, None] + H
        N = ff.N
        cofN = np.stack([F[1, 1] * N[0] - F[1, 0] * N[1], -F[0, 1] * N[0] + F[0, 0] * N[1]])
        axi = self.problem.kinematics == "axisymmetric"
        rc = ff.r + u[0] if axi else 1.0
        G = ff.G
        dcof = np.stack(
            [G[:, 1, 1] * N[0] - G[:, 1, 0] * N[1], -G[:, 0, 1] * N[0] + G[:, 0, 0] * N[1]],
            axis=1,
        )
        d = rc * dcof
        if axi:
            d = d + ff.V[:, 0][:, None] * cofN[None]
        return rc * cofN, d

    def _at_quadrature(self, nodal):
        """Nodal values (ordered as the DOF columns) at the facet quadrature points."""
        return np.einsum("jEq,jE->Eq", self._Nr, nodal[self._node])

    def _current_weights(self, x):
        """Lumped current area per node (per radian or metre) [m^2/rad or m]."""
        a, _ = self._surface(x)
        area = np.linalg.norm(a, axis=0)
        fe = np.einsum("jEq,Eq->jE", self._Nr, area * self.ff.ds)
        w = np.zeros(self.dofs.shape[1])
        np.add.at(w, self._node, fe)
        return w

    def force(self, x, load_factor: float = 1.0, tangent: bool = True):
        """Film and asperity force on the body [N/rad or N/m] and its local tangent.

        The tangent returned is the part at fixed film pressure (follower geometry,
        asperity law, local shear); the film pressure's coupling is left in
        :attr:`coupling` for :class:`~pigfem.fem.lubricated.solver.FilmJacobian`, which
        solves with the exact tangent through the sparse extended system on ``(u, p)``.
        """

        n, t, _, s, h, dh, film, pa, dpa, D, dpf, tau = self._nodal(x, load_factor, False)
        self.iterations += 1
        o = self.order
        p_nodes = np.empty_like(pa)
        tau_nodes = np.empty_like(pa)
        p_nodes[o] = film.pressure + pa
        tau_nodes[o] = tau
        ff = self.ff
        surface = self._surface(x)
        f = self._load_vector(x, p_nodes, tau_nodes, surface)
        if not np.all(np.isfinite(f)):
            raise ConvergenceError("lubricated contact: non-finite film force")
        if not tangent:
            self.coupling = None
            return f, None
        a, da = surface
        area = np.linalg.norm(a, axis=0)
        shape = (ff.ndofs, ff.ndofs)
        if self.traction == "wall":
            return f, self._wall_tangent(x, n, t, s, h, dh, film, pa, dpa, D, dpf, tau, a, da)
        pq = self._at_quadrature(p_nodes)
        ke = -np.einsum("aiEq,biEq,Eq->abE", ff.V, da, pq * ff.ds)
        K = scatter_matrix(ff.dofs, ff.dofs, ke, shape)
        nn = self.dofs.shape[1]
        # d f / d p_k, d f / d tau_k on the contact DOFs (rows: _cols order), wall order
        Bp = self._node_matrix(-np.einsum("aiEq,jEq,iEq,Eq->ajE", ff.V, self._Nr, a, ff.ds), nn)
        Bt = self._node_matrix(
            np.einsum("aiEq,jEq,i,Eq->ajE", ff.V, self._Nr, t, area * ff.ds), nn
        )
        Bp, Bt = Bp[:, o], Bt[:, o]
        local_t = self._local_shear(h, dh, dpf, dpa)
        # local part: asperity pressure and shear in the gap g = n . (X + u)
        loc = (Bp @ sparse.diags(dpa) + Bt @ sparse.diags(local_t)).tocoo()
        cols = np.concatenate([self.dofs[0][o], self.dofs[1][o]])
        Kloc = sparse.csr_matrix(
            (
                np.concatenate([loc.data * n[0], loc.data * n[1]]),
                (
                    np.tile(self._cols[loc.row], 2),
                    np.concatenate([cols[loc.col], cols[nn + loc.col]]),
                ),
            ),
            shape=shape,
        )
        # coupling through the film pressure: df = Cf dp, Reynolds A dp + E du = 0
        Cf = (Bp + self._poiseuille * Bt @ (sparse.diags(h) @ D)).tocoo()
        Cfull = sparse.csr_matrix((Cf.data, (self._cols[Cf.row], Cf.col)), shape=(ff.ndofs, nn))
        A, Rh, Rs = self._film_jacobian(s, h, film, self._window_slice)
        Rg = Rh @ sparse.diags(dh)
        E = sparse.hstack([Rg * n[0] + Rs * t[0], Rg * n[1] + Rs * t[1]]).tocsr()
        Efull = place_columns(E, cols, ff.ndofs)
        self.coupling = (Cfull, A, Efull)
        return f, (K + Kloc).tocsr()

    def _local_shear(self, h, dh, dpf, dpa):
        """``d tau / d g`` at fixed film pressure [Pa/m] (wall order)."""
        lub = self.lubricant
        sgn = float(np.sign(lub.speed))
        return (
            -lub.eta * lub.speed / h**2 * dh + self._poiseuille * dh * dpf + lub.mu_dry * sgn * dpa
        )

    def _wall_tangent(self, x, n, t, s, h, dh, film, pa, dpa, D, dpf, tau, a, da):
        """Local tangent of the node-to-wall film force; the coupling in :attr:`coupling`."""

        ff = self.ff
        o = self.order
        nn = o.size
        shape = (ff.ndofs, ff.ndofs)
        w = self._current_weights(x)[o]  # wall order
        # d w_k / d x: the lumped current area of node k on the deformed facets
        unit = a / np.linalg.norm(a, axis=0)
        be = np.einsum("jEq,iEq,biEq,Eq->jbE", self._Nr, unit, da, ff.ds)
        rows = np.broadcast_to(self._node[:, None, :], be.shape)
        cols = np.broadcast_to(ff.dofs[None, :, :], be.shape)
        dW = sparse.csr_matrix((be.ravel(), (rows.ravel(), cols.ravel())), shape=(nn, ff.ndofs))
        dW = dW[o]  # rows in wall order
        dof_r, dof_z = self.dofs[0][o], self.dofs[1][o]
        ptot = film.pressure + pa
        blocks = []
        for c, dofs_c in ((0, dof_r), (1, dof_z)):
            coef = ptot * n[c] + tau * t[c]
            K1 = sparse.diags(coef) @ dW  # area change
            # local pressure/shear change with the gap of the node itself
            loc = w * (dpa * n[c] + self._local_shear(h, dh, dpf, dpa) * t[c])
            K2 = sparse.csr_matrix(
                (
                    np.concatenate([loc * n[0], loc * n[1]]),
                    (np.tile(np.arange(nn), 2), np.concatenate([dof_r, dof_z])),
                ),
                shape=(nn, ff.ndofs),
            )
            blocks.append(((K1 + K2).tocoo(), dofs_c))
        K = sparse.csr_matrix(shape)
        for M, dofs_c in blocks:
            K = K + sparse.csr_matrix((M.data, (dofs_c[M.row], M.col)), shape=shape)
        # df / dp_f (wall order): normal part and the Poiseuille shear through D
        Cr = sparse.diags(w * n[0]) + t[0] * self._poiseuille * sparse.diags(w * h) @ D
        Cz = sparse.diags(w * n[1]) + t[1] * self._poiseuille * sparse.diags(w * h) @ D
        Cr, Cz = Cr.tocoo(), Cz.tocoo()
        Cfull = sparse.csr_matrix(
            (
                np.concatenate([Cr.data, Cz.data]),
                (np.concatenate([dof_r[Cr.row], dof_z[Cz.row]]), np.concatenate([Cr.col, Cz.col])),
            ),
            shape=(ff.ndofs, nn),
        )
        A, Rh, Rs = self._film_jacobian(s, h, film, self._window_slice)
        Rg = Rh @ sparse.diags(dh)
        E = sparse.hstack([Rg * n[0] + Rs * t[0], Rg * n[1] + Rs * t[1]]).tocsr()
        self.coupling = (Cfull, A, place_columns(E, np.concatenate([dof_r, dof_z]), ff.ndofs))
        return K.tocsr()

    def _node_matrix(self, be, nn):
        """Scatter ``(a, j, E)`` facet entries into a sparse ``(2 n_nodes, n_nodes)`` matrix.

        Rows are the contact DOFs in the order of ``_cols`` (all u_r, then all u_z).
        """
        be = be * self._row_on[:, None, :]
        rows = np.broadcast_to(self._row[:, None, :], be.shape)
        cols = np.broadcast_to(self._node[None, :, :], be.shape)
        return sparse.csr_matrix((be.ravel(), (rows.ravel(), cols.ravel())), shape=(2 * nn, nn))
