"""Sweepable models beyond the thesis: the buckling of the disk and its lubricated contact.

``fe-buckling`` is one harmonic stability scan of a disk (:func:`fe_buckling_point`), so a
grid over clamping and thickness is the design map of the buckling oversize; ``fe-ehl`` is
the lubricated FE disk at one pig speed (:func:`fe_ehl_point`), and points that differ only
in ``speed`` are one speed continuation from the dry contact (:func:`fe_ehl_batch`): a
Stribeck curve of the real deformed disk.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from pigfem.core.errors import PigfemError
from pigfem.core.inputs import DEFAULT_MATERIAL, MATERIAL_ALIASES, MATERIALS
from pigfem.core.materials import MR_RATIO
from pigfem.sweep.declare import _DISK, _ELASTIC, Model, _decl, _disk, _outs, _young

__all__ = ["FE_MODELS", "fe_buckling_point", "fe_ehl_batch", "fe_ehl_point"]

_MATERIAL = _decl(f"material:s={DEFAULT_MATERIAL} mr_ratio:f={MR_RATIO}")
_MATERIAL_CHOICES = {"material": (*MATERIALS, *MATERIAL_ALIASES)}


def _material(p: Mapping):
    from pigfem.core.inputs import material_from

    name = MATERIAL_ALIASES.get(p["material"], p["material"])
    return material_from(name, _young(p, "fem"), p["nu"], mr_ratio=p["mr_ratio"])


def fe_buckling_point(p: Mapping) -> dict:
    """The buckling scan of one disk (``pigfem.fem.buckling.disk_buckling``).

    Parameters
    ----------
    p : mapping
        Disk geometry (``disk`` or ``rs, ri, t, clamping``, ``chamfer``) [m, -], ``E``
        [Pa] or ``shore``, ``nu`` [-], ``material``, ``mr_ratio`` [-], ``load``
        (``contact``: the rigid pipe; ``tip``: the thesis's dead rim load), ``mu`` [-],
        ``max_oversize_pct`` and ``step_pct`` [%], ``harmonics`` (n = 0..N),
        ``refinements``, ``mesh_size`` [m].

    Returns
    -------
    dict
        ``buckled``; ``buckling_oversize_pct`` [%] and ``n`` (unset when the disk does not
        buckle up to ``max_oversize_pct``); the volume-averaged membrane ``hoop_stress`` and
        ``radial_stress`` [Pa] at the critical (or last) state and their ratio
        ``hoop_over_radial`` [-]; ``dofs``.

    Notes
    -----
    The smallest eigenvalue of each harmonic tangent ``K_n`` along the oversize sweep;
    the disk buckles where the first one crosses zero (see :mod:`pigfem.fem.buckling`).
    """
    from pigfem.fem.buckling import disk_buckling

    disk, material = _disk(p), _material(p)
    size = p["mesh_size"]
    if p["load"] == "contact":
        from pigfem.fem.disk.pipe import PipeContact, PipeContactModel

        model = PipeContactModel(disk, material, PipeContact(p["mu"]), size=size)
    else:
        from pigfem.fem.disk.tip import DiskModel, TipLoad

        model = DiskModel(disk, material, TipLoad(p["mu"]), size=size)
    res = disk_buckling(
        model,
        p["max_oversize_pct"],
        step_pct=min(p["step_pct"], p["max_oversize_pct"]),
        harmonics=range(p["harmonics"] + 1),
        refinements=p["refinements"],
    )
    if res.failure and res.buckling_oversize_pct is None:
        # the sweep stopped before the end without a crossing: no verdict for this point
        raise PigfemError(f"buckling scan stopped: {res.failure}")
    buckled = res.buckling_oversize_pct is not None
    ratio = (
        res.hoop_stress / res.radial_stress
        if res.radial_stress and math.isfinite(res.radial_stress)
        else None
    )
    return {
        "buckled": buckled,
        "buckling_oversize_pct": res.buckling_oversize_pct,
        "n": res.n,
        "hoop_stress": res.hoop_stress,
        "radial_stress": res.radial_stress,
        "hoop_over_radial": ratio,
        "dofs": res.dofs,
    }


def _lubricated(p: Mapping):
    from pigfem.fem.lubricated.disk import LubricatedDisk

    return LubricatedDisk(
        _disk(p),
        _material(p),
        p["oversize_pct"],
        eta=p["eta"],
        sigma=p["sigma"],
        Ks=p["Ks"],
        mu_dry=p["mu_dry"],
        dp=p["dp"],
        size=p["mesh_size"],
    )


def _ehl_row(r) -> dict:
    return {k: getattr(r, k) for k in _FE_EHL_OUT}


def fe_ehl_point(p: Mapping) -> dict:
    """The lubricated FE disk at one pig speed (``pigfem.fem.lubricated.disk``).

    Parameters
    ----------
    p : mapping
        Disk geometry and elasticity as :func:`fe_buckling_point`, ``oversize_pct`` [%],
        ``speed`` [m/s], ``eta`` [Pa s], ``sigma`` [m], ``Ks`` [-], ``mu_dry`` [-], ``dp``
        [Pa], ``mesh_size`` [m].

    Returns
    -------
    dict
        ``mu`` [-], ``fwall`` [N/m], ``fcirc`` [N/rad], ``ffriction`` [N/m], ``h_min``,
        ``h_central`` [m], ``fluid_share`` [-], ``contact_length`` [m], ``iterations``.

    Notes
    -----
    Continued in speed from the dry pipe contact; the Reynolds film and the
    Greenwood-Williamson asperities act on the deformed surface (thesis Ch. 5, 7).
    """
    return _ehl_row(_lubricated(p).run([float(p["speed"])])[-1])


def fe_ehl_batch(ps: list) -> list:
    """:func:`fe_ehl_point` for points that differ only in ``speed``: one continuation;
    returns ``(outputs or exception, runtime_s)`` per point, in order."""
    import time

    t0 = time.perf_counter()
    order = sorted(range(len(ps)), key=lambda i: ps[i]["speed"])
    speeds = [float(ps[i]["speed"]) for i in order]
    out: list = [None] * len(ps)
    try:
        results = _lubricated(ps[0]).run(speeds)
    except Exception as exc:
        for i in order:
            out[i] = (exc, time.perf_counter() - t0)
        return out
    for i, r in zip(order, results, strict=True):
        out[i] = (_ehl_row(r), r.runtime_s)
    return out


_FE_EHL_OUT = _outs(
    "mu:f fwall:f fcirc:f ffriction:f h_min:f h_central:f fluid_share:f contact_length:f "
    "iterations:i"
)
_GEOMETRY = ("disk", "rs")

#: the buckling and lubricated-contact models, registered in :data:`pigfem.sweep.models.MODELS`
FE_MODELS = (
    Model(
        "fe-buckling",
        fe_buckling_point,
        {
            **_DISK,
            **_ELASTIC,
            **_MATERIAL,
            **_decl(
                "load:s=contact mu:f=0.3 max_oversize_pct:f=8.0 step_pct:f=1.0 harmonics:i=20 "
                "refinements:i=1 mesh_size:f"
            ),
        },
        _outs(
            "buckled:b buckling_oversize_pct:f n:i hoop_stress:f radial_stress:f "
            "hoop_over_radial:f dofs:i"
        ),
        requires=(_GEOMETRY,),
        choices={**_MATERIAL_CHOICES, "load": ("tip", "contact")},
        description="FEM disk buckling: oversize and wave number (harmonic stability)",
    ),
    Model(
        "fe-ehl",
        fe_ehl_point,
        {
            **_DISK,
            **_ELASTIC,
            **_MATERIAL,
            **_decl(
                "oversize_pct:f speed:f eta:f=1e-3 sigma:f=6.7e-6 Ks:f=0.0115 mu_dry:f=0.9 "
                "dp:f=0.0 mesh_size:f"
            ),
        },
        _FE_EHL_OUT,
        requires=(("oversize_pct",), ("speed",), _GEOMETRY),
        choices=_MATERIAL_CHOICES,
        description="lubricated FEM disk in the pipe: mu(speed) (soft EHL on the FE disk)",
        batch="speed",
        batch_fn=fe_ehl_batch,
    ),
)
