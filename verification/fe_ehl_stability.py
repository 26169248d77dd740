"""Stiff and extreme inputs of the lubricated FE disk: converge or stop with a named error.

The bh-53 disk at 3 % (Hencky, coarse mesh at the quick level) continued from its dry state
to speeds 1e-4 .. 1e2 m/s with viscosities 1e-4 .. 1 Pa s and a pressure drop of 0 and
1 bar; at the full level also nu = 0.4999 (mixed u/p), the 76 % clamping, Mooney-Rivlin and
a 5 mm chamfer. Rounded rims started by mesh sequencing and continued in speed (quick: a
coarse one at 10 m/s; full: fine rims at 1e-4 m/s and under a 1 Pa s film that lifts the
rim 0.8 mm off the wall at 100 m/s, a 1 mm edge radius smaller than the default mesh's rim
elements). Each entry must
converge (positive film, positive wall force, finite mu) or raise a named error (a
``ConvergenceError`` naming the last converged speed, a ``GeometryError`` for a geometry
the disk model cannot mesh).
"""

from __future__ import annotations

from pigfem.verify import Case, stability_summary

NAME = "fe_ehl_stability"
SOURCE = "pigfem stability matrix"
SIZE = {"quick": 0.0075, "full": None}
#: (speed [m/s], viscosity [Pa s], dp [Pa]) on the shared dry state
FILM = {
    "quick": ((1e-4, 1e-4, 0.0), (1e2, 1.0, 0.0), (1.0, 1e-3, 1e5)),
    "full": (
        (1e-4, 1e-4, 0.0),
        (1e-4, 1.0, 0.0),
        (1e2, 1e-4, 0.0),
        (1e2, 1.0, 0.0),
        (1.0, 1e-3, 0.0),
        (1.0, 1e-3, 1e5),
        (1e2, 1e-3, 1e5),
    ),
}
#: (disk, material, nu, chamfer) run to 1 m/s in water, full level only
VARIANTS = (
    ("bh-53", "hencky", 0.4999, 0.0),
    ("bh-76", "hencky", 0.45, 0.0),
    ("bh-53", "mooney-rivlin", 0.45, 0.0),
    ("bh-53", "hencky", 0.45, 0.005),
)


#: (edge radius [m], speed [m/s], viscosity [Pa s], size [m], rim refine [-]) of the
#: rounded rims, each started by mesh sequencing (refined_disk) and continued in speed
ROUNDED = {
    "quick": ((0.005, 10.0, 1e-3, 0.0075, 3),),
    "full": (
        (0.005, 1e2, 1.0, 0.005, 5),
        (0.005, 1e-4, 1e-3, 0.005, 5),
        (0.001, 10.0, 1e-3, 0.005, 6),
    ),
}


def _sane(r):
    return r.h_min > 0 and r.fwall > 0 and 0 <= r.mu < 10


def _describe(r):
    return (
        f"Fwall {r.fwall:.4g} N/m, mu {r.mu:.4g}, h_min {r.h_min:.3g} m, "
        f"fluid share {r.fluid_share:.2g}"
    )


def compute(level):
    from pigfem.core.inputs import material_from
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.lubricated.disk import LubricatedDisk, refined_disk
    from pigfem.verify import probe

    size = SIZE[level]
    disk, material = get_disk("bh-53"), material_from("hencky", 12.25e6, 0.45)
    base = LubricatedDisk(disk, material, 3.0, size=size)
    base.dry_state()
    entries = []
    for speed, eta, dp in FILM[level]:

        def run(speed=speed, eta=eta, dp=dp):
            m = LubricatedDisk(disk, material, 3.0, size=size, eta=eta, dp=dp)
            m.dry = base.dry
            return m.run([speed])[-1]

        entries.append(
            probe(
                "fe-ehl",
                f"bh-53 3 % u={speed:g} m/s eta={eta:g} Pa s dp={dp:g} Pa",
                run,
                sane=_sane,
                describe=_describe,
                iterations=lambda r: r.iterations,
            )
        )
    if level == "full":
        for name, mat, nu, chamfer in VARIANTS:

            def run(name=name, mat=mat, nu=nu, chamfer=chamfer):
                d = get_disk(name, chamfer=chamfer)
                m = LubricatedDisk(d, material_from(mat, 12.25e6, nu), 3.0, size=size)
                return m.run([1.0])[-1]

            entries.append(
                probe(
                    "fe-ehl",
                    f"{name} {mat} nu={nu:g} chamfer={chamfer:g} m, 1 m/s",
                    run,
                    sane=_sane,
                    describe=_describe,
                    iterations=lambda r: r.iterations,
                )
            )
    for radius, speed, eta, h, refine in ROUNDED[level]:

        def run(radius=radius, speed=speed, eta=eta, h=h, refine=refine):
            d = get_disk("bh-53", edge_radius=radius)
            model, _ = refined_disk(d, material, 3.0, refine, size=h, eta=eta)
            return model.run([speed])[-1]

        rim = h / 2**refine
        entries.append(
            probe(
                "fe-ehl",
                f"bh-53 3 % rounded {radius * 1e3:g} mm, rim {rim * 1e3:.3g} mm by mesh "
                f"sequencing, u={speed:g} m/s eta={eta:g} Pa s",
                run,
                sane=_sane,
                describe=_describe,
                iterations=lambda r: r.iterations,
            )
        )
    results = [stability_summary(NAME, entries, SOURCE)]
    return {"results": results, "stability": entries}


CASE = Case(
    name=NAME,
    title="Lubricated FE disk stability matrix: speed, viscosity, pressure drop, material",
    source=SOURCE,
    description=__doc__.split("\n\n", 1)[0].replace("\n", " "),
    tolerance_reason="Every entry acceptable: converged with a sane state or a named error.",
    compute=compute,
    ladders={
        "quick": "coarse mesh, 3 film extremes on one dry state; a rounded rim",
        "full": "default mesh, 7 film extremes + nu 0.4999, 76 % clamping, MR, chamfer; "
        "rounded rims on fine meshes",
    },
)
