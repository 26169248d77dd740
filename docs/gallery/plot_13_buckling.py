"""
When a sealing disk buckles
===========================

The harmonic stability check of the large-deformation disk (:mod:`pigfem.fem.buckling`): at
each converged axisymmetric state of an oversize sweep the smallest eigenvalue of the
tangent ``K_n`` of every wave number ``n`` around the circumference. Where the first one
crosses zero the disk buckles into ``n`` waves. Here the Baker Hughes 53.25 % disk under the
thesis's frictional rim load on a free rim (the tip-load model), on a coarse mesh: it
wrinkles at about a third of a percent into three waves. Held by the pipe wall with
friction the same disk does not buckle up to 8 % (``pigfem buckling --load contact``).
"""

import matplotlib.pyplot as plt

from pigfem.core import Hencky, get_disk
from pigfem.fem.buckling import disk_buckling
from pigfem.fem.disk import DiskModel, TipLoad

disk = get_disk("bh-53")
model = DiskModel(disk, Hencky(12.25e6, 0.45), TipLoad(0.3), size=disk.t / 2)
res = disk_buckling(model, 0.6, step_pct=0.1, harmonics=range(6), refinements=0)

fig, ax = plt.subplots(figsize=(6, 4))
for i, n in enumerate(res.harmonics):
    ax.plot(res.oversizes_pct, res.eigenvalues[:, i], "o-", label=f"n = {n}")
ax.axhline(0.0, color="k", lw=0.8)
ax.set_xlabel("oversize [%]")
ax.set_ylabel("smallest eigenvalue of K_n, lambda rs^2 / mu [-]")
ax.set_title(f"bh-53 on a free rim: buckles at {res.buckling_oversize_pct:.2f} %, n = {res.n}")
ax.legend(ncol=3, fontsize=8)
fig.tight_layout()
print(f"buckling oversize {res.buckling_oversize_pct:.3f} %, n = {res.n}")
