"""``pigfem bem beam`` and ``pigfem bem lubrication``: the boundary element models."""

from __future__ import annotations

from pigfem.cli.common import _Parser, emit, format_table, whole
from pigfem.core.errors import InputError

#: most boundary nodes of the BEM cantilever: its dense system of 2N unknowns then takes
#: about 300 MB and under a minute; more buys no accuracy at the round-off floor
MAX_BEAM_NODES = 3000

__all__ = ["add_bem", "run_bem_beam", "run_bem_lubrication"]


def add_bem(sub) -> None:
    p = sub.add_parser("bem", help="2D boundary element method (thesis Ch. 6-7)")
    bem = p.add_subparsers(dest="bem_command", required=True, parser_class=_Parser)
    b = bem.add_parser("beam", help="BEM cantilever of Table 6.1: tip deflection and its error")
    b.add_argument(
        "--nodes",
        type=int,
        default=386,
        help=f"boundary nodes (12 to {MAX_BEAM_NODES})",
    )
    b.add_argument(
        "--reference",
        choices=("exact", "bernoulli"),
        default="exact",
        help="exact: exact-solution boundary data; bernoulli: the thesis's BCs and reference",
    )
    b.add_argument("--json", action="store_true")
    b.set_defaults(func=run_bem_beam)
    lub = bem.add_parser("lubrication", help="BEM lubrication model of Table 7.1")
    lub.add_argument(
        "--nodes", type=_lubrication_nodes, default=137, help="boundary nodes (default 137)"
    )
    lub.add_argument(
        "--law",
        choices=("thesis", "coulomb"),
        default="thesis",
        help="traction law on the rim face",
    )
    lub.add_argument("--json", action="store_true")
    lub.set_defaults(func=run_bem_lubrication)


def _lubrication_nodes(text: str) -> int:
    """argparse type: the node range of the BEM lubrication model (its limits, read lazily
    so that building the parser loads no solver)."""
    from pigfem.bem.lubrication import MAX_NODES, MIN_NODES

    return whole("--nodes", MIN_NODES, MAX_NODES)(text)


def run_bem_beam(args) -> int:
    from pigfem.bem.beam import solve_cantilever

    if not 12 <= args.nodes <= MAX_BEAM_NODES:
        raise InputError(f"--nodes must lie in [12, {MAX_BEAM_NODES}], got {args.nodes}")
    bcs = "exact" if args.reference == "exact" else "thesis"
    r = solve_cantilever(args.nodes, bcs)
    payload = {
        "nodes": r.nodes,
        "tip_deflection": r.tip_deflection,
        "reference": r.reference,
        "reference_model": r.reference_name,
        "rel_error": r.rel_error,
        "runtime_s": r.runtime_s,
    }

    def table() -> str:
        return format_table(["quantity", "value"], [[k, v] for k, v in payload.items()])

    emit(args, payload, table)
    return 0


def run_bem_lubrication(args) -> int:
    from pigfem.bem.lubrication import TABLE_7_1, solve_lubrication

    r = solve_lubrication(TABLE_7_1, args.nodes, law=args.law)
    sig = TABLE_7_1.sigma
    payload = {
        "nodes": r.nodes,
        "law": r.law,
        "branch": r.branch,
        "film_height": r.film_height,
        "film_height_sigma": r.film_height / sig,
        "film_height_min": r.film_height_min,
        "film_height_max": r.film_height_max,
        "thesis_film_height_sigma": 5.2,
        "fwall": r.fwall,
        "faxial": r.faxial,
        "mu": r.mu,
        "fluid_fraction": r.fluid_fraction,
        "reaction_balance": r.reaction_balance,
        "iterations": r.iterations,
        "runtime_s": r.runtime_s,
    }

    def table() -> str:
        return format_table(["quantity", "value"], [[k, v] for k, v in payload.items()])

    emit(args, payload, table)
    return 0
