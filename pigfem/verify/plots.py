"""Small matplotlib helpers shared by the verification cases' figures (Agg backend, no display)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

__all__ = ["ladder_plot", "pyplot", "save"]


def pyplot():
    """``matplotlib.pyplot`` on the non-interactive Agg backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, path, dpi: int = 120) -> Path:
    """Lay out, write and close a figure; returns its path."""
    plt = pyplot()
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return Path(path)


def ladder_plot(
    series: Mapping[str, Mapping],
    path,
    *,
    xlabel: str,
    ylabel: str,
    title: str,
    x: str = "h",
    y: str = "error",
) -> Path:
    """Log-log error ladders: one line per series entry that has both ``x`` and ``y``."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5, 4))
    for name, s in series.items():
        if x in s and y in s:
            ax.loglog(s[x], s[y], "o-", label=name)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    return save(fig, path)
