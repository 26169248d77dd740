"""What the Stribeck cases of the lubricated FE disk share: the checks of a curve, the
Winkler-EHL curve of the same disk beside it, and the records for the figures."""

from __future__ import annotations

import time

import numpy as np

from pigfem.verify import compare

E, NU = 12.25e6, 0.45

#: dry limit of the wall force: the asperity law stands in for the penalty (an approach of
#: a few sigma moves Fwall by about 0.3 %)
DRY_TOL = 0.01
#: dry limit of mu at 1e-3 m/s: the film carries below 1e-4 of the wall force there
MU_DRY_TOL = 1e-3
#: a fall of the film share smaller than this is the Newton's tolerance, not physics [-]
SHARE_TOL = 1e-6
#: a rise of mu smaller than this is the Newton's tolerance, not physics [-]
MU_RISE_TOL = 1e-5
#: the mixed regime: the film carries at least this share of the wall force by MIXED_TOP
MIXED_SHARE = 0.01
#: top of the checked falling branch [m/s]: twice the fastest pig (1-5 m/s, thesis Ch. 2);
#: above it the Couette shear eta U / h may turn the curve up (the Stribeck minimum)
MIXED_TOP = 10.0
#: the Winkler Newton stalls below about 0.1 m/s on a 2 mm land (poor lubrication)
WINKLER_MIN_SPEED = 0.1
#: nodes of the Winkler footprint mesh (its graded mesh; the solve takes 0.05 s a speed)
WINKLER_NODES = 400
#: speeds of the side-by-side FE/Winkler rows [m/s]
SIDE_BY_SIDE = (0.1, 1.0, 10.0)
#: the film plotted where it is thinner than this [m] (the front face gap is millimetres)
PROFILE_H = 60e-6


def winkler(disk, oversize, fwall, speeds, land):
    """Winkler-EHL Stribeck of a disk: the wall force model's arc angle of ``disk`` (sharp
    or chamfered), the FE dry wall force ``fwall`` [N/m], a flat land of ``land`` [m]."""
    from pigfem.analytical import wall_force
    from pigfem.core.errors import PigfemError
    from pigfem.lubrication import EHLParams, geometry_of, solve_ehl, stribeck

    wf = wall_force(disk, oversize, E=E, nu=NU, mu=0.9)
    params = EHLParams(fwall=fwall, beta=float(wf.beta), chamfer=land, E=E, nu=NU)
    geo = geometry_of(params)
    t0 = time.perf_counter()
    fast = [u for u in speeds if u >= WINKLER_MIN_SPEED * (1 - 1e-9)]
    out = {"footprint": float(geo.a_plus - geo.a_minus), "land": land, "failed": []}
    try:
        curve = stribeck(params, fast, n_nodes=WINKLER_NODES)
        x, mu, asp = curve.speed.tolist(), curve.mu.tolist(), curve.mu_asperity.tolist()
    except PigfemError:
        # one speed at a time, each from the solver's own starts: keep what converges
        x, mu, asp = [], [], []
        for u in fast:
            try:
                s = solve_ehl(params, u, n_nodes=WINKLER_NODES)
            except PigfemError as exc:
                out["failed"].append(f"{u:g} m/s: {exc}")
                continue
            x.append(u)
            mu.append(float(s.mu))
            asp.append(float(s.friction_asperity / params.fwall))
    # the film's share as the FE disk's: what the asperities do not carry of Fwall
    share = [1.0 - a / params.mu_dry for a in asp]
    out.update(x=x, y=mu, share=share, runtime_s=time.perf_counter() - t0)
    return out


def at(xs, ys, u):
    """ys at the speed u of xs (None when u is not among them)."""
    for x, y in zip(xs, ys, strict=True):
        if abs(x - u) <= 1e-9 * u:
            return y
    return None


def listed(u, speeds) -> bool:
    """Whether the speed u [m/s] is one of speeds (to round-off)."""
    return any(abs(u - v) <= 1e-9 * v for v in speeds)


def checks(case, label, model, rs, dry, runtime, resolution, source, *, start=None):
    """The checks of one FE curve (see the case's docstring).

    ``start`` is the slowest record on the mesh of ``dry`` when the curve runs on another
    (the dry limit is checked on one mesh); by default the curve's first record.
    """
    kw = dict(dofs=model.dofs, runtime_s=runtime, resolution=resolution)
    slow = rs[0]
    same = start if start is not None else slow
    mu = np.array([r.mu for r in rs])
    share = np.array([r.fluid_share for r in rs])
    u = np.array([r.speed for r in rs])
    out = [
        compare(
            case,
            f"{label}: Fwall at {same.speed:g} m/s vs dry contact [N/m]",
            same.fwall,
            dry.fwall,
            DRY_TOL,
            source=source,
            note=""
            if start is None
            else f"both on the start mesh ({same.dofs} DOFs); the "
            f"curve's mesh gives {slow.fwall:.1f} N/m",
            **kw,
        ),
        compare(
            case,
            f"{label}: mu at {slow.speed:g} m/s vs mu_dry [-]",
            slow.mu,
            model.mu_dry,
            MU_DRY_TOL,
            kind="abs",
            source="asperity friction mu_dry p_asp (the boundary end of the Stribeck curve)",
            note=f"film share {slow.fluid_share:.2g} at {slow.speed:g} m/s",
            **kw,
        ),
        compare(
            case,
            f"{label}: largest fall of the film share of Fwall between speeds [-]",
            max(float(np.max(share[:-1] - share[1:])), 0.0),
            0.0,
            SHARE_TOL,
            kind="abs",
            source="Reynolds: the wedge film's load grows with the entrainment speed",
            note=f"film share {share[0]:.2g} at {u[0]:g} m/s to {share[-1]:.3g} at {u[-1]:g} m/s",
            **kw,
        ),
    ]
    fluid = mu - model.mu_dry * (1.0 - share)
    out.append(
        compare(
            case,
            f"{label}: smallest fluid friction mu - mu_dry (1 - film share) [-]",
            min(float(np.min(fluid)), 0.0),
            0.0,
            SHARE_TOL,
            kind="abs",
            source="Couette shear eta U / h opposes the sliding",
            note=f"fluid friction {fluid[0]:.2g} at {u[0]:g} m/s to {fluid[-1]:.3g} at "
            f"{u[-1]:g} m/s",
            **kw,
        )
    )
    low = u <= MIXED_TOP * (1 + 1e-9)
    top_share = float(share[low][-1])
    rise = max(float(np.max(np.diff(mu[low]))), 0.0)
    if top_share >= MIXED_SHARE:
        out.append(
            compare(
                case,
                f"{label}: largest rise of mu up to {MIXED_TOP:g} m/s (mixed regime) [-]",
                rise,
                0.0,
                MU_RISE_TOL,
                kind="abs",
                source="Stribeck: the film takes load off the asperities (thesis Fig. 5.7)",
                note=f"mu {mu[0]:.4f} to {mu[low][-1]:.4f}; film share {top_share:.3g} at "
                f"{MIXED_TOP:g} m/s",
                **kw,
            )
        )
    else:
        out.append(
            compare(
                case,
                f"{label}: rise of mu from {u[0]:g} to {u[-1]:g} m/s (boundary lubrication) [-]",
                float(mu[-1] - mu[0]),
                0.0,
                MU_DRY_TOL,
                kind="abs",
                informational=True,
                note=f"film share {top_share:.2g} at {MIXED_TOP:g} m/s (below "
                f"{MIXED_SHARE:g}): no mixed regime, the viscous shear adds to mu_dry",
                **kw,
            )
        )
    return out


def side_by_side(case, label, rs, win):
    out = []
    for u in SIDE_BY_SIDE:
        fe = at([r.speed for r in rs], [r.mu for r in rs], u)
        wk = at(win["x"], win["y"], u)
        if fe is None or wk is None:
            continue
        out.append(
            compare(
                case,
                f"{label}: mu at {u:g} m/s, FE disk vs Winkler-EHL [-]",
                fe,
                wk,
                0.1,
                informational=True,
                source="thesis Ch. 5 Winkler-EHL, analytical footprint, FE dry Fwall",
                note=f"Winkler footprint {win['footprint'] * 1e3:.2f} mm on a "
                f"{win['land'] * 1e3:g} mm land: a flat land, not the FE rim's shape",
                runtime_s=win["runtime_s"],
                dofs=WINKLER_NODES,
            )
        )
    return out


def series(rs, model, dry, dry_length, win, runtime):
    return {
        "x": [r.speed for r in rs],
        "y": [r.mu for r in rs],
        "fluid_share": [r.fluid_share for r in rs],
        "fwall": [r.fwall for r in rs],
        "h_min": [r.h_min for r in rs],
        "contact_length": [r.contact_length for r in rs],
        "iterations": [r.iterations for r in rs],
        "runtime_s": runtime,
        "dofs": model.dofs,
        "fwall_dry": dry.fwall,
        "contact_length_dry": dry_length,
        "winkler": win,
    }


def profile(r):
    """Film and pressure of a :class:`~pigfem.fem.lubricated.disk.DiskEHL` where the film is
    thinner than ``PROFILE_H`` (and one node either side)."""
    on = np.flatnonzero(r.h < PROFILE_H)
    sl = slice(max(on.min() - 1, 0), min(on.max() + 2, r.z.size)) if on.size else slice(None)
    return {"x": r.z[sl].tolist(), "h": r.h[sl].tolist(), "p": r.p[sl].tolist()}


def profile_figure(plt, profiles, title, fine=None):
    """Film thickness and pressure along the wall at each speed (``profile`` records);
    ``fine`` the same speeds on a finer rim, dashed. Returns the figure."""
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for i, (speed, p) in enumerate(profiles.items()):
        col = colors[i % len(colors)]
        z = np.asarray(p["x"]) * 1e3
        ax[0].semilogy(z, np.asarray(p["h"]) * 1e6, "o-", ms=3, color=col, label=speed)
        ax[1].plot(z, np.asarray(p["p"]) / 1e6, "o-", ms=3, color=col, label=speed)
        q = (fine or {}).get(speed)
        if q:
            zf = np.asarray(q["x"]) * 1e3
            ax[0].semilogy(zf, np.asarray(q["h"]) * 1e6, "--", color=col, lw=0.8)
            ax[1].plot(zf, np.asarray(q["p"]) / 1e6, "--", color=col, lw=0.8)
    ax[0].set(xlabel="z along the wall [mm]", ylabel="film thickness h [um]")
    ax[0].set_title(title, fontsize=9)
    ax[1].set(xlabel="z along the wall [mm]", ylabel="film + asperity pressure [MPa]")
    if fine:
        ax[1].set_title("dashed: rim refined once more", fontsize=8)
    for a in ax:
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=7, title="U [m/s]")
    return fig
