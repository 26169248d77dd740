"""The thesis's constants, named once.

Every model, default and verification case that uses one of these numbers imports it from
here, so a reader sees where it comes from and a change reaches every use.
"""

from __future__ import annotations

__all__ = ["CORRECTION_THESIS", "E_THESIS", "NU_THESIS"]

#: Young's modulus of the thesis's linear disk material [Pa] (Table 5.1; the FE model of
#: Ch. 3.2 and the small-strain moduli of pigfem's assumed Mooney-Rivlin material)
E_THESIS = 12.25e6
#: Poisson's ratio of the thesis's disk material [-] (Table 5.1)
NU_THESIS = 0.45
#: the thesis's correction factor between the FE model and the analytical wall force model,
#: E_fit = C E (Ch. 3.3, Table 4.1 caption)
CORRECTION_THESIS = 1.45
