"""
Fcirc against oversize for three materials
==========================================

The finite element model of the disk (thesis Ch. 3.2): the Baker Hughes 12" disk clamped at
53.25 %, loaded at the rim corner by a radial force and ``mu = 0.3`` times it axially, the rim
driven inward under displacement control. Three large-deformation materials with the same
small-strain moduli (E = 12.25 MPa, nu = 0.45): Hencky, Mooney-Rivlin and St.Venant-Kirchhoff.
A coarse mesh (15 mm elements, refined at the rim and the spacer edge) keeps this fast; the
default mesh is ``t / 3``.
"""

import matplotlib.pyplot as plt

from pigfem.core import Hencky, StVenantKirchhoff, get_disk
from pigfem.core.materials import default_mooney_rivlin
from pigfem.fem.disk import DiskModel, TipLoad

disk = get_disk("bh-53")
E, nu = 12.25e6, 0.45
materials = {
    "Hencky": Hencky(E, nu),
    "Mooney-Rivlin": default_mooney_rivlin(E, nu),
    "St.Venant-Kirchhoff": StVenantKirchhoff(E, nu),
}
oversize = [0.5, 1.0, 2.0, 3.0, 4.0, 5.0]  # [%]

fig, ax = plt.subplots(figsize=(6, 4))
for name, material in materials.items():
    model = DiskModel(disk, material, TipLoad(mu=0.3), size=0.015)
    curve = model.sweep(oversize)
    ax.plot(curve.column("oversize_pct"), curve.column("fcirc"), "o-", label=name)
    print(f"{name:20s} {model.dofs} DOFs, {curve.runtime_s:.1f} s")
ax.set_xlabel("oversize [%]")
ax.set_ylabel("Fcirc [N/rad]")
ax.set_title("Disk FEM, bh-53, mu = 0.3")
ax.legend()
fig.tight_layout()

# %%
# St.Venant-Kirchhoff softens in compression (its stress-stretch curve has a maximum at a
# stretch of ``1/sqrt(3)``), so it falls below the other two as the spacer edge compresses.
