"""
Friction of the lubricated FE disk against speed
================================================

The lubricant film solved on the deformed finite element disk in the pipe
(:mod:`pigfem.fem.lubricated`): the Reynolds film with cavitation and the thesis's
Greenwood-Williamson asperities act on the current surface, and the equilibrium and the film
are solved together, continued in speed from the dry contact. A sharp rim corner touches
the wall over a fraction of a millimetre and stays in boundary lubrication; a worn land (a
chamfer parallel to the wall) lets the film carry part of the load, and the friction
coefficient falls with speed. Coarse mesh, water.
"""

import matplotlib.pyplot as plt
import numpy as np

from pigfem.core import Hencky, get_disk
from pigfem.fem.lubricated.disk import LubricatedDisk

speeds = np.geomspace(1e-2, 10.0, 7)
fig, ax = plt.subplots(figsize=(6, 4))
for chamfer in (0.0, 0.002):
    disk = get_disk("bh-53", chamfer=chamfer)
    model = LubricatedDisk(disk, Hencky(12.25e6, 0.45), 3.0, size=0.0075)
    curve = model.run(speeds)
    label = "sharp corner" if chamfer == 0 else f"{chamfer * 1e3:g} mm chamfer"
    ax.semilogx(speeds, [r.mu for r in curve], "o-", label=label)
    print(label, " ".join(f"{r.mu:.3f}" for r in curve))
ax.set_xlabel("pig speed [m/s]")
ax.set_ylabel("friction coefficient mu [-]")
ax.set_title("bh-53 at 3 % in the pipe, water: mu(speed) of the FE disk")
ax.legend()
fig.tight_layout()
