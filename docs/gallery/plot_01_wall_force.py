"""
The wall force of a custom disk
===============================

The analytical wall force model (thesis Ch. 3.1) gives the force per metre of circumference
with which a clamped, bent sealing disk presses on the pipe wall. Here a disk of your own,
20 mm thick, 400 mm in diameter, on spacers of 60 % clamping, in pipes from 1 to 6 %
oversize, for three thicknesses. The model is vectorized over oversize, so a whole curve is
one call.
"""

import matplotlib.pyplot as plt
import numpy as np

from pigfem.analytical import wall_force
from pigfem.core import SealingDisk

oversize = np.linspace(1.0, 6.0, 26)  # [%]
fig, ax = plt.subplots(figsize=(6, 4))
for t in (0.015, 0.020, 0.025):  # thickness [m]
    disk = SealingDisk(rs=0.20, ri=0.07, t=t, clamping=0.60, chamfer=0.001)
    res = wall_force(disk, oversize, E=12.25e6, nu=0.45, mu=0.3)
    ax.plot(res.oversize_pct, res.fwall, label=f"t = {1e3 * t:.0f} mm")
    # the thesis states the model for beta <= pi/2; pigfem flags roots beyond it
    beyond = np.asarray(res.beta_beyond_half_pi)
    if beyond.any():
        ax.plot(res.oversize_pct[beyond], res.fwall[beyond], "kx")
ax.set_xlabel("oversize [%]")
ax.set_ylabel("wall force Fwall [N/m]")
ax.set_title("Analytical wall force, rs = 200 mm, clamping 60 %, mu = 0.3")
ax.legend()
fig.tight_layout()

# %%
# The result also carries the arc angle, the friction and the pull force of the whole disk:
row = res.rows()[10]
print({k: round(v, 4) for k, v in row.items() if not isinstance(v, bool)})
