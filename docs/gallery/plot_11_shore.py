"""
From Shore A hardness to Young's modulus
========================================

The disk's rubber is specified by its Shore A hardness. Two conversions of thesis App. B:
Gent's relation and the British standard's (Table B.1). pigfem uses Gent's when a model is
given a hardness instead of a modulus.
"""

import matplotlib.pyplot as plt
import numpy as np

from pigfem.core import shore_to_E_bs, shore_to_E_gent

shore = np.linspace(50.0, 90.0, 81)
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(shore, shore_to_E_gent(shore) / 1e6, label="Gent")
ax.plot(shore, shore_to_E_bs(shore) / 1e6, label="British standard")
table_b1 = np.array([65.0, 70.0, 75.0, 80.0, 85.0])
ax.plot(table_b1, [4.43, 5.52, 7.05, 9.35, 13.18], "ko", mfc="none", label="Table B.1, Gent")
ax.plot(table_b1, [4.30, 5.29, 6.52, 8.09, 10.21], "ks", mfc="none", label="Table B.1, BS")
ax.set_xlabel("Shore A hardness")
ax.set_ylabel("E [MPa]")
ax.legend()
fig.tight_layout()
