"""``pigfem correction``: the studies that combine models (the FEM / analytical factor)."""

from __future__ import annotations

import sys

from pigfem.cli.common import (
    OVERSIZE_DEFINITIONS,
    add_material_flags,
    assumed,
    assumed_line,
    emit,
    format_table,
    length,
    positive,
    whole,
)
from pigfem.cli.fem import check_oversizes

__all__ = ["add_correction", "run_correction"]


def add_correction(sub) -> None:
    p = sub.add_parser("correction", help="derive the FEM / analytical correction factor")
    add_material_flags(p, choices=("hencky", "svk", "neo-hooke", "mooney-rivlin"))
    p.add_argument(
        "--oversize",
        type=positive("--oversize"),
        nargs="+",
        default=[1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
        metavar="PCT",
        help="oversizes of each disk's sweep [%%]",
    )
    p.add_argument(
        "--measure",
        choices=("outermost", "load_point"),
        default="outermost",
        help="where the FEM's oversize is measured",
    )
    p.add_argument(
        "--size", type=length("--size"), default=None, help="element size [m] (default: t/3)"
    )
    p.add_argument(
        "--workers", type=whole("--workers", 1, 256), default=1, help="parallel processes"
    )
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_correction)


def run_correction(args) -> int:
    from pigfem.core.inputs import material_name
    from pigfem.studies.correction import CASES, E_LINEAR, MU, NU_LINEAR, correction_study

    args.material = material_name(args.material)
    from pigfem.core.sealing_disk import get_disk

    check_oversizes(args.oversize, [get_disk("bh-53", clamping=c, t=t) for c, t in CASES])
    inputs = assumed(
        material=args.material,
        E=E_LINEAR,
        E_source="thesis material modulus (FEM and analytical model alike)",
        nu=NU_LINEAR,
        mu=MU,
        load="FEM: rim load at the front corner; analytical: thesis Ch. 3.1",
        oversize_definition=OVERSIZE_DEFINITIONS[args.measure],
        mesh=f"element size {args.size:g} m" if args.size else "element size t/3 (default)",
        disks="bh-53 geometry at "
        + ", ".join(f"{100 * c:.2f} % / {1000 * t:g} mm" for c, t in CASES),
    )
    done = []
    print(f"correction: {len(CASES)} disks, {args.material} ...", file=sys.stderr, flush=True)

    def progress(c):
        done.append(c)
        print(
            f"  [{len(done)}/{len(CASES)}] clamping {c.clamping:.4f}, t {c.thickness * 1e3:g} mm:"
            f" {len(c.fcirc_fem)} points, {c.runtime_s:.1f} s",
            file=sys.stderr,
            flush=True,
        )

    kw = {"oversizes_pct": args.oversize, "size": args.size, "measure": args.measure}
    if args.workers > 1:
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(args.workers) as ex:
            study = correction_study(args.material, executor=ex, progress=progress, **kw)
    else:
        study = correction_study(args.material, progress=progress, **kw)
    d = study.to_dict()
    payload = {
        "material": d["material"],
        "measure": d["measure"],
        "inputs": inputs,
        "correction_factor": d["correction_factor"],
        "constant": d["constant"],
        "spread": d["spread"],
        "runtime_s": d["runtime_s"],
        "cases": [
            {
                k: c[k]
                for k in (
                    "clamping",
                    "thickness",
                    "oversize_pct",
                    "fcirc_fem",
                    "fcirc_analytical",
                    "ratio",
                    "failure",
                )
            }
            for c in d["cases"]
        ],
    }

    def table() -> str:
        rows = [
            [
                c["clamping"],
                c["thickness"],
                len(c["ratio"]),
                pc["least_squares"] if pc["least_squares"] is not None else "",
                min(c["ratio"]) if c["ratio"] else "",
                max(c["ratio"]) if c["ratio"] else "",
                (c["failure"] or "")[:60],
            ]
            for c, pc in zip(payload["cases"], payload["spread"]["per_case"], strict=True)
        ]
        text = (
            assumed_line(inputs)
            + "\n"
            + format_table(
                ["clamping", "t [m]", "points", "C", "ratio min", "ratio max", "stopped"], rows
            )
        )
        sp = payload["spread"]
        return (
            text + f"\n\ncorrection factor C = {payload['correction_factor']:.4f} "
            f"({study.material}, oversize at the {study.measure} point); ratios "
            f"{sp['min']:.3f}-{sp['max']:.3f}, CV {sp['cv']:.3f}; "
            + ("constant" if study.constant else "not constant")
            + " within 5 %"
            + " (thesis: 1.45, constant)"
        )

    emit(args, payload, table)
    return 0
