"""A lubricated elastic cylinder on a sliding rigid flat (plane strain, load control).

The half cylinder of :func:`pigfem.mesh.geometry.half_cylinder_mesh` (the set-up of the
Hertz check, :mod:`pigfem.fem.hertz`, here not cut at the symmetry plane: the film is not
symmetric) carries the load ``W`` [N/m] on its cut face through a rigid coupling (free to
move vertically, held horizontally); the flat below slides along ``+x`` at ``U``. Its
refined contact arc is the film grid. The soft-EHL (isoviscous-elastic) line contact of
Herrebrugh, Hooke & O'Donoghue and Hamrock's regime fits, and Martin's rigid cylinder in
the stiff limit, are this model's references.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from pigfem.core.errors import InputError
from pigfem.fem.lubricated.film import Lubricant, martin_load

__all__ = ["CylinderEHL", "LubricatedCylinder", "ehl_line_film"]

#: start of the continuation: Martin's rigid film, times this margin (never thinner)
_START_MARGIN = 1.0
#: the continuation starts at the speed of this elasticity parameter g_E (nearly rigid:
#: the elastic film is a fraction of Martin's) and marches down
START_G_E = 1.5


def ehl_line_film(radius, E, nu, load, speed, eta):
    """Regime films of a lubricated line contact on a rigid flat [m]: rigid and soft.

    Parameters
    ----------
    radius : float
        Cylinder radius ``R`` [m].
    E, nu : float
        Young's modulus [Pa] and Poisson's ratio [-] of the cylinder (the flat is rigid).
    load : float
        Load per metre ``w`` [N/m].
    speed : float
        Sliding speed ``U`` [m/s] (the mean entrainment velocity is ``U/2``).
    eta : float
        Viscosity [Pa s].

    Returns
    -------
    dict
        ``h_min_rigid`` (Martin), ``h_min_soft`` (isoviscous-elastic fit of the minimum
        film), ``h_central_soft`` (Moes's elastic-isoviscous central film) [m], ``g_E`` [-].

    Notes
    -----
    Johnson's regime parameters for line contacts (Johnson, Contact Mechanics, 1985,
    Sec. 7.? and Hamrock, Fundamentals of Fluid Film Lubrication, 2004, Ch. 20) with
    :math:`E' = 2E/(1-\\nu^2)`, :math:`\\bar U = \\eta \\bar u/(E'R)`,
    :math:`W = w/(E'R)`, :math:`g_E = W/\\bar U^{1/2}`, :math:`g_H = (h/R) W/\\bar U`:
    isoviscous-rigid :math:`g_H = 4.9` (Martin), isoviscous-elastic
    :math:`g_H = 3.10\\, g_E^{0.8}` (Herrebrugh 1968), i.e.
    :math:`h_{min}/R = 3.10\\, \\bar U^{0.6} W^{-0.2}`. Central film: Moes's
    elastic-isoviscous asymptote for line contacts (Moes 1992; Venner & Lubrecht 2000)
    :math:`H_c = 2.621 M^{-1/5}` with :math:`U_\\Sigma = 2\\bar U`,
    :math:`M = W U_\\Sigma^{-1/2}`, :math:`H_c = (h_c/R) U_\\Sigma^{-1/2}`.

    Examples
    --------
    >>> from pigfem.fem.lubricated.cylinder import ehl_line_film
    >>> f = ehl_line_film(0.01, 12.25e6, 0.45, 1000.0, 1.0, 0.1)
    >>> round(float(f["g_E"]), 2), round(f["h_min_soft"] * 1e6, 2)
    (8.07, 8.24)
    """
    Ep = 2.0 * E / (1.0 - nu**2)
    U = eta * 0.5 * speed / (Ep * radius)
    W = load / (Ep * radius)
    return {
        "h_min_rigid": 4.9 * U / W * radius,
        "h_min_soft": 3.10 * U**0.6 * W**-0.2 * radius,
        "h_central_soft": 2.621 * (W / np.sqrt(2 * U)) ** -0.2 * np.sqrt(2 * U) * radius,
        "g_E": W / np.sqrt(U),
    }


@dataclass(frozen=True)
class CylinderEHL:
    """One converged speed of the lubricated cylinder (SI units, per metre).

    ``z`` [m], ``h`` [m], ``p`` [Pa] are the film profiles along the flat; ``mu`` the
    friction force on the cylinder over the load; ``load`` the integrated film plus asperity
    pressure (equal to the applied load at convergence).
    """

    speed: float
    h_min: float
    h_central: float
    mu: float
    load: float
    applied_load: float
    fluid_load: float
    iterations: int
    runtime_s: float
    dofs: int
    z: np.ndarray = field(repr=False)
    h: np.ndarray = field(repr=False)
    p: np.ndarray = field(repr=False)

    def summary(self) -> dict:
        """JSON-ready record (profiles as lists)."""
        out = {
            k: float(getattr(self, k))
            for k in ("speed", "h_min", "h_central", "mu", "load", "applied_load", "fluid_load")
        }
        out.update(
            iterations=int(self.iterations),
            runtime_s=float(self.runtime_s),
            dofs=int(self.dofs),
            z=self.z.tolist(),
            h=self.h.tolist(),
            p=self.p.tolist(),
        )
        return out


class LubricatedCylinder:
    """The elastic cylinder pressed on a sliding rigid flat through a lubricant film.

    Parameters
    ----------
    radius : float
        Cylinder radius [m].
    E, nu : float
        Small-strain moduli [Pa], [-] of the cylinder material.
    load : float
        Load per metre [N/m].
    eta : float
        Viscosity [Pa s].
    sigma, Ks, mu_dry : float
        Roughness [m], Greenwood-Williamson number [-] and asperity friction [-]
        (``Ks = 0``: smooth surfaces, the classical EHL problem).
    material : str
        ``linear`` (small strain, as the regime fits), ``svk`` or ``mooney-rivlin``.
    contact_width : float, optional
        Half-width of the film arc [m] (default: 2.5 Hertz half-widths, at least 6 inlet
        lengths of the rigid film).
    size, refine : float, int
        Element size off the contact [m] and halvings on the film arc.
    traction : {"surface", "wall"}
        How the film acts (:data:`pigfem.fem.lubricated.contact.TRACTIONS`).

    Examples
    --------
    A steel-stiff cylinder (R = 10 mm) at 1 m/s: the load is carried by Martin's rigid film.

    >>> from pigfem.fem.lubricated.cylinder import LubricatedCylinder
    >>> cyl = LubricatedCylinder(0.01, 1.2e11, 0.3, 100.0, eta=0.1, refine=3)
    >>> r = cyl.run([1.0])[0]
    >>> bool(abs(r.load / 100.0 - 1) < 1e-6), round(r.h_min * 1e6, 1)
    (True, 21.7)
    >>> bool(abs(cyl.martin(r.h_min, 1.0) / 100.0 - 1) < 0.02)  # a circle, not a parabola
    True
    """

    def __init__(
        self,
        radius: float,
        E: float,
        nu: float,
        load: float,
        *,
        eta: float = 1e-3,
        sigma: float = 1e-7,
        Ks: float = 0.0,
        mu_dry: float = 0.0,
        material: str = "linear",
        contact_width: float | None = None,
        size: float | None = None,
        refine: int = 5,
        traction: str = "surface",
    ):
        from pigfem.analytical.hertz import effective_modulus, hertz_line_contact
        from pigfem.fem.contact import RigidFlat
        from pigfem.fem.hertz import hertz_material
        from pigfem.fem.lubricated.contact import LubricatedContact
        from pigfem.fem.solid import Couple, Fix, PointLoad, SolidProblem
        from pigfem.mesh.geometry import half_cylinder_mesh

        for name, v in (("radius", radius), ("E", E), ("load", load), ("eta", eta)):
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"{name} must be finite and > 0, got {v}")
        self.radius, self.E, self.nu, self.load = float(radius), float(E), float(nu), float(load)
        self.eta = float(eta)
        Es = float(effective_modulus(E, nu))
        a = float(hertz_line_contact(load, radius, Es).half_width)
        self.hertz_half_width = a
        if contact_width is None:
            contact_width = min(0.45 * radius, max(2.5 * a, 0.3 * radius))
        self.contact_width = float(contact_width)
        size = size if size is not None else radius / 8.0
        self.mesh = half_cylinder_mesh(
            radius, size, refine, contact_width=contact_width, quarter=False, order=2
        ).mesh
        conditions = [
            Couple("top", "flat", "y"),
            PointLoad("y", -float(load), coupling="top"),
            Fix("x", 0.0, boundary="flat"),
        ]
        self.problem = SolidProblem(
            self.mesh,
            hertz_material(material, E, nu),
            kinematics="plane_strain",
            order=2,
            conditions=conditions,
        )
        h0 = self.start_gap(1.0)
        self.wall = RigidFlat(point=(0.0, -h0))
        lub = Lubricant(eta=eta, speed=1.0, sigma=sigma, Ks=Ks, mu_dry=mu_dry)
        self.contact = LubricatedContact(
            self.problem, "contact", self.wall, lub, traction=traction
        )
        self.q = None
        self.q_speed = None

    @property
    def dofs(self) -> int:
        return int(self.problem.ndofs)

    def start_gap(self, speed: float) -> float:
        """Martin's rigid minimum film at ``speed`` [m] (the continuation's first guess)."""
        return _START_MARGIN * 2.4475 * self.eta * speed * self.radius / self.load

    def martin(self, h0: float, speed: float) -> float:
        """Martin's load for the film arc's inlet at ``-contact_width`` [N/m]."""
        return martin_load(self.radius, h0, self.eta, speed, inlet=-self.contact_width)

    def run(self, speeds, *, progress=None) -> list[CylinderEHL]:
        """Solve at the given speeds [m/s], marching down from the fastest.

        Raises
        ------
        ConvergenceError
            Naming the last converged speed.
        """
        from pigfem.fem.lubricated.solver import solve_at_speed, speed_continuation

        u = np.asarray(speeds, dtype=float)
        if u.ndim != 1 or u.size == 0 or np.any(~np.isfinite(u)) or np.any(u <= 0):
            raise InputError("speeds must be a non-empty list of positive numbers [m/s]")
        order = np.argsort(-u)
        t0 = time.perf_counter()
        if self.q is None or self.q_speed < u.max():
            from pigfem.fem.contact import RigidFlat

            # start where the film is nearly rigid (Martin's, the body translating onto it)
            g_e = ehl_line_film(self.radius, self.E, self.nu, self.load, u.max(), self.eta)["g_E"]
            start = float(u.max()) * max(1.0, g_e / START_G_E) ** 2
            self.wall = RigidFlat(point=(0.0, -self.start_gap(start)))
            self.contact.obstacle = self.wall
            q0 = np.zeros(self.problem.T.shape[1])
            self.q, its0 = solve_at_speed(self.problem, self.contact, start, q0)
            self.q_speed = start
        else:
            its0 = 0
        out = {}
        times = [time.perf_counter() - t0]

        def record(speed, q, its):
            times.append(time.perf_counter() - t0)
            out[speed] = (q.copy(), its, times[-1] - times[-2])
            if progress is not None:
                progress(speed, q, its)

        path = speed_continuation(
            self.problem, self.contact, self.q, self.q_speed, u[order], progress=record
        )
        self.q, self.q_speed = path.states[-1], path.speeds[-1]
        results = []
        for k, speed in zip(order, path.speeds, strict=True):
            q, its, dt = out[speed]
            if k == order[0]:
                its += its0
            results.append((k, self._result(speed, q, its, dt)))
        results.sort(key=lambda kr: kr[0])
        return [r for _, r in results]

    def _result(self, speed, q, iterations, runtime) -> CylinderEHL:
        self.contact.set_lubricant(speed=float(speed))
        x = self.problem.expand(q, 1.0)
        st = self.contact.film(x, 1.0)
        return CylinderEHL(
            speed=float(speed),
            h_min=st.h_min,
            h_central=st.h_central(),
            mu=st.friction_force / st.normal_force if st.normal_force > 0 else np.nan,
            load=st.normal_force,
            applied_load=self.load,
            fluid_load=st.fluid_force,
            iterations=int(iterations),
            runtime_s=float(runtime),
            dofs=self.dofs,
            z=st.s,
            h=st.h,
            p=st.pressure,
        )
