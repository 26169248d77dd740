"""
Pig driving pressure and bypass speed
=====================================

Four Baker Hughes disks at 2 % oversize, the analytical wall force with the thesis's
correction 1.45 and ``mu = 0.3``. The driving pressure balances the friction of the disks
(thesis Eq. 2.8, each disk also loaded by its share of the pressure, Eq. 3.17-3.18); a bypass
lets fluid past the pig, which then runs slower than the flow (Eq. 2.7):

.. math:: \\Delta P_{drive} = \\tfrac12 C_d \\rho (u_{mix} - u_{pig})^2

The bypass loss coefficient ``C_d`` is Idelchik's with Churchill's friction factor (Ch. 8).
"""

from dataclasses import replace

import matplotlib.pyplot as plt
import numpy as np

from pigfem.core import get_disk
from pigfem.flow.balance import PigDesign
from pigfem.studies import pig_balance

pig = PigDesign(get_disk("bh-53"), 4, 2.0, E=12.25e6, correction=1.45)
closed = pig_balance(pig, mu=0.3)
print(f"driving pressure {closed.dp_drive / 1e3:.1f} kPa, Cordell K {closed.cordell_K:.0f} N/m")

diameters = np.linspace(0.005, 0.15, 59)  # bypass diameter [m]
fig, ax = plt.subplots(figsize=(6, 4))
for umix in (0.5, 1.0, 2.0):  # mixture velocity [m/s]
    speed = []
    for d in diameters:
        bal = pig_balance(replace(pig, bypass_diameter=float(d)), mu=0.3, mixture_velocity=umix)
        speed.append(0.0 if bal.stuck else bal.pig_velocity)
    ax.plot(1e3 * diameters, speed, label=f"umix = {umix} m/s")
ax.set_xlabel("bypass diameter [mm]")
ax.set_ylabel("pig speed [m/s]")
ax.set_title(f"bh-53 x 4 at 2 %: driving pressure {closed.dp_drive / 1e3:.1f} kPa")
ax.legend()
fig.tight_layout()

# %%
# Where a curve reaches zero the bypass passes the whole flow at less than the driving
# pressure: the pig stops (``PigBalance.stuck``). The slower the flow, the smaller the bypass
# that stops the pig.
