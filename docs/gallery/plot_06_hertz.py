"""
Hertz check: a cylinder pressed on a flat
=========================================

The FE contact against Hertz's line contact (thesis App. D.1-D.2; Johnson 1985, Sec. 4.3):
the thesis's half cylinder, R = 2 m, E = 12.25 MPa, nu = 0.45, plane strain, on a rigid flat.
Hertz gives the contact half-width and the peak pressure for the force per metre:

.. math:: a = \\sqrt{\\frac{4 F R}{\\pi E^*}}, \\qquad p_0 = \\sqrt{\\frac{F E^*}{\\pi R}},
          \\qquad E^* = \\frac{E}{1 - \\nu^2}

The Winkler foundation of the EHL model replaces the half-space by independent springs; its
stiffness ``K2`` is the thesis's mean of the two matches, ``1.013 E*``.
"""

import matplotlib.pyplot as plt
import numpy as np

from pigfem.analytical import effective_modulus, hertz_line_contact, winkler_stiffness
from pigfem.fem import HertzFEM

indentation = [0.01, 0.02, 0.04, 0.08]  # [m]
model = HertzFEM(size=0.5, refine=4, max_indentation=max(indentation))
points = model.run(indentation)

force = np.array([p.force for p in points])
E_star = effective_modulus(12.25e6, 0.45)
forces = np.linspace(0.01, 1.1, 100) * force.max()
hertz = hertz_line_contact(forces, 2.0, E_star)

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 4))
ax1.plot(forces / 1e3, 1e3 * hertz.half_width, "k-", label="Hertz")
ax1.plot(force / 1e3, [1e3 * p.half_width for p in points], "o", label="FEM")
ax1.set_xlabel("F [kN/m]")
ax1.set_ylabel("half-width a [mm]")
ax1.legend()
ax2.plot(forces / 1e3, hertz.peak_pressure / 1e6, "k-", label="Hertz")
ax2.plot(force / 1e3, [p.peak_pressure / 1e6 for p in points], "o", label="FEM")
ax2.set_xlabel("F [kN/m]")
ax2.set_ylabel("peak pressure p0 [MPa]")
ax2.legend()
fig.suptitle("Cylinder R = 2 m on a flat, coarse mesh")
fig.tight_layout()

for p in points:
    print(
        f"delta {1e3 * p.indentation:4.0f} mm: a {p.half_width / p.half_width_hertz - 1:+.2%}, "
        f"p0 {p.peak_pressure / p.peak_pressure_hertz - 1:+.2%} from Hertz"
    )
print(f"Winkler K2 (mean match) = {winkler_stiffness(E_star) / E_star:.3f} E*")
