"""The sweepable models: named, picklable point functions and their declared parameters.

A model is a module-level point function ``fn(params) -> outputs`` (so a process pool or a
Dask cluster can pickle it by reference) with its parameters (name, type, default) and
outputs. Point functions import their physics lazily and raise pigfem's named errors; the
sweep records those per point. The spec format that uses them is in :mod:`pigfem.sweep.run`.
"""

from __future__ import annotations

from collections.abc import Mapping

from pigfem.core.errors import InputError, PigfemError
from pigfem.core.inputs import (
    DEFAULT_MATERIAL,
    MATERIAL_ALIASES,
    MATERIALS,
)
from pigfem.core.materials import MR_RATIO
from pigfem.sweep.declare import (
    _DISK,
    _ELASTIC,
    Model,
    _accepted,
    _decl,
    _disk,
    _outs,
    _young,
)
from pigfem.sweep.fe_models import FE_MODELS

__all__ = [
    "MODELS",
    "Model",
    "analytical_point",
    "ehl_point",
    "fem_contact_batch",
    "fem_contact_point",
    "fem_tip_batch",
    "fem_tip_point",
    "get_model",
    "pig_point",
]


# ---------------------------------------------------------------- point functions
def analytical_point(p: Mapping) -> dict:
    """One point of the analytical wall force model (:func:`pigfem.analytical.wall.wall_force`).

    Parameters
    ----------
    p : mapping
        Disk geometry (``disk`` or ``rs, ri, t, clamping``; ``chamfer``) [m], ``E`` [Pa] or
        ``shore``, ``nu`` [-], ``mu`` [-], ``oversize_pct`` [%], ``dp`` [Pa], ``moving``,
        ``correction`` [-].

    Returns
    -------
    dict
        ``fwall`` [N/m], ``fcirc`` [N/rad], ``beta`` [rad], ``ffriction`` [N/m],
        ``faxial`` [N], ``dp`` [Pa] (the driving pressure share when ``moving``).

    Notes
    -----
    Thesis Eq. 3.15-3.18, the moment balance about the clamp point A:

    .. math:: F_{wall} \\, r \\left[R(1 - \\cos\\beta) - \\tfrac{t}{2}\\cos\\beta
              + \\mu (r - r_p)\\right] = M_{\\Delta P} + M_c + M_t + M_\\theta
    """
    from pigfem.analytical.wall import wall_force

    opts = {k: p[k] for k in ("nu", "mu", "dp", "moving", "correction")}
    res = wall_force(_disk(p), float(p["oversize_pct"]), E=_young(p, "analytical"), **opts)
    return {k: getattr(res, k) for k in MODELS["analytical"].outputs}


def pig_point(p: Mapping) -> dict:
    """One point of the pig force balance (:func:`pigfem.studies.pig.pig_balance`).

    Parameters
    ----------
    p : mapping
        Disk and elastic parameters as :func:`analytical_point`, ``n_disks``,
        ``oversize_pct`` [%] or ``pipe_diameter`` [m], ``mu`` [-] or ``ehl = true``,
        bypass ``bypass_diameter``, ``bypass_length``, ``roughness``,
        ``deflector_diameter``, ``deflector_gap`` [m], ``mixture_velocity`` [m/s],
        ``density`` [kg/m^3], ``viscosity`` [Pa s], ``friction_on``.

    Returns
    -------
    dict
        The scalars of :class:`pigfem.studies.pig.PigBalance` (``dp_drive`` [Pa], ``cordell_K``
        [N/m], ``pig_velocity`` [m/s], ...).

    Notes
    -----
    Thesis Eq. 2.7-2.8: :math:`\\Delta P \\pi D^2/4 = N F_{friction} \\pi D`.
    """
    from pigfem.studies.pig import BYPASS_FIELDS, pig_from_inputs

    keys = ("oversize_pct", "pipe_diameter", "nu", "correction", "mu", "ehl", "mixture_velocity")
    keys += ("density", "viscosity", "friction_on", *BYPASS_FIELDS)
    _, bal = pig_from_inputs(
        _disk(p), p["n_disks"], E=_young(p, "analytical"), **{k: p[k] for k in keys}
    )
    out = bal.to_dict()
    return {k: out[k] for k in _PIG_OUT}


def ehl_point(p: Mapping) -> dict:
    """One point of the Winkler soft-EHL model (:func:`pigfem.lubrication.ehl.solve_ehl`).

    Parameters
    ----------
    p : mapping
        ``speed`` [m/s]; either ``fwall`` [N/m] and ``beta`` [rad] directly, or the disk
        and ``oversize_pct`` [%] to take them from the analytical wall force model (with
        ``mu_dry`` as the wall friction); ``chamfer`` [m], ``E`` [Pa], ``nu``, ``Ks``,
        ``sigma`` [m], ``mu_dry``, ``eta`` [Pa s], ``dp`` [Pa], ``n_nodes``.

    Returns
    -------
    dict
        ``mu`` [-], ``friction`` [N/m], film heights [m], ``iterations``, and the ``fwall``,
        ``beta`` used.

    Notes
    -----
    Thesis Eq. 5.12-5.20: Winkler pressure, Greenwood-Williamson asperities and the
    Reynolds film balance at every node, friction over the wall force:

    .. math:: P_t(h) - P_a(h) - P_f(h) = 0, \\qquad \\mu = F / F_{wall}
    """
    from pigfem.lubrication.ehl import solve_ehl
    from pigfem.lubrication.footprint import EHLParams

    kw = {k: p[k] for k in _EHL_PASS if p.get(k) is not None}
    if p.get("shore") is not None:
        kw["E"] = _young(p, "ehl")
    if p.get("oversize_pct") is not None:
        from pigfem.analytical.wall import wall_force

        disk = _disk(p)
        kw["E"] = _young(p, "ehl")
        wall = wall_force(disk, float(p["oversize_pct"]), E=kw["E"], nu=p["nu"], mu=p["mu_dry"])
        kw.update(fwall=wall.fwall, beta=wall.beta)
        kw.setdefault("chamfer", disk.chamfer)
    sol = solve_ehl(EHLParams(**kw), p["speed"], n_nodes=p["n_nodes"])
    s = sol.summary()
    out = {k: s[k] for k in _EHL_OUT if k in s}
    out.update(fwall=sol.params.fwall, beta=sol.params.beta)
    return out


def _fem_model(p: Mapping, kind: str):
    """The disk model of a point (meshed and assembled; the oversize is not used)."""
    from pigfem.core.inputs import material_from

    if kind == "tip":
        from pigfem.fem.disk.tip import DiskModel as disk_model
        from pigfem.fem.disk.tip import TipLoad as load_cls
    else:
        from pigfem.fem.disk.pipe import PipeContact as load_cls
        from pigfem.fem.disk.pipe import PipeContactModel as disk_model
    E = _young(p, "fem")
    # an old spelling was reported once when the spec was read (Model.complete)
    name = MATERIAL_ALIASES.get(p["material"], p["material"])
    material = material_from(name, E, p["nu"], mr_ratio=p["mr_ratio"])
    options = {
        "mu": p["mu"],
        "patch": p["patch"],
        "size": p["mesh_size"],
        "refine": p["refine"],
        "formulation": p["formulation"],
    }
    options = {k: v for k, v in options.items() if v is not None}
    load = load_cls(**_accepted(load_cls, options))
    return disk_model(_disk(p), material, load, **_accepted(disk_model, options))


def _fem_point(p: Mapping, kind: str) -> dict:
    row = _fem_model(p, kind).sweep([float(p["oversize_pct"])]).rows()[-1]
    return {k: row.get(k) for k in _FEM_OUT}


def _fem_batch(ps: list, kind: str) -> list:
    """Points that differ only in ``oversize_pct`` along one load path (one mesh, one
    continuation); a point the path cannot reach gets the error, those beyond it too."""
    import time

    t0 = time.perf_counter()
    order = sorted(range(len(ps)), key=lambda i: ps[i]["oversize_pct"])
    targets = [float(ps[i]["oversize_pct"]) for i in order]
    rows, stamps, failure = [], [t0], None

    def progress(_i, point) -> None:
        rows.append(point.row())
        stamps.append(time.perf_counter())

    try:
        _fem_model(ps[0], kind).sweep(targets, progress=progress)
    except Exception as exc:
        failure = exc
    out: list = [None] * len(ps)
    for j, i in enumerate(order):
        if j < len(rows):
            out[i] = ({k: rows[j].get(k) for k in _FEM_OUT}, stamps[j + 1] - stamps[j])
        elif j == len(rows):
            out[i] = (failure, time.perf_counter() - stamps[-1])
        else:
            lost = type(failure) if isinstance(failure, PigfemError) else PigfemError
            out[i] = (lost(f"not reached: the load path failed at {targets[len(rows)]:g} %"), 0.0)
    return out


def fem_tip_point(p: Mapping) -> dict:
    """One point of the FEM disk model under a rim (tip) load (``pigfem.fem.disk.tip``).

    Parameters
    ----------
    p : mapping
        Disk and elastic parameters as :func:`analytical_point`, ``oversize_pct`` [%],
        ``material`` (``hencky``, ``svk``, ``neo-hooke``, ``mooney-rivlin``, ``linear``
        with ``mr_ratio = C01/C10``), ``mu`` [-], ``patch`` (``rim``, ``corner``),
        ``mesh_size`` [m], ``refine``, ``formulation`` (``displacement``, ``mixed``);
        unset ones take the defaults of ``DiskModel`` and its load.

    Returns
    -------
    dict
        ``fcirc`` [N/rad], ``fwall`` [N/m], ``ffriction`` [N/m], ``faxial`` [N], rim
        displacements ``rim_dr``, ``rim_dz`` [m], ``rim_rotation`` [rad],
        ``newton_iterations``, ``steps``, ``pipe_radius`` [m], ``oversize_load_point_pct``.

    Notes
    -----
    Thesis Ch. 4: the rim reaction per radian of the axisymmetric model is Fcirc.
    """
    return _fem_point(p, "tip")


def fem_contact_point(p: Mapping) -> dict:
    """One point of the FEM disk model in contact with the pipe wall; see
    :func:`fem_tip_point` for the parameters and outputs (thesis Ch. 4)."""
    return _fem_point(p, "contact")


def fem_tip_batch(ps: list) -> list:
    """:func:`fem_tip_point` for points that differ only in ``oversize_pct``, along one
    load path; returns ``(outputs or exception, runtime_s)`` per point, in order."""
    return _fem_batch(ps, "tip")


def fem_contact_batch(ps: list) -> list:
    """:func:`fem_contact_point` along one load path; see :func:`fem_tip_batch`."""
    return _fem_batch(ps, "contact")


_PIG_OUT = _outs(
    "pipe_diameter:f mu:f fwall:f ffriction_per_disk:f dp_drive:f fwall_unloaded:f "
    "dp_drive_unloaded:f cordell_K:f pig_velocity:f stuck:b dp_pig:f stuck_bypass_diameter:f "
    "ehl_iterations:i"
)
_EHL_PASS = ("fwall", "beta", "chamfer", "E", "nu", "Ks", "sigma", "mu_dry", "eta", "dp")
_EHL_OUT = _outs(
    "mu:f friction:f friction_asperity:f friction_fluid:f film_height_max:f film_height_min:f "
    "film_height_max_over_sigma:f force_conservation:f residual:f iterations:i"
)
_FEM_OUT = _outs(
    "fcirc:f fwall:f ffriction:f faxial:f rim_dr:f rim_dz:f rim_rotation:f newton_iterations:i "
    "pipe_radius:f oversize_load_point_pct:f steps:i"
)


# ---------------------------------------------------------------- the registry
_FEM_PARAMS = {
    **_DISK,
    **_ELASTIC,
    **_decl(
        f"oversize_pct:f material:s={DEFAULT_MATERIAL} mr_ratio:f={MR_RATIO} mu:f patch:s "
        "mesh_size:f "
        "refine:i formulation:s"
    ),
}
_FEM_CHOICES = {
    "material": (*MATERIALS, *MATERIAL_ALIASES),
    "patch": ("rim", "corner"),
    "formulation": ("displacement", "mixed"),
}
_GEOMETRY = ("disk", "rs")

#: the sweepable models by spec name (analytical, pig, ehl, fem-tip, fem-contact,
#: fe-buckling, fe-ehl)
MODELS: dict[str, Model] = {
    m.name: m
    for m in (
        Model(
            "analytical",
            analytical_point,
            {
                **_DISK,
                **_ELASTIC,
                **_decl("oversize_pct:f mu:f dp:f=0.0 moving:b=False correction:f=1.0"),
            },
            _outs("fwall:f fcirc:f beta:f ffriction:f faxial:f dp:f beta_beyond_half_pi:b"),
            requires=(("oversize_pct",), ("mu",), _GEOMETRY),
            description="analytical wall force model (thesis Ch. 3)",
        ),
        Model(
            "pig",
            pig_point,
            {
                **_DISK,
                **_ELASTIC,
                **_decl(
                    "correction:f=1.0 n_disks:i oversize_pct:f pipe_diameter:f mu:f ehl:b=False "
                    "bypass_diameter:f=0.0 bypass_length:f roughness:f=1e-6 deflector_diameter:f "
                    "deflector_gap:f mixture_velocity:f density:f=998.0 viscosity:f=1e-3 "
                    "friction_on:s=bypass"
                ),
            },
            _PIG_OUT,
            requires=(("n_disks",), ("oversize_pct", "pipe_diameter"), _GEOMETRY),
            choices={"friction_on": ("bypass", "pipe")},
            description="pig force balance: driving pressure, speed (thesis Ch. 2, 8)",
        ),
        Model(
            "ehl",
            ehl_point,
            {
                **_DISK,
                **_ELASTIC,
                **_decl(
                    "oversize_pct:f fwall:f beta:f speed:f Ks:f sigma:f mu_dry:f=0.9 eta:f dp:f "
                    "n_nodes:i=400"
                ),
            },
            {**_EHL_OUT, "fwall": float, "beta": float},
            requires=(("speed",),),
            description="Winkler soft-EHL friction (thesis Ch. 5)",
        ),
        Model(
            "fem-tip",
            fem_tip_point,
            _FEM_PARAMS,
            _FEM_OUT,
            requires=(("oversize_pct",), _GEOMETRY),
            choices=_FEM_CHOICES,
            description="FEM disk, rim load (thesis Ch. 4)",
            batch="oversize_pct",
            batch_fn=fem_tip_batch,
        ),
        Model(
            "fem-contact",
            fem_contact_point,
            _FEM_PARAMS,
            _FEM_OUT,
            requires=(("oversize_pct",), _GEOMETRY),
            choices=_FEM_CHOICES,
            description="FEM disk in contact with the pipe wall (thesis Ch. 4)",
            batch="oversize_pct",
            batch_fn=fem_contact_batch,
        ),
        *FE_MODELS,
    )
}


def get_model(name: str) -> Model:
    """The registered :class:`Model` called ``name`` (InputError if unknown)."""
    if not isinstance(name, str):
        raise InputError(f"model must be a name (one of {', '.join(MODELS)}), got {name!r}")
    try:
        return MODELS[name]
    except KeyError:
        raise InputError(f"unknown model {name!r} (known: {', '.join(MODELS)})") from None
