"""
The film under the rim
======================

One solve of the Winkler soft-EHL model (thesis Ch. 5) at 1 m/s for the contact of Table 5.1:
the film height and the three pressures along the contact. The local balance
``Pt - Pa - Pf = 0`` holds at every node: the Winkler contact pressure ``Pt`` is carried by
the asperities ``Pa`` and the fluid ``Pf``.
"""

import matplotlib.pyplot as plt

from pigfem.lubrication import solve_ehl

sol = solve_ehl(speed=1.0, n_nodes=200)
sigma = sol.params.sigma
x = 1e3 * sol.x

fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(6, 5))
ax1.plot(x, sol.film_height / sigma)
ax1.set_ylabel("film height h / sigma")
ax1.set_title(f"u = {sol.speed} m/s: mu = {sol.mu:.3f}")
ax2.plot(x, sol.pressure_contact / 1e6, label="contact Pt")
ax2.plot(x, sol.pressure_asperity / 1e6, label="asperities Pa")
ax2.plot(x, sol.pressure_fluid / 1e6, label="fluid Pf")
ax2.set_xlabel("x along the pipe [mm]")
ax2.set_ylabel("pressure [MPa]")
ax2.legend()
fig.tight_layout()
