"""The Hertz cylinder check by FEM: a plane-strain cylinder pressed on a rigid flat.

Thesis App. D.2 pressed two equal half cylinders (R = 2 m, E = 12.25 MPa, nu = 0.45) onto
each other. By symmetry the plane between two equal cylinders stays flat and carries no
shear, so one cylinder on a frictionless rigid flat is the same problem: the same force per
metre ``F`` gives the same half-width and peak pressure (the pair's effective radius
``R/2`` and modulus ``E*/2`` give Hertz's ``a`` and ``p0`` of one cylinder of radius ``R``
on a rigid flat), and the pair's approach is twice the indentation of one cylinder.
pigfem meshes a quarter (the half cylinder cut at its centre, ``x >= 0``) and prescribes
the downward displacement ``indentation`` of the cut face, free to widen, as the thesis did.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from pigfem.core.constants import E_THESIS, NU_THESIS
from pigfem.core.errors import InputError

__all__ = [
    "HERTZ_E",
    "HERTZ_MATERIALS",
    "HERTZ_NU",
    "HERTZ_R",
    "HertzFEM",
    "HertzPoint",
    "hertz_material",
]

#: the thesis's cylinder (App. D.2)
HERTZ_R, HERTZ_E, HERTZ_NU = 2.0, E_THESIS, NU_THESIS
#: refined contact arc beyond Johnson's half-width estimate at the largest indentation
_WIDTH_MARGIN = 1.3
#: the materials of the Hertz check: small strain (Hertz's own), and two large-strain laws
HERTZ_MATERIALS = ("linear", "svk", "mooney-rivlin")


def hertz_material(name: str = "linear", E: float = HERTZ_E, nu: float = HERTZ_NU):
    """The cylinder material: ``linear`` (small strain), ``svk`` or ``mooney-rivlin``.

    Parameters
    ----------
    name : {"linear", "svk", "mooney-rivlin"}
        Material law; Mooney-Rivlin is pigfem's default (C01/C10 = 0.25) with the same
        small-strain moduli.
    E : float
        Young's modulus [Pa].
    nu : float
        Poisson's ratio [-].

    Examples
    --------
    >>> from pigfem.fem.hertz import hertz_material
    >>> type(hertz_material("svk")).__name__, hertz_material().E
    ('StVenantKirchhoff', 12250000.0)
    """
    from pigfem.core.inputs import material_from

    if name not in HERTZ_MATERIALS:
        raise InputError(f"material must be one of {', '.join(HERTZ_MATERIALS)}, got {name!r}")
    return material_from(name, E, nu)


@dataclass(frozen=True)
class HertzPoint:
    """One indentation of the FEM cylinder beside Hertz at the same force.

    Parameters
    ----------
    indentation : float
        Downward displacement of the cut face [m].
    force : float
        Force per metre of the whole cylinder [N/m] (twice the quarter model's).
    half_width, peak_pressure : float
        FEM contact half-width [m] and largest contact pressure [Pa].
    half_width_hertz, peak_pressure_hertz : float
        Hertz's at ``force`` [m], [Pa].
    radius, E, nu : float
        Cylinder [m], [Pa], [-].
    penetration : float
        Largest remaining penetration [m].
    """

    indentation: float
    force: float
    half_width: float
    peak_pressure: float
    half_width_hertz: float
    peak_pressure_hertz: float
    radius: float
    E: float
    nu: float
    penetration: float

    def row(self) -> dict:
        return {k: float(v) for k, v in self.__dict__.items()}


class HertzFEM:
    """Quarter model of the cylinder on a rigid flat (P2, curved order-2 mesh).

    Parameters
    ----------
    material : str or pigfem.core.materials object
        ``linear``, ``svk``, ``mooney-rivlin`` or a material object.
    size : float
        Element size away from the contact [m].
    refine : int
        Halvings of the size on the contact arc.
    contact_width : float, optional
        Half-width of the refined arc [m]; default from ``max_indentation``.
    max_indentation : float
        Largest indentation to be solved [m] (sizes the refined arc).
    radius, E, nu : float
        Cylinder radius [m] and the small-strain moduli [Pa], [-] of ``material`` by name.
    penalty : float, optional
        Contact penalty [Pa/m].
    augmented : bool
        Uzawa iterations (False: pure penalty).

    Notes
    -----
    Compared with Hertz's line contact (thesis Eq. D.12-D.13, Johnson 1985, Sec. 4.3):

    .. math:: a = \\sqrt{\\frac{4 F R}{\\pi E^*}}, \\qquad p_0 = \\sqrt{\\frac{F E^*}{\\pi R}}

    Examples
    --------
    The thesis's cylinder (App. D.2) pressed 10 mm on a coarse mesh: the peak pressure is
    Hertz's within 1 %.

    >>> from pigfem.fem import HertzFEM
    >>> model = HertzFEM(size=0.5, refine=3, max_indentation=0.01)
    >>> point = model.run([0.01])[0]
    >>> round(point.force / 1e3), abs(point.peak_pressure / point.peak_pressure_hertz - 1) < 0.01
    (62, True)
    """

    def __init__(
        self,
        material="linear",
        *,
        size: float = 0.1,
        refine: int = 2,
        contact_width: float | None = None,
        max_indentation: float = 0.5,
        radius: float = HERTZ_R,
        E: float = HERTZ_E,
        nu: float = HERTZ_NU,
        penalty: float | None = None,
        augmented: bool = True,
    ):
        from pigfem.analytical.hertz import cylinder_on_flat
        from pigfem.fem.contact import RigidContact, RigidFlat
        from pigfem.fem.solid import Fix, SolidProblem
        from pigfem.mesh.geometry import half_cylinder_mesh

        self.material = hertz_material(material, E, nu) if isinstance(material, str) else material
        self.radius, self.E, self.nu = float(radius), float(E), float(nu)
        if not (np.isfinite(max_indentation) and 0 < max_indentation < 0.5 * radius + 1e-12):
            raise InputError(f"max_indentation must lie in (0, R/2], got {max_indentation}")
        if contact_width is None:
            try:
                a = float(cylinder_on_flat(max_indentation, radius, E, nu).half_width)
            except InputError:
                a = radius
            h = size / 2**refine
            contact_width = min(0.9 * radius, _WIDTH_MARGIN * a + 2 * h)
        self.mesh = half_cylinder_mesh(
            radius, size, refine, contact_width=contact_width, quarter=True, order=2
        ).mesh
        conditions = [
            Fix("y", -1.0, boundary="flat", ramp=True),
            Fix("x", 0.0, boundary="symmetry"),
        ]
        self.problem = SolidProblem(
            self.mesh, self.material, kinematics="plane_strain", order=2, conditions=conditions
        )
        self.contact = RigidContact(
            self.problem, "contact", RigidFlat(), penalty=penalty, augmented=augmented
        )
        self.size, self.refine, self.contact_width = float(size), int(refine), contact_width
        self.solution, self.timings = None, []

    @property
    def dofs(self) -> int:
        return int(self.problem.ndofs)

    def run(self, indentations, *, steps=None) -> list[HertzPoint]:
        """Solve at increasing indentations [m]; one :class:`HertzPoint` each.

        Raises
        ------
        ConvergenceError
            Naming the last converged indentation [m].
        """
        from pigfem.analytical.hertz import effective_modulus, hertz_line_contact
        from pigfem.fem.contact import solve_contact

        d = np.asarray(indentations, dtype=float)
        if d.ndim != 1 or d.size == 0 or np.any(~np.isfinite(d)) or np.any(d <= 0):
            raise InputError("indentations must be a non-empty list of positive numbers")
        if np.any(np.diff(d) <= 0):
            raise InputError("indentations must increase")
        Es = float(effective_modulus(self.E, self.nu))
        sol, out = None, []
        self.timings = []
        for delta in d:
            t0 = time.perf_counter()
            sol, _ = solve_contact(
                self.problem, [self.contact], float(delta), start=sol, steps=steps
            )
            st = self.contact.state(sol.x, float(delta))
            F = 2.0 * st.normal_force
            h = hertz_line_contact(F, self.radius, Es)
            out.append(
                HertzPoint(
                    indentation=float(delta),
                    force=F,
                    half_width=st.extent[1],
                    peak_pressure=st.peak_pressure,
                    half_width_hertz=float(h.half_width),
                    peak_pressure_hertz=float(h.peak_pressure),
                    radius=self.radius,
                    E=self.E,
                    nu=self.nu,
                    penetration=st.penetration,
                )
            )
            self.timings.append(time.perf_counter() - t0)
        self.solution = sol
        return out

    def profile(self):
        """Contact pressure [Pa] along x [m] of the last solved state (x >= 0)."""
        if self.solution is None:
            raise InputError("profile() needs a solved state: call run() first")
        st = self.contact.state(self.solution.x, self.solution.load_factor)
        return st.position, st.pressure
