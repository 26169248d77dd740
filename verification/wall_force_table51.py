"""The analytical wall force model against the thesis's own numbers (Table 5.1)."""

from __future__ import annotations

from pigfem.verify import Case, compare

#: Table 5.1 prints beta to four decimals [rad]
TOL_BETA = 0.5e-4
#: Table 5.1 prints Fwall as 410 N/m (three significant digits) [N/m]
TOL_FWALL = 0.5

#: Table 5.1 inputs of the wall force model (thesis Ch. 3.1, App. A, C): BH disk, 53.25 %
#: clamping, chamfer 1 mm
INPUTS = {"oversize_pct": 1.0, "chamfer": 0.001, "mu": 0.9, "E": 12.25e6, "nu": 0.45}
REF_BETA = 0.6929
REF_FWALL = 410.0


def compute(level: str):
    from pigfem.analytical.wall import wall_force
    from pigfem.core.sealing_disk import get_disk
    from pigfem.verify import timed

    disk = get_disk("bh-53", chamfer=INPUTS["chamfer"])
    res, dt = timed(
        wall_force, disk, INPUTS["oversize_pct"], E=INPUTS["E"], nu=INPUTS["nu"], mu=INPUTS["mu"]
    )
    src = "thesis Table 5.1"
    return [
        compare(
            "wall_force_table51",
            "beta [rad]",
            res.beta,
            REF_BETA,
            TOL_BETA,
            kind="abs",
            runtime_s=dt,
            source=src,
        ),
        compare(
            "wall_force_table51",
            "fwall [N/m]",
            res.fwall,
            REF_FWALL,
            TOL_FWALL,
            kind="abs",
            runtime_s=dt,
            source=src,
        ),
    ]


CASE = Case(
    name="wall_force_table51",
    title="Analytical wall force model reproduces Table 5.1 (beta, Fwall)",
    source="thesis Table 5.1 (inputs of the EHL model come from the wall force model)",
    description=(
        "Table 5.1 lists beta = 0.6929 rad and Fwall = 410 N/m as the wall force model's output "
        "for the Baker Hughes disk at 1 % oversize, 53.25 % clamping, chamfer 1 mm, mu = 0.9, "
        "E = 12.25 MPa, nu = 0.45, no correction. pigfem's model (Eq. 3.5-3.16) must give both."
    ),
    tolerance_reason="Half a unit of the last printed digit of Table 5.1.",
    compute=compute,
)
