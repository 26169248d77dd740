"""Distances between deformed shapes: the FE mid-surface against the analytical arc."""

from __future__ import annotations

import numpy as np

__all__ = ["hausdorff", "point_to_polyline"]


def point_to_polyline(p, poly):
    """Distance of points p (2, m) to the polyline poly (2, k) [m].

    Parameters
    ----------
    p : numpy.ndarray, shape (2, m)
        Points [m].
    poly : numpy.ndarray, shape (2, k)
        Polyline vertices [m], k >= 2.

    Returns
    -------
    numpy.ndarray, shape (m,)
        Shortest distance of each point to any segment [m].

    Examples
    --------
    >>> import numpy as np
    >>> from pigfem.studies.shape import point_to_polyline
    >>> line = np.array([[0.0, 1.0], [0.0, 0.0]])
    >>> point_to_polyline(np.array([[0.5, 2.0], [0.3, 0.0]]), line).tolist()
    [0.3, 1.0]
    """
    a, b = poly[:, :-1], poly[:, 1:]
    ab = b - a
    ap = p[:, :, None] - a[:, None, :]
    s = np.clip(np.einsum("imk,ik->mk", ap, ab) / np.einsum("ik,ik->k", ab, ab), 0.0, 1.0)
    d = ap - s[None] * ab[:, None, :]
    return np.sqrt(np.einsum("imk,imk->mk", d, d)).min(axis=1)


def hausdorff(c1, c2) -> float:
    """Symmetric Hausdorff distance between two polylines (2, n) [m].

    Parameters
    ----------
    c1, c2 : numpy.ndarray, shape (2, n1) and (2, n2)
        Polyline vertices [m].

    Notes
    -----
    Thesis Fig. 3.11 sets the FE and analytical deformed shapes side by side; pigfem
    measures their difference by the Hausdorff distance of the polylines (points to segments):

    .. math:: d_H = \\max\\Big(\\max_{a \\in c_1} \\min_{b \\in c_2} |a - b|,\\;
              \\max_{b \\in c_2} \\min_{a \\in c_1} |a - b|\\Big)

    Examples
    --------
    Two parallel segments 0.1 m apart, and the analytical arc against a coarser copy:

    >>> import numpy as np
    >>> from pigfem.analytical.arc import analytical_arc
    >>> from pigfem.core import get_disk
    >>> from pigfem.studies.shape import hausdorff
    >>> a, b = np.array([[0.0, 1.0], [0.0, 0.0]]), np.array([[0.0, 1.0], [0.1, 0.1]])
    >>> round(hausdorff(a, b), 6)
    0.1
    >>> arc = analytical_arc(get_disk("bh-53"), 2.0)
    >>> hausdorff(arc, analytical_arc(get_disk("bh-53"), 2.0, n=11)) < 1e-4
    True
    """
    return float(max(point_to_polyline(c1, c2).max(), point_to_polyline(c2, c1).max()))
