"""BEM against FEM on the exact-solution plane-strain cantilever (thesis Ch. 6).

The end-loaded cantilever of Table 6.1 (E = 1000 MPa, h = 1 m, L = 5 m, P = 100 N/m) with the
exact displacement of the Timoshenko-Goodier solution (plane strain through
``E -> E/(1-nu^2)``, ``nu -> nu/(1-nu)``) prescribed on the clamped face ``x = 0`` and its
tractions on the three other edges, so that both methods see the same smooth, cubic exact
field and every error is pure discretization error. The FEM is the scikit-fem plane-strain
core: Taylor-Hood P2/P1 at ``nu = 0.5`` exactly (the linear model with an infinite bulk
modulus, since ``LinearElastic`` refuses ``nu = 0.5``) and displacement P2 at ``nu = 0.3``, on
structured meshes halving the element size. The BEM is :mod:`pigfem.bem` with linear
elements, at the same two Poisson ratios. P2 converges as ``h^3`` in the L2 norm of ``u``
(Ciarlet 1978, Thm. 3.2.5 with Aubin-Nitsche); the tip deflection is a point value, whose
max-norm estimate is also ``O(h^3)`` for quadratic elements (Scott 1976), at least 2 is
asserted with a margin. The linear BEM converges as ``h^2`` (case ``bem_beam``).
At equal run time the FEM is about four orders of magnitude more accurate here (measured: 2e-7
against 1e-3 at about 1 s): its error falls as ``h^3`` (``n^-1.5`` in its unknowns ``n``) with a
sparse direct solve, the BEM's as ``N^-2`` with a dense ``O(N^2)`` assembly and ``O(N^3)``
solve; the BEM's unknowns on the boundary only do not make up for its lower order (linear
against quadratic elements) and dense algebra.
"""

from __future__ import annotations

import math

import numpy as np

from pigfem.fem.cantilever import fem_cantilever
from pigfem.verify import Case, compare, order_result, probe

__all__ = ["CASE", "compute", "figures"]

NAME = "bem_vs_fem"
#: the second Poisson ratio, where the displacement P2 element does not lock
NU_COMPRESSIBLE = 0.3
#: Poisson ratio of the near-incompressible stability probe (LinearElastic refuses 0.5)
NU_NEAR = 0.4999999
LADDERS = {
    "quick": {"fem_size": (0.5, 0.25, 0.125, 0.0625), "bem_nodes": (48, 96, 192, 384)},
    "full": {
        "fem_size": (0.5, 0.25, 0.125, 0.0625, 0.03125),
        "bem_nodes": (48, 96, 192, 384, 768, 1536),
    },
}
#: P2 displacement: third order in L2 (Aubin-Nitsche); fitted from 2 cells through the depth
FEM_L2_ORDER, FEM_L2_TOL = 3.0, 0.3
#: tip deflection: max-norm estimate O(h^3) for P2 (Scott 1976); 0.5 margin keeps it >= 2.5
FEM_TIP_ORDER, FEM_TIP_TOL = 3.0, 0.5
#: linear BEM: second order in 1/N, as verification/bem_beam.py (its tolerance 0.25)
BEM_ORDER, BEM_ORDER_TOL = 2.0, 0.25
#: BEM rungs below this node count have fewer than 4 elements across the height
BEM_ASYMPTOTIC_NODES = 90
#: per-rung envelopes C h^3 (FEM, h [m]) and C / N^2 (BEM): about twice the largest constant
#: measured on this beam (FEM tip 2.3e-3, L2 3.0e-3; BEM about 190 at nu 0.3), so a rung
#: outside means the rate was lost
FEM_TIP_ENVELOPE = 5e-3
FEM_L2_ENVELOPE = 6e-3
BEM_ENVELOPE = 400.0
#: FEM vs BEM tip deflection at the finest rungs: within the sum of their envelopes (their
#: difference is bounded by the sum of their errors), with no use of the exact value
AGREE_FACTOR = 1.0


def _runs():
    from pigfem.bem.beam import TABLE_6_1, CantileverProblem

    nu3 = CantileverProblem(nu=NU_COMPRESSIBLE)
    return {
        "FEM P2/P1 mixed, nu=0.5": ("fem", TABLE_6_1, "mixed"),
        f"FEM P2, nu={NU_COMPRESSIBLE:g}": ("fem", nu3, "displacement"),
        "BEM linear, nu=0.5": ("bem", TABLE_6_1, None),
        f"BEM linear, nu={NU_COMPRESSIBLE:g}": ("bem", nu3, None),
    }


def _fem_results(label, rungs):
    out = []
    src = "Timoshenko & Goodier Sec. 21, plane strain, face clamp"
    for r in rungs:
        extra = dict(resolution=r.size, dofs=r.dofs, runtime_s=r.runtime_s, source=src)
        out.append(
            compare(
                NAME,
                f"tip deflection error, {label}, h = {r.size:g} m [-]",
                r.rel_error,
                0.0,
                FEM_TIP_ENVELOPE * r.size**3,
                kind="abs",
                note=f"envelope {FEM_TIP_ENVELOPE:g} h^3; {r.iterations} Newton iteration(s)",
                **extra,
            )
        )
        out.append(
            compare(
                NAME,
                f"relative L2 error of u, {label}, h = {r.size:g} m [-]",
                r.l2_rel_error,
                0.0,
                FEM_L2_ENVELOPE * r.size**3,
                kind="abs",
                note=f"envelope {FEM_L2_ENVELOPE:g} h^3",
                **extra,
            )
        )
    h = [r.size for r in rungs]
    total = sum(r.runtime_s for r in rungs)
    out.append(
        order_result(
            NAME,
            f"observed L2 order, {label} [-]",
            h,
            [r.l2_rel_error for r in rungs],
            FEM_L2_ORDER,
            FEM_L2_TOL,
            runtime_s=total,
            source="P2: O(h^3) in L2 (Aubin-Nitsche)",
        )
    )
    out.append(
        order_result(
            NAME,
            f"observed tip deflection order, {label} [-]",
            h,
            [r.rel_error for r in rungs],
            FEM_TIP_ORDER,
            FEM_TIP_TOL,
            runtime_s=total,
            source="P2: O(h^3) max-norm estimate (Scott 1976); >= 2.5 asserted",
        )
    )
    return out


def _bem_results(label, rungs):
    out = []
    for r in rungs:
        out.append(
            compare(
                NAME,
                f"tip deflection error, {label}, {r.nodes} nodes [-]",
                r.rel_error,
                0.0,
                BEM_ENVELOPE / r.nodes**2,
                kind="abs",
                resolution=float(r.nodes),
                dofs=2 * r.nodes,
                runtime_s=r.runtime_s,
                source="Timoshenko & Goodier Sec. 21, plane strain, face clamp",
                note=f"envelope {BEM_ENVELOPE:g} / N^2",
            )
        )
    asym = [r for r in rungs if r.nodes >= BEM_ASYMPTOTIC_NODES]
    out.append(
        order_result(
            NAME,
            f"observed tip deflection order in 1/N, {label} [-]",
            [1.0 / r.nodes for r in asym],
            [r.rel_error for r in asym],
            BEM_ORDER,
            BEM_ORDER_TOL,
            runtime_s=sum(r.runtime_s for r in asym),
            source="linear elements: O(h^2) interpolation of u and t",
        )
    )
    return out


def _agreement(nu, fem, bem):
    """FEM vs BEM tip deflection at the finest rungs, without the exact value."""
    tol = AGREE_FACTOR * (FEM_TIP_ENVELOPE * fem.size**3 + BEM_ENVELOPE / bem.nodes**2)
    return compare(
        NAME,
        f"FEM vs BEM tip deflection at the finest rungs, nu={nu:g} [m]",
        bem.tip_deflection,
        fem.tip_deflection,
        tol,
        resolution=float(bem.nodes),
        dofs=2 * bem.nodes,
        runtime_s=fem.runtime_s + bem.runtime_s,
        source="FEM (finest rung) as reference",
        note="two independent discretizations agree to the sum of their error envelopes",
    )


def _stability():
    from pigfem.bem.beam import TABLE_6_1, CantileverProblem, tip_deflection
    from pigfem.core.materials import LinearElastic
    from pigfem.fem.constitutive import LinearModel

    incompressible = LinearModel(TABLE_6_1.shear_modulus, math.inf)

    near = CantileverProblem(nu=NU_NEAR)
    ref = tip_deflection(near)
    return [
        probe(
            "fem",
            "LinearElastic at nu = 0.5 exactly",
            lambda: fem_cantilever(TABLE_6_1, 0.5, "mixed", LinearElastic(TABLE_6_1.E, 0.5)),
        ),
        probe(
            "fem",
            "displacement P2 with bulk = inf (nu = 0.5)",
            lambda: fem_cantilever(TABLE_6_1, 0.5, "displacement", incompressible),
        ),
        probe(
            "fem",
            f"mixed P2/P1, LinearElastic nu = {NU_NEAR}",
            lambda: fem_cantilever(near, 0.25, "mixed"),
            sane=lambda r: r.rel_error < 1e-3,
            describe=lambda r: f"tip {r.tip_deflection:.6e} m, exact {ref:.6e} m",
            iterations=lambda r: r.iterations,
        ),
    ]


def compute(level: str):
    from pigfem.bem.beam import solve_cantilever

    ladder = LADDERS[level]
    results, series, finest = [], {}, {}
    for label, (method, pb, form) in _runs().items():
        if method == "fem":
            rungs = [fem_cantilever(pb, s, form) for s in ladder["fem_size"]]
            results += _fem_results(label, rungs)
            h = [r.size for r in rungs]
            dofs = [r.dofs for r in rungs]
        else:
            rungs = [solve_cantilever(n, "exact", pb) for n in ladder["bem_nodes"]]
            results += _bem_results(label, rungs)
            # boundary element length, for a common h axis with the FEM
            h = [2.0 * (pb.L + pb.h) / r.nodes for r in rungs]
            dofs = [2 * r.nodes for r in rungs]
        finest[(method, pb.nu)] = rungs[-1]
        series[label] = {
            "runtime_s": [r.runtime_s for r in rungs],
            "tip_error": [r.rel_error for r in rungs],
            "h": h,
            "dofs": dofs,
        }
    for nu in (0.5, NU_COMPRESSIBLE):
        results.append(_agreement(nu, finest[("fem", nu)], finest[("bem", nu)]))
    return {"results": results, "series": series, "stability": _stability()}


def figures(run, outdir):
    import matplotlib
    import matplotlib.ticker

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    marks = {"FEM": "o-", "BEM": "s--"}
    for label, s in run.series.items():
        style = marks[label[:3]]
        a1.loglog(s["runtime_s"], s["tip_error"], style, label=label)
        a2.loglog(s["h"], s["tip_error"], style, label=label)
    # slope guides offset below the BEM and above the FEM curves
    for p, h0, e0 in ((2, 0.25, 2e-1), (3, 0.5, 3e-3)):
        hh = np.array([h0 / 8, h0])
        a2.loglog(hh, e0 * (hh / h0) ** p, "k:", lw=0.8)
        a2.annotate(f"slope {p}", (hh[0], e0 * (hh[0] / h0) ** p), fontsize=7)
    a2.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    a1.set_xlabel("run time [s]")
    a2.set_xlabel("element size h [m] (BEM: boundary element length)")
    for a in (a1, a2):
        a.set_ylabel("relative tip deflection error [-]")
    a1.legend(fontsize=7)
    fig.suptitle("Exact-solution cantilever (Table 6.1): FEM P2 vs linear BEM")
    fig.tight_layout()
    path = outdir / "bem_vs_fem.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="BEM vs FEM on the exact-solution cantilever: error against run time",
    source="thesis Ch. 6, Table 6.1; Timoshenko & Goodier (1970) Sec. 21",
    description=__doc__,
    tolerance_reason=(
        "FEM P2 orders within 0.3 of 3 (L2) and 0.5 of 3 (tip, so >= 2.5); BEM order within "
        "0.25 of 2 over the rungs with >= 4 elements across the height; every rung inside an "
        "envelope of about twice the measured error constant; FEM and BEM tips agree within "
        "the sum of their envelopes."
    ),
    compute=compute,
    ladders={
        k: f"FEM h = {v['fem_size']} m, BEM nodes = {v['bem_nodes']}" for k, v in LADDERS.items()
    },
    figures=figures,
)
