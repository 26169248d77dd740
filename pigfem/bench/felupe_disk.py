"""The sealing disk of ``pigfem bench fem-peer`` built in FElupe: mesh, P2 element, load and
a bordered Newton driver (see :mod:`pigfem.bench.peer` for the comparison and its setup).

FElupe (GPL-3) is imported lazily and only called as a library; nothing of it is copied.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.sparse import linalg as spla

from pigfem.fem.control import BorderedMatrix

__all__ = ["FELUPE_MISSING", "FelupeDisk", "FelupeSweep", "p2_triangle", "stock_gradient_error"]

#: what the bench returns when FElupe cannot be imported
FELUPE_MISSING = "FElupe is not installed (pip install 'pigfem[peer]')"

#: pigfem's force floor of the residual scale, relative to mu x volume / length
_FORCE_FLOOR = 1e-3
#: the step schedule of DiskModel: the whole move first, halved on failure, grown after easy
#: steps (at most to the whole move)
_FIRST_STEP, _MIN_STEP, _GROW, _EASY = 1.0, 1.0 / 512.0, 2.0, 5
#: pigfem's P2 quadrature degree on triangles (2 x order) and on facets (one more)
_INTORDER = 4
#: a shape-function gradient differing from central differences (step 1e-6, error ~1e-10)
#: by more than this is wrong
_GRADIENT_TOL = 1e-6


def _felupe():
    """FElupe, or None when it cannot be imported."""
    try:
        import felupe
    except ImportError:
        return None
    return felupe


def stock_gradient_error(fem=None) -> float:
    """Error of FElupe's ``QuadraticTriangle.gradient`` against its shape functions.

    Parameters
    ----------
    fem : module, optional
        The ``felupe`` module (imported when not given).

    Returns
    -------
    float
        Max difference [-] between the returned gradient and central differences of the
        shape functions (step 1e-6) at three points of the reference triangle.

    Notes
    -----
    FElupe 11.3.0 returns a wrong derivative along ``s`` for the mid-edge point 5 (and so
    for the vertices 0 and 2, which subtract half of it): the linear patch test still
    passes, quadratic fields are differentiated wrongly. The bench then uses
    :func:`p2_triangle` instead.
    """
    fem = fem or _felupe()
    el = fem.element.QuadraticTriangle()
    h = 1e-6
    err = 0.0
    for rs in ((0.1, 0.3), (0.6, 0.2), (0.25, 0.5)):
        x = np.array(rs)
        fd = np.stack(
            [(el.function(x + h * e) - el.function(x - h * e)) / (2 * h) for e in np.eye(2)],
            axis=1,
        )
        err = max(err, float(np.abs(el.gradient(x) - fd).max()))
    return err


def p2_triangle(fem=None):
    """A 6-node quadratic triangle for FElupe, written from the Lagrange shape functions.

    Parameters
    ----------
    fem : module, optional
        The ``felupe`` module (imported when not given).

    Returns
    -------
    felupe.Element
        A user element (``felupe.Element`` subclass) with ``function(rs)`` of shape (6,)
        and ``gradient(rs)`` of shape (6, 2) at reference coordinates ``rs = (r, s)``.

    Notes
    -----
    Same reference triangle and point order as FElupe's ``QuadraticTriangle``: vertices
    (0, 0), (1, 0), (0, 1), then the midpoints of the edges 0-1, 1-2, 2-0. With the
    barycentric coordinates :math:`L = (1 - r - s, r, s)`, vertex :math:`a` has
    :math:`L_a (2 L_a - 1)` and the midpoint of edge :math:`a b` has :math:`4 L_a L_b`.
    """
    fem = fem or _felupe()
    dL = np.array([[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]])  # dL_a / d(r, s)
    edges = ((0, 1), (1, 2), (2, 0))

    class P2Triangle(fem.Element):
        def __init__(self):
            self.points = np.array(
                [[0, 0], [1, 0], [0, 1], [0.5, 0], [0.5, 0.5], [0, 0.5]], dtype=float
            )
            self.cells = np.arange(6).reshape(1, -1)
            self.cell_type = "triangle6"

        def function(self, rs):
            r, s = rs
            L = np.array([1.0 - r - s, r, s])
            mid = [4.0 * L[a] * L[b] for a, b in edges]
            return np.array([*(L * (2.0 * L - 1.0)), *mid])

        def gradient(self, rs):
            r, s = rs
            L = np.array([1.0 - r - s, r, s])
            vert = (4.0 * L - 1.0)[:, None] * dL
            mid = [4.0 * (L[a] * dL[b] + L[b] * dL[a]) for a, b in edges]
            return np.vstack([vert, *mid])

    return P2Triangle()


@dataclass(frozen=True)
class FelupeSweep:
    """A FElupe Fcirc-oversize curve at the load point.

    Attributes
    ----------
    oversizes_pct : tuple of float
        Targets [%].
    fcirc : tuple of float
        Ring load per radian [N/rad] at each target.
    newton_iterations, steps : tuple of int
        Newton iterations and load steps spent on each target.
    runtime_s : float
        Wall time of the sweep [s].
    x : numpy.ndarray
        Nodal displacements (axial, radial) of the last state, shape (points, 2) [m].
    load_factor : float
        Load factor of the last state [-].
    """

    oversizes_pct: tuple[float, ...]
    fcirc: tuple[float, ...]
    newton_iterations: tuple[int, ...]
    steps: tuple[int, ...]
    runtime_s: float
    x: np.ndarray
    load_factor: float


class FelupeDisk:
    """The sealing disk of :class:`pigfem.fem.disk.tip.DiskModel` as a FElupe model.

    Parameters
    ----------
    disk : pigfem.core.sealing_disk.SealingDisk
        Geometry [m] (no chamfer).
    material : pigfem.core.materials.NeoHooke
        Shear and bulk modulus [Pa].
    load : pigfem.fem.disk.tip.TipLoad
        Friction coefficient and rim patch of the dead load.
    size : float
        Element size of :func:`pigfem.mesh.geometry.disk_mesh` [m].
    refine : int
        Refinement levels of the mesh (as ``DiskModel``).
    element : {"auto", "stock", "bench"}
        FElupe's ``QuadraticTriangle``, the bench's :func:`p2_triangle`, or (``"auto"``) the
        stock element when :func:`stock_gradient_error` finds its gradient right.
    solver : {"pigfem", "superlu"}
        The bordered Newton system solved by pigfem's block elimination with the LDL^T of
        the symmetric tangent, or assembled and solved by ``scipy.sparse.linalg.spsolve``
        (SuperLU, FElupe's default linear solver).

    Notes
    -----
    FElupe integrates over the full ring (``2 pi R dA``); its forces are per ring, pigfem's per
    radian, so Fcirc is the radial resultant of the unit load pattern over ``2 pi`` times the
    load factor. The mesh points are ordered as pigfem's P2 DOFs: the mesh vertices, then
    one point per edge of ``skfem.MeshTri.facets`` (its midpoint; the disk's edges are
    straight), so a state maps between the codes without a search.
    """

    def __init__(
        self,
        disk,
        material,
        load,
        *,
        size: float,
        refine: int = 2,
        element: str = "auto",
        solver: str = "pigfem",
    ):
        from skfem.quadrature import get_quadrature
        from skfem.refdom import RefLine, RefTri

        from pigfem.core.axisym import R, Z
        from pigfem.core.errors import InputError
        from pigfem.mesh.geometry import disk_mesh

        fem = _felupe()
        if fem is None:
            raise InputError(FELUPE_MISSING)
        if disk.chamfer > 0:
            raise InputError("the FElupe disk has no chamfer")
        if type(material).__name__ != "NeoHooke":
            raise InputError("the FElupe disk is neo-Hooke: pass a pigfem NeoHooke material")
        self.disk, self.load = disk, load
        mesh = disk_mesh(disk, size=size, refine=refine).mesh
        self.skfem_mesh = mesh
        p, t, f, t2f = mesh.p, mesh.t, mesh.facets, mesh.t2f
        nv = p.shape[1]
        rz = np.hstack([p, 0.5 * (p[:, f[0]] + p[:, f[1]])])
        # FElupe's axisymmetric fields: coordinate 0 axial, 1 radial
        points = np.ascontiguousarray(np.stack([rz[Z], rz[R]], axis=1))
        # edge j of a scikit-fem triangle joins vertices (0, 1), (1, 2), (0, 2); the 6-node
        # triangle wants the midpoints of (0, 1), (1, 2), (2, 0)
        cells = np.stack([t[0], t[1], t[2], nv + t2f[0], nv + t2f[1], nv + t2f[2]], axis=1)
        a, b, c = (points[cells[:, i]] for i in range(3))
        det = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
        # swapping (r, z) mirrors the triangles; FElupe needs them counter-clockwise
        flip = det < 0
        cells[flip] = cells[flip][:, [0, 2, 1, 5, 4, 3]]
        self.points = points
        qx, qw = get_quadrature(RefTri, _INTORDER)
        scheme = fem.quadrature.Scheme(np.ascontiguousarray(qx.T), np.ascontiguousarray(qw))
        self.mesh = fem.Mesh(points, cells, "triangle6")
        if element not in ("auto", "stock", "bench"):
            raise InputError(f"element must be 'auto', 'stock' or 'bench', got {element!r}")
        if solver not in ("pigfem", "superlu"):
            raise InputError(f"solver must be 'pigfem' or 'superlu', got {solver!r}")
        self.solver = solver
        if element == "auto":
            element = "stock" if stock_gradient_error(fem) < _GRADIENT_TOL else "bench"
        self.element = element
        el = fem.element.QuadraticTriangle() if element == "stock" else p2_triangle(fem)
        self.region = fem.Region(self.mesh, el, scheme)
        self.u = fem.FieldAxisymmetric(self.region, dim=2)
        self.field = fem.FieldContainer([self.u])
        self.umat = fem.NeoHooke(mu=float(material.mu), bulk=float(material.bulk))
        self.body = fem.SolidBody(self.umat, self.field)
        n = 2 * points.shape[0]
        self.ndofs = n

        def node_ids(facets):
            return np.unique(np.concatenate([f[0, facets], f[1, facets], nv + facets]))

        clamp = np.concatenate(
            [node_ids(mesh.boundaries["clamp_front"]), node_ids(mesh.boundaries["clamp_back"])]
        )
        fixed = np.zeros(n, dtype=bool)
        fixed[2 * np.unique(clamp)] = True  # axial component only
        self.free = np.flatnonzero(~fixed)
        self.fext = self._rim_load(
            mesh.boundaries["rim"], f, nv, get_quadrature(RefLine, _INTORDER + 1)
        )
        self.fr_unit = -float(self.fext[1::2].sum()) / (2.0 * np.pi)
        rs, th = disk.rs, disk.t
        near = int(np.argmin((points[:, 1] - rs) ** 2 + points[:, 0] ** 2))
        if abs(points[near, 1] - rs) > 1e-9 * rs or abs(points[near, 0]) > 0.25 * th:
            raise InputError("no rim point near the rim centre to drive (mesh too coarse?)")
        self.control = int(np.flatnonzero(self.free == 2 * near + 1)[0])
        self._length = float(np.sqrt(np.ptp(p, axis=1).prod()))
        volume = float(np.sum(2.0 * np.pi * self.u.radius * self.region.dV))
        self._floor = _FORCE_FLOOR * float(material.mu) * volume / self._length

    def _rim_load(self, rim, f, nv, rule):
        """Nodal forces [N] of the unit dead traction on the rim facets (quadratic edges)."""
        from pigfem.core.axisym import R, Z

        s, w = rule[0][0], rule[1]
        pts_rz = self.points[:, ::-1]
        i, j, m = f[0, rim], f[1, rim], nv + rim
        xa, xb = pts_rz[i], pts_rz[j]
        x = xa[:, None, :] + (xb - xa)[:, None, :] * s[None, :, None]  # (edge, q, rz)
        length = np.linalg.norm(xb - xa, axis=1)
        tr, tz = self._traction(x[..., R], x[..., Z])
        shape = np.stack([(1 - s) * (1 - 2 * s), s * (2 * s - 1), 4 * s * (1 - s)])  # a, b, mid
        wdx = 2.0 * np.pi * x[..., R] * w[None, :] * length[:, None]
        fe = np.zeros(self.ndofs)
        for node, nk in zip((i, j, m), shape, strict=True):
            np.add.at(fe, 2 * node + 1, (wdx * nk * tr).sum(axis=1))
            np.add.at(fe, 2 * node, (wdx * nk * tz).sum(axis=1))
        return fe

    def _traction(self, r, z):
        """The unit load pattern of :class:`TipLoad` [Pa]: radial ``-w``, axial ``-mu w``."""
        ld, th = self.load, self.disk.t
        if ld.patch == "rim":
            w = np.ones_like(z)
        else:
            width = ld.corner_fraction * th
            w = np.clip((z - (0.5 * th - width)) / width, 0.0, None)
        return -w, -ld.mu * w

    # ------------------------------------------------------------------ evaluation
    def internal_force(self, x) -> np.ndarray:
        """FElupe's internal forces [N] (full ring) at nodal displacements ``x``.

        Parameters
        ----------
        x : numpy.ndarray, shape (points, 2)
            Axial and radial displacement of every mesh point [m].

        Returns
        -------
        numpy.ndarray, shape (2 points,)
            Interleaved (axial, radial) per point.
        """
        self.u.values[:] = x
        return np.asarray(self.body.assemble.vector(self.field).todense()).ravel()

    def _bordered(self, z, target):
        """Residual, Jacobian and scaled norm of the bordered system at ``z = (q, lam)``."""
        x = np.zeros(self.ndofs)
        x[self.free] = z[:-1]
        lam = z[-1]
        self.u.values[:] = x.reshape(-1, 2)
        fint = np.asarray(self.body.assemble.vector(self.field).todense()).ravel()
        K = self.body.assemble.matrix(self.field)
        fe = lam * self.fext
        r = (fint - fe)[self.free]
        c = z[self.control] - target
        scale = np.linalg.norm(fint) + np.linalg.norm(fe) + self._floor
        rn = max(float(np.linalg.norm(r)) / scale, abs(c) / self._length)
        Kff = K[self.free][:, self.free].tocsr()
        b = -self.fext[self.free]
        if self.solver == "superlu":
            ek = sparse.csr_matrix(([1.0], ([0], [self.control])), shape=(1, self.free.size))
            J = sparse.bmat([[Kff, b[:, None]], [ek, None]], format="csc")
            return np.append(r, c), J, rn
        # pigfem's block elimination and linear solver (LDL^T of the symmetric tangent), so
        # that the two codes differ in their assembly only
        return np.append(r, c), BorderedMatrix(Kff, b, self.control), rn

    def _solve(self, J, r):
        """The Newton correction of the bordered system, None where it is singular."""
        if self.solver == "pigfem":
            return J.solve(r)
        try:
            return spla.spsolve(J, r)
        except RuntimeError:
            return None

    def _newton(self, z, target):
        """Newton on the bordered system; ``(z, iterations)`` or None when it fails."""
        # pigfem's default tolerances, so that both codes stop at the same residual
        from pigfem.fem.newton import DEFAULT_OPTIONS as opt
        from pigfem.fem.newton import STALL_RTOL

        res = []
        with np.errstate(all="ignore"):
            r, J, rn = self._bordered(z, target)
        e0 = dz_prev = None
        for k in range(opt.max_iter + 1):
            res.append(rn)
            if not np.isfinite(rn) or rn > opt.divergence * max(res[0], opt.rtol):
                return None
            energy_ok = k > 0 and abs(float(dz_prev @ r)) <= opt.etol * e0
            if rn <= opt.rtol and (k == 0 or energy_ok):
                return z, k
            if k >= 2 and energy_ok and rn <= STALL_RTOL and rn > 0.1 * res[-2]:
                return z, k
            if k == opt.max_iter:
                return None
            with np.errstate(all="ignore"):
                dz = self._solve(J, r)  # None: a singular tangent
            if dz is None or not np.all(np.isfinite(dz)):
                return None
            dz = -dz
            if e0 is None:
                e0 = max(abs(float(dz @ r)), np.finfo(float).tiny)
            z = z + dz
            dz_prev = dz
            with np.errstate(all="ignore"):  # an inverted element gives NaN: a failed step
                r, J, rn = self._bordered(z, target)
        return None

    def _drive(self, z0, goal, past):
        """Move the control DOF from its value in ``z0`` to ``goal`` [m] in steps.

        ``past`` are earlier converged states (oldest first); a step's first iterate lies on
        the secant of the last two states (in the control value), else it is the last state
        (the bordered Newton's first iteration is then the tangent step). A failed step is
        halved.
        """
        from pigfem.core.errors import ConvergenceError

        k = self.control
        t, z = float(z0[k]), z0
        history = [*past[-2:], z0]
        span = goal - t
        h, hmax = _FIRST_STEP, 1.0
        steps = iters = 0
        while (goal - t) * np.sign(span) > 1e-12 * abs(span):
            t_new = t + h * span
            if (t_new - goal) * np.sign(span) > 0:
                t_new = goal
            za, zb = (history[-2], history[-1]) if len(history) >= 2 else (None, history[-1])
            if za is None or zb[k] == za[k]:
                zp = zb.copy()  # the first bordered iteration is then the tangent step
            else:
                zp = zb + (zb - za) * (t_new - zb[k]) / (zb[k] - za[k])
            out = self._newton(zp, t_new)
            if out is not None:
                z, it = out
                t = t_new
                history = [*history[-2:], z]
                steps, iters = steps + 1, iters + it
                if it <= _EASY:
                    h = min(h * _GROW, hmax)
                continue
            h *= 0.5
            if h < _MIN_STEP:
                raise ConvergenceError(f"FElupe disk: Newton failed at control value {t_new:.6g}")
        return z, steps, iters

    def sweep(self, oversizes_pct) -> FelupeSweep:
        """Fcirc at the oversizes, measured at the rim centre (the load point).

        Parameters
        ----------
        oversizes_pct : sequence of float
            Increasing oversizes [%]; the rim centre moves radially by
            ``-(rs - r_pipe)`` [m].

        Returns
        -------
        FelupeSweep

        Raises
        ------
        pigfem.core.errors.ConvergenceError
            When a step has been halved below 1/512 of its move.
        """
        t0 = time.perf_counter()
        d = self.disk
        r_pipe = np.atleast_1d(d.pipe_radius(np.asarray(oversizes_pct, dtype=float)))
        z = np.zeros(self.free.size + 1)
        converged, fc, its, sts = [], [], [], []
        for rp in r_pipe:
            z, n_steps, n_iter = self._drive(z, -(d.rs - float(rp)), converged[:-1])
            converged = [*converged[-1:], z]
            fc.append(float(z[-1]) * self.fr_unit)
            its.append(n_iter)
            sts.append(n_steps)
        x = np.zeros(self.ndofs)
        x[self.free] = z[:-1]
        return FelupeSweep(
            tuple(float(o) for o in oversizes_pct),
            tuple(fc),
            tuple(its),
            tuple(sts),
            time.perf_counter() - t0,
            x.reshape(-1, 2),
            float(z[-1]),
        )

    # ------------------------------------------------------------------ cross-check
    def to_pigfem(self, model, x) -> np.ndarray:
        """A FElupe nodal field in pigfem's DOF order.

        Parameters
        ----------
        model : pigfem.fem.disk.tip.DiskModel
            The pigfem model on the same mesh.
        x : numpy.ndarray, shape (points, 2)
            Axial and radial values per FElupe point (displacements [m] or forces).

        Returns
        -------
        numpy.ndarray, shape (model.dofs,)
            The same field as pigfem's full DOF vector ((r, z) components).
        """
        ub = model.problem.ubasis
        nv = self.skfem_mesh.p.shape[1]
        out = np.zeros(model.problem.ndofs)
        for comp, col in ((0, 1), (1, 0)):  # pigfem (r, z), FElupe (z, r)
            out[ub.nodal_dofs[comp]] = x[:nv, col]
            out[ub.facet_dofs[comp]] = x[nv:, col]
        return out
