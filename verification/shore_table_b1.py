"""Shore A hardness to Young's modulus: thesis Table B.1, both columns (Gent, British standard)."""

from __future__ import annotations

from pigfem.verify import Case, compare

#: Table B.1 prints MPa to two decimals: half a unit of the last digit [Pa]
TOL_PRINTED = 0.005e6

#: thesis Table B.1: Shore A -> (Gent Eq. B.1, British standard Eq. B.2) [MPa]
TABLE_B1 = {
    65: (4.43, 4.30),
    70: (5.52, 5.29),
    75: (7.05, 6.52),
    80: (9.35, 8.09),
    85: (13.18, 10.21),
}


def compute(level: str):
    from pigfem.core.materials import shore_to_E_bs, shore_to_E_gent
    from pigfem.verify import timed

    results = []
    for shore, (gent_mpa, bs_mpa) in TABLE_B1.items():
        for label, fn, ref in (("gent", shore_to_E_gent, gent_mpa), ("bs", shore_to_E_bs, bs_mpa)):
            value, dt = timed(fn, shore)
            results.append(
                compare(
                    "shore_table_b1",
                    f"E_{label}(S={shore}) [Pa]",
                    value,
                    ref * 1e6,
                    TOL_PRINTED,
                    kind="abs",
                    runtime_s=dt,
                    source="thesis Table B.1",
                )
            )
    return results


CASE = Case(
    name="shore_table_b1",
    title="Shore A -> E by Gent (Eq. B.1) and the British standard (Eq. B.2)",
    source="thesis App. B, Table B.1",
    description=(
        "Both empirical hardness relations of App. B evaluated at 65-85 Shore A and compared "
        "with the moduli the thesis prints. Gent's relation is taken with the constant 56 "
        "(the text extraction reads 561, a known extraction error)."
    ),
    tolerance_reason="Table B.1 prints MPa to two decimals: 0.005 MPa absolute.",
    compute=compute,
)
