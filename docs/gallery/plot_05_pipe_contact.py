"""
The disk in a pipe
==================

Instead of the thesis's rim load, the pipe wall as a rigid cylinder with Coulomb friction: its
radius is stepped down to the pipe radius of each oversize, so the oversize is imposed
exactly and the contact decides where the disk touches. pigfem's verification finds the two
load models within about 2 % over 1-7 % oversize at ``mu = 0.3``.
"""

import matplotlib.pyplot as plt

from pigfem.core import Hencky, get_disk
from pigfem.fem.disk import DiskModel, PipeContact, PipeContactModel, TipLoad

disk, material = get_disk("bh-53"), Hencky(12.25e6, 0.45)
oversize = [0.5, 1.0, 2.0, 3.0, 4.0]  # [%]

pipe = PipeContactModel(disk, material, PipeContact(mu=0.3), size=0.015)
in_pipe = pipe.sweep(oversize, keep_states=True)
rim = DiskModel(disk, material, TipLoad(mu=0.3), size=0.015).sweep(oversize)

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 4))
ax1.plot(in_pipe.column("oversize_pct"), in_pipe.column("fcirc"), "o-", label="rigid pipe")
ax1.plot(rim.column("oversize_pct"), rim.column("fcirc"), "s--", label="rim load (thesis)")
ax1.set_xlabel("oversize [%]")
ax1.set_ylabel("Fcirc [N/rad]")
ax1.legend()
for point, x in zip(in_pipe.points, in_pipe.states, strict=True):
    mid = pipe.midsurface(x)
    ax2.plot(mid[0], mid[1], label=f"{point.oversize_pct:.1f} %")
ax2.axvline(disk.rs, color="0.6", lw=0.8)
ax2.set_xlabel("r [m]")
ax2.set_ylabel("z [m]")
ax2.set_title("mid-surface of the disk in the pipe")
ax2.legend(fontsize="small")
fig.tight_layout()
