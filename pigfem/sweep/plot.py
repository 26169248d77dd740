"""Charts of parameter sweeps: contours of an output over two parameters, lines over one."""

from __future__ import annotations

from pathlib import Path

from pigfem.core.errors import InputError

__all__ = ["plot_sweep"]


def plot_sweep(result, path, *, x=None, y=None, z=None, title=None) -> Path:
    """Chart of a sweep: ``z`` over one parameter (lines) or contours over two.

    Parameters
    ----------
    result : pigfem.sweep.run.SweepResult
        Its ``model``, ``rows`` and ``axes`` are used.
    path : path
        PNG file to write.
    x, y : str, optional
        Parameters on the axes (default: the first two varied ones; ``y=None`` with one
        varied parameter gives a line plot). Further varied parameters give one line per
        value in a line plot; in a contour plot they are held at their first value.
    z : str, optional
        Output to chart (default ``fcirc``, ``dp_drive`` for ``pig``, ``mu`` for ``ehl``).

    Returns
    -------
    pathlib.Path
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    axes = list(result.axes)
    z = z or {"pig": "dp_drive", "ehl": "mu"}.get(result.model, "fcirc")
    if not axes and x is None:
        raise InputError("nothing varies in this sweep: no chart to draw")
    # the fastest axis (usually the oversize) across, the next one up
    x = x or axes[-1]
    if y is None and len(axes) >= 2 and x == axes[-1]:
        y = axes[-2]
    ok = [r for r in result.rows if r["status"] == "ok" and r.get(z) is not None]
    if not ok:
        raise InputError(f"no successful point has {z!r} to chart")
    for name in (x, y):
        if name is not None and name not in ok[0]:
            raise InputError(f"{name!r} is not a parameter of the sweep")
    others = [a for a in axes if a not in (x, y)]
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    if y is None:
        groups: dict[tuple, list] = {}
        for r in ok:
            groups.setdefault(tuple(r[a] for a in others), []).append(r)
        for gkey, rs in groups.items():
            rs = sorted(rs, key=lambda r: r[x])
            label = ", ".join(f"{a}={v}" for a, v in zip(others, gkey, strict=True))
            ax.plot([r[x] for r in rs], [r[z] for r in rs], marker="o", label=label or None)
        if len(groups) > 1:
            ax.legend(fontsize="small")
        ax.set_ylabel(_label(z))
    else:
        first = {a: ok[0][a] for a in others}
        sel = [r for r in ok if all(r[a] == v for a, v in first.items())]
        xs, ys, zs = ([r[k] for r in sel] for k in (x, y, z))
        if len(sel) < 3:
            raise InputError("a contour chart needs at least three successful points")
        cs = ax.tricontourf(xs, ys, zs, levels=14, cmap="viridis")
        ax.tricontour(xs, ys, zs, levels=14, colors="k", linewidths=0.4)
        ax.plot(xs, ys, "k.", markersize=2)
        bad = [r for r in result.rows if r["status"] != "ok"]
        if bad:
            ax.plot([r[x] for r in bad], [r[y] for r in bad], "rx", label="failed")
            ax.legend(fontsize="small")
        fig.colorbar(cs, ax=ax, label=_label(z))
        ax.set_ylabel(_label(y))
        if first:
            ax.set_title(", ".join(f"{a}={v}" for a, v in first.items()), fontsize="small")
    ax.set_xlabel(_label(x))
    fig.suptitle(title or f"{result.model}: {z}")
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _label(name: str) -> str:
    return f"{name} [{_UNITS[name]}]" if name in _UNITS else name


_UNITS = {
    "oversize_pct": "%",
    "clamping": "-",
    "fcirc": "N/rad",
    "fwall": "N/m",
    "ffriction": "N/m",
    "faxial": "N",
    "dp": "Pa",
    "dp_drive": "Pa",
    "t": "m",
    "rs": "m",
    "chamfer": "m",
    "E": "Pa",
    "speed": "m/s",
    "mixture_velocity": "m/s",
    "beta": "rad",
}
