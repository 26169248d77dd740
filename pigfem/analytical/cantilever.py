"""The end-loaded plane-strain cantilever of thesis Table 6.1 and its exact elasticity solution.

The beam ``0 <= x <= L``, ``-h/2 <= y <= h/2`` is clamped at ``x = 0`` and carries the end
load ``P`` at ``x = L``. The exact solution (Timoshenko & Goodier 1970, Sec. 21; plane strain
through ``E -> E/(1-nu^2)``, ``nu -> nu/(1-nu)``) is a cubic polynomial, so a solver given its
boundary data shows pure discretization error: the BEM (:mod:`pigfem.bem.beam`) and the FEM
(:mod:`pigfem.fem.cantilever`) are both checked against it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import InputError

__all__ = [
    "CLAMPS",
    "TABLE_6_1",
    "CantileverProblem",
    "exact_displacement",
    "exact_stress",
    "tip_deflection",
]

CLAMPS = ("face", "axis")


@dataclass(frozen=True)
class CantileverProblem:
    """Plane-strain cantilever ``0 <= x <= L``, ``-h/2 <= y <= h/2``, clamped at ``x = 0``.

    Parameters
    ----------
    E : float
        Young's modulus [Pa].
    nu : float
        Poisson's ratio [-] (0.5 allowed).
    h : float
        Height [m].
    L : float
        Length [m].
    P : float
        End load [N/m] (per unit depth), acting in ``-y`` at ``x = L``.

    Notes
    -----
    The defaults are thesis Table 6.1, with the second moment of area per unit depth and the
    plane-strain modulus of Eq. 6.33-6.34:

    .. math:: I = \\frac{h^3}{12}, \\qquad E^* = \\frac{E}{1 - \\nu^2}

    Examples
    --------
    >>> from pigfem.analytical.cantilever import CantileverProblem
    >>> pb = CantileverProblem(nu=0.3)
    >>> pb.L, pb.h, round(pb.E_plane_strain / 1e6, 2), round(pb.I, 6)
    (5.0, 1.0, 1098.9, 0.083333)
    """

    E: float = 1000e6
    nu: float = 0.5
    h: float = 1.0
    L: float = 5.0
    P: float = 100.0

    def __post_init__(self):
        for name in ("E", "h", "L", "P"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"cantilever {name} must be > 0, got {v}")
        if not (np.isfinite(self.nu) and -1.0 < self.nu <= 0.5):
            raise InputError(f"cantilever nu must lie in (-1, 0.5], got {self.nu}")

    @property
    def E_plane_strain(self) -> float:
        """``E* = E / (1 - nu^2)`` [Pa]."""
        return self.E / (1.0 - self.nu**2)

    @property
    def nu_plane_strain(self) -> float:
        """``nu* = nu / (1 - nu)`` [-]."""
        return self.nu / (1.0 - self.nu)

    @property
    def shear_modulus(self) -> float:
        """``G = E / (2 (1 + nu))`` [Pa]."""
        return self.E / (2.0 * (1.0 + self.nu))

    @property
    def I(self) -> float:  # noqa: E743 - the beam-theory symbol
        """Second moment of area per unit depth ``h^3 / 12`` [m^3]."""
        return self.h**3 / 12.0


#: the thesis's input (Table 6.1)
TABLE_6_1 = CantileverProblem()


def _rotation_constants(pb: CantileverProblem, clamp: str) -> tuple[float, float]:
    if clamp not in CLAMPS:
        raise InputError(f"clamp must be one of {CLAMPS}, got {clamp!r}")
    c = pb.h / 2.0
    total = -pb.P * c**2 / (2.0 * pb.I * pb.shear_modulus)
    return (0.0, total) if clamp == "axis" else (total, 0.0)


def exact_displacement(pb: CantileverProblem, x, clamp: str = "face") -> np.ndarray:
    """Exact displacement [m] of the end-loaded cantilever at points ``x`` [m], shape (..., 2).

    Parameters
    ----------
    pb : CantileverProblem
    x : array_like, shape (..., 2)
        Points [m].
    clamp : {"face", "axis"}
        Rigid rotation fixed at the clamp centre: ``"face"`` keeps the vertical element of the
        clamped face vertical (``du/dy = 0``), ``"axis"`` keeps the beam axis horizontal
        (``dv/dx = 0``, tip deflection exactly Bernoulli's).

    Notes
    -----
    Timoshenko & Goodier (1970), Sec. 21, Eqs. (k)-(l) with ``x -> L - x`` and plane strain
    ``E' = E/(1-nu^2)``, ``nu' = nu/(1-nu)``:

    .. math:: u = \\frac{P (L x - x^2/2) y}{E' I} - \\frac{\\nu' P y^3}{6 E' I}
              + \\frac{P y^3}{6 I G} + b y, \\quad
              v = -\\frac{\\nu' P (L - x) y^2}{2 E' I} - \\frac{P (L x^2/2 - x^3/6)}{E' I} + a x

    with :math:`a + b = -P c^2 / (2 I G)`.

    Examples
    --------
    The loaded end's centre of the Table 6.1 beam, in micrometres:

    >>> from pigfem.analytical.cantilever import TABLE_6_1, exact_displacement
    >>> [round(v * 1e6, 2) for v in exact_displacement(TABLE_6_1, [5.0, 0.0]).tolist()]
    [0.0, -39.75]
    """
    p = np.asarray(x, dtype=float)
    X, Y = p[..., 0], p[..., 1]
    E, nu, I, G, L, P = pb.E_plane_strain, pb.nu_plane_strain, pb.I, pb.shear_modulus, pb.L, pb.P
    a, b = _rotation_constants(pb, clamp)
    u = P * (L * X - 0.5 * X**2) * Y / (E * I) - nu * P * Y**3 / (6 * E * I)
    u = u + P * Y**3 / (6 * I * G) + b * Y
    v = -nu * P * (L - X) * Y**2 / (2 * E * I) - P * (0.5 * L * X**2 - X**3 / 6) / (E * I) + a * X
    return np.stack([u, v], axis=-1)


def exact_stress(pb: CantileverProblem, x) -> np.ndarray:
    """Exact in-plane stress [Pa] at points ``x`` [m], shape (..., 2, 2).

    Parameters
    ----------
    pb : CantileverProblem
        Beam [m] and load [N/m].
    x : array_like, shape (..., 2)
        Points [m].

    Notes
    -----
    Timoshenko & Goodier (1970), Sec. 21:

    .. math:: \\sigma_x = \\frac{P (L - x) y}{I}, \\quad \\sigma_y = 0, \\quad
              \\tau_{xy} = -\\frac{P (c^2 - y^2)}{2 I}

    Examples
    --------
    Bending stress at the clamped face's top edge and shear on the axis [Pa]:

    >>> from pigfem.analytical.cantilever import TABLE_6_1, exact_stress
    >>> s = exact_stress(TABLE_6_1, [[0.0, 0.5], [0.0, 0.0]])
    >>> round(float(s[0, 0, 0]), 1), round(float(s[1, 0, 1]), 1)
    (3000.0, -150.0)
    """
    p = np.asarray(x, dtype=float)
    X, Y = p[..., 0], p[..., 1]
    c = pb.h / 2.0
    s = np.zeros((*X.shape, 2, 2))
    s[..., 0, 0] = pb.P * (pb.L - X) * Y / pb.I
    s[..., 0, 1] = s[..., 1, 0] = -pb.P * (c**2 - Y**2) / (2.0 * pb.I)
    return s


def tip_deflection(pb: CantileverProblem, model: str = "exact", clamp: str = "face") -> float:
    """Downward deflection [m] of the loaded end's centre ``(L, 0)``.

    Parameters
    ----------
    pb : CantileverProblem
    model : {"exact", "bernoulli"}
        Elasticity solution (with ``clamp``) or Bernoulli beam ``P L^3 / (3 E* I)``
        (thesis Eq. 6.32).
    clamp : {"face", "axis"}
        See :func:`exact_displacement`.

    Notes
    -----
    Bernoulli (thesis Eq. 6.32) ignores the shear deflection, which is not small at
    ``L/h = 5``; the exact solution is Timoshenko & Goodier (1970), Sec. 21:

    .. math:: v_{Bernoulli}(L) = \\frac{P L^3}{3 E^* I}

    Examples
    --------
    Table 6.1's beam in micrometres; the ``"axis"`` clamp reproduces Bernoulli exactly:

    >>> from pigfem.analytical.cantilever import TABLE_6_1, tip_deflection
    >>> exact, bernoulli = tip_deflection(TABLE_6_1), tip_deflection(TABLE_6_1, "bernoulli")
    >>> round(exact * 1e6, 2), round(bernoulli * 1e6, 2)
    (39.75, 37.5)
    >>> round(tip_deflection(TABLE_6_1, clamp="axis") * 1e6, 2)
    37.5
    """
    if model == "bernoulli":
        return pb.P * pb.L**3 / (3.0 * pb.E_plane_strain * pb.I)
    if model != "exact":
        raise InputError(f"model must be 'exact' or 'bernoulli', got {model!r}")
    return float(-exact_displacement(pb, [pb.L, 0.0], clamp)[1])
