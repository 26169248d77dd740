"""
The correction factor for your clamping rate
============================================

The thesis found that the analytical model underpredicts the FE model by a constant factor
``C = 1.45`` (Ch. 3.3) and fitted ``E_fit = C E``. pigfem's own study finds the factor is
close to 1.45 at the thesis's clamping rates and lower at high clamping and for thin disks.
For a clamping rate of your own, the factor is the ratio of the FE curve to the analytical
one at the same modulus, here for the Baker Hughes disk on a 58 % spacer.
"""

import matplotlib.pyplot as plt
import numpy as np

from pigfem.analytical import wall_force
from pigfem.core import Hencky, get_disk
from pigfem.fem.disk import DiskModel, TipLoad

E, nu, mu = 12.25e6, 0.45, 0.3
disk = get_disk("bh-53", clamping=0.58)
oversize = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]  # [%]

fe = DiskModel(disk, Hencky(E, nu), TipLoad(mu), size=0.015).sweep(oversize)
an = wall_force(disk, fe.column("oversize_pct"), E=E, nu=nu, mu=mu)
factor = fe.column("fcirc") / an.fcirc

fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(fe.column("oversize_pct"), factor, "o-", label="FEM / analytical")
ax.axhline(1.45, color="k", ls="--", label="thesis, 1.45")
ax.set_xlabel("oversize [%]")
ax.set_ylabel("correction factor C [-]")
ax.set_ylim(1.0, 1.8)
ax.set_title("Correction factor at 58 % clamping (Hencky, coarse mesh)")
ax.legend()
fig.tight_layout()
print(f"mean factor over 1-6 %: {np.mean(factor):.3f}")

# %%
# Use the factor in the analytical model as ``E = C * E_material``; ``pigfem wall-force
# --correction C`` does the same on the command line.
