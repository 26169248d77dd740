"""Stiff and extreme inputs of the buckling scan: converge or stop with a named error.

The harmonic stability scan of the tip-loaded disk (thesis's frictional rim load on a free
rim, Hencky) on a coarse mesh: nu = 0.4999 (mixed u/p), a thick disk (t/rs = 0.2) and
harmonics up to n = 40; at the full level also the 76 % clamping, a very thin disk
(t/rs = 0.03), the disk in the pipe without friction and Mooney-Rivlin. Each entry must end with a
verdict (a buckling oversize in the scanned range with a wave number among the harmonics,
or no crossing) or stop with a named error (a ``ConvergenceError`` of the disk sweep).
"""

from __future__ import annotations

from pigfem.verify import Case, stability_summary

NAME = "buckling_stability"
SOURCE = "pigfem stability matrix"
#: element size as a fraction of the thickness: coarse, the matrix is about robustness
SIZE_T = {"quick": 1 / 2, "full": 1 / 3}
#: (label, disk, geometry overrides, material, nu, load, mu, max oversize [%], harmonics)
ENTRIES = {
    "quick": (
        ("nu 0.4999 (mixed u/p)", "bh-53", {}, "hencky", 0.4999, "tip", 0.3, 0.5, 8),
        ("thick, t/rs = 0.2", "bh-53", {"t": 0.2 * 0.1615}, "hencky", 0.45, "tip", 0.3, 2.0, 8),
        ("harmonics to n = 40", "bh-53", {}, "hencky", 0.45, "tip", 0.3, 0.5, 40),
    ),
    "full": (
        ("76 % clamping", "bh-76", {}, "hencky", 0.45, "tip", 0.3, 3.0, 8),
        ("thin, t/rs = 0.03", "bh-53", {"t": 0.03 * 0.1615}, "hencky", 0.45, "tip", 0.3, 0.5, 8),
        ("pipe, mu = 0", "bh-53", {}, "hencky", 0.45, "contact", 0.0, 3.0, 20),
        ("Mooney-Rivlin", "bh-53", {}, "mooney-rivlin", 0.45, "tip", 0.3, 1.0, 20),
    ),
}


def _entries(level):
    return ENTRIES["quick"] + (ENTRIES["full"] if level == "full" else ())


def compute(level):
    from pigfem.core.inputs import material_from
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.buckling import disk_buckling
    from pigfem.fem.disk.pipe import PipeContact, PipeContactModel
    from pigfem.fem.disk.tip import DiskModel, TipLoad
    from pigfem.verify import probe

    entries = []
    for label, name, geom, mat, nu, load, mu, max_pct, n_max in _entries(level):

        def run(
            name=name, geom=geom, mat=mat, nu=nu, load=load, mu=mu, max_pct=max_pct, n_max=n_max
        ):
            disk = get_disk(name, **geom)
            material = material_from(mat, 12.25e6, nu)
            size = SIZE_T[level] * disk.t
            if load == "contact":
                model = PipeContactModel(disk, material, PipeContact(mu), size=size)
            else:
                model = DiskModel(disk, material, TipLoad(mu), size=size)
            return disk_buckling(
                model,
                max_pct,
                step_pct=max_pct / 2,
                harmonics=range(n_max + 1),
                refinements=0,
            )

        def sane(r, max_pct=max_pct, n_max=n_max):
            if r.buckling_oversize_pct is None:
                return r.failure is None  # scanned to the end without a crossing
            return 0 <= r.buckling_oversize_pct <= max_pct and 0 <= r.n <= n_max

        entries.append(
            probe(
                "buckling",
                f"{label}: {name}, {mat} nu={nu:g}, {load} mu={mu:g}, n = 0..{n_max}",
                run,
                sane=sane,
                describe=lambda r: (
                    f"buckles at {r.buckling_oversize_pct:.4g} %, n = {r.n}"
                    if r.buckling_oversize_pct is not None
                    else f"no crossing up to {r.max_oversize_pct:g} %"
                ),
            )
        )
    results = [
        stability_summary(
            NAME, entries, SOURCE, quantity="entries with a verdict or a named error [fraction]"
        )
    ]
    return {"results": results, "stability": entries}


CASE = Case(
    name=NAME,
    title="Buckling scan stability matrix: incompressibility, clamping, thickness, harmonics",
    source=SOURCE,
    description=__doc__.split("\n\n", 1)[0].replace("\n", " "),
    tolerance_reason="Every entry acceptable: a verdict within the scanned range or a named "
    "error.",
    compute=compute,
    ladders={
        "quick": "mesh t/2, 3 extremes of the tip-loaded disk",
        "full": "mesh t/3, plus 76 %, a thin disk, the pipe at mu = 0 and Mooney-Rivlin",
    },
)
