"""Distances between deformed shapes: the FE mid-surface against the analytical arc."""

from __future__ import annotations

import numpy as np

__all__ = ["hausdorff", "point_to_polyline"]


def point_to_polyline(p, poly):
    """Distance of points p (2, m) to the polyline poly (2, k) [m]."""
    a, b = poly[:, :-1], poly[:, 1:]
    ab = b - a
    ap = p[:, :, None] - a[:, None, :]
    s = np.clip(np.einsum("imk,ik->mk", ap, ab) / np.einsum("ik,ik->k", ab, ab), 0.0, 1.0)
    d = ap - s[None] * ab[:, None, :]
    return np.sqrt(np.einsum("imk,imk->mk", d, d)).min(axis=1)


def hausdorff(c1, c2) -> float:
    """Symmetric Hausdorff distance between two polylines (2, n) [m]."""
    return float(max(point_to_polyline(c1, c2).max(), point_to_polyline(c2, c1).max()))
