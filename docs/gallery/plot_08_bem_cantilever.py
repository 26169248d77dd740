"""
BEM cantilever convergence
==========================

The boundary element code (thesis Ch. 6) on its verification problem, Table 6.1: a plane-strain
cantilever 5 m long and 1 m high, E = 1000 MPa, nu = 0.5, loaded at the free end. With the
exact (Timoshenko-Goodier) solution as boundary data the tip deflection converges to the
exact one at about second order; the observed order is fitted over the refinements by
:func:`pigfem.verify.observed_order`.
"""

import matplotlib.pyplot as plt
import numpy as np

from pigfem.bem import solve_cantilever
from pigfem.verify import observed_order

nodes = [60, 120, 240, 480]
results = [solve_cantilever(n, bcs="exact") for n in nodes]
h = 1.0 / np.array([r.nodes for r in results])  # element size ~ 1 / nodes
error = np.array([r.rel_error for r in results])
order = observed_order(h, error)

fig, ax = plt.subplots(figsize=(6, 4))
ax.loglog([r.nodes for r in results], error, "o-", label=f"BEM, order {order:.2f}")
ax.loglog(nodes, error[0] * (nodes[0] / np.array(nodes)) ** 2, "k--", label="slope 2")
ax.set_xlabel("boundary nodes")
ax.set_ylabel("relative error of the tip deflection")
ax.set_title("Cantilever, thesis Table 6.1, exact boundary data")
ax.legend()
fig.tight_layout()

# %%
# With the thesis's own boundary conditions (one supporting node) and the Bernoulli reference,
# the error does not fall with refinement: Bernoulli leaves out the shear deflection, about
# 6 % at L/h = 5.
thesis = solve_cantilever(240, bcs="thesis")
print(f"thesis conditions, 240 nodes: {thesis.rel_error:.1%} from Bernoulli")
