"""
A Stribeck curve
================

The Winkler soft-EHL model (thesis Ch. 5) of the rim contact of Table 5.1: the disk surface on
a Winkler foundation, Greenwood-Williamson asperities and a Reynolds film, balanced at every
node. As the pig speeds up the film carries more of the wall force and the asperity friction
falls, along a Stribeck-like curve over the lubrication parameter ``eta u / Fwall`` (Fig. 5.7),
while the fluid shear grows. At low speed the friction coefficient is about ``mu_dry / 0.87``
rather than ``mu_dry = 0.9``: the model's contact pressure integrates to more than the wall
force (its conservation of force is below 1). A coarse mesh of 150 nodes keeps this quick.
"""

import matplotlib.pyplot as plt
import numpy as np

from pigfem.lubrication import stribeck

curve = stribeck(speeds=np.logspace(-1, 2, 10), n_nodes=150)

fig, ax = plt.subplots(figsize=(6, 4))
ax.loglog(curve.lubrication, curve.mu, "o-", label="total")
ax.loglog(curve.lubrication, curve.mu_asperity, "--", label="asperities")
ax.loglog(curve.lubrication, curve.mu_fluid, ":", label="fluid shear")
ax.set_xlabel("lubrication parameter eta u / Fwall [m]")
ax.set_ylabel("friction coefficient mu [-]")
ax.set_title("Stribeck curve, thesis Table 5.1 contact")
ax.legend()
fig.tight_layout()
for u, mu in zip(curve.speed, curve.mu, strict=True):
    print(f"u = {u:7.3f} m/s: mu = {mu:.3f}")
