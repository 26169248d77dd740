"""
The deformed disk and its von Mises stress
==========================================

The state of the Baker Hughes disk at 4 % oversize: the cross-section drawn on its deformed
shape, coloured by the Cauchy von Mises stress, and (where PyVista can render off screen) the
same section revolved into a 3-D sector of the disk.
"""

import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np

from pigfem.core import Hencky, get_disk
from pigfem.fem.disk import DiskModel, TipLoad

disk = get_disk("bh-53")
model = DiskModel(disk, Hencky(12.25e6, 0.45), TipLoad(0.3), size=0.01)
curve = model.sweep([4.0], keep_states=True)
x = curve.states[-1]

mesh = model.mesh_result.mesh
u = model.vertex_displacement(x)
vm = model.von_mises(x)
nv = u.shape[1]
deformed = mesh.p[:, :nv] + u
tri = mtri.Triangulation(deformed[0], deformed[1], mesh.t[:3].T)

fig, ax = plt.subplots(figsize=(7, 4))
reference = mtri.Triangulation(mesh.p[0, :nv], mesh.p[1, :nv], mesh.t[:3].T)
ax.triplot(reference, lw=0.3, c="0.8", zorder=0)
pc = ax.tripcolor(tri, vm / 1e6, shading="gouraud", cmap="viridis", zorder=1)
ax.axvline(curve.points[0].pipe_radius, color="k", lw=1, label="pipe wall")
ax.set_aspect("equal")
ax.set_xlabel("r [m]")
ax.set_ylabel("z [m]")
ax.set_title("bh-53 at 4 % oversize (grey: undeformed)")
fig.colorbar(pc, ax=ax, label="von Mises [MPa]")
ax.legend(loc="lower left")
fig.tight_layout()

# %%
# A 3-D sector with PyVista, off screen. The section is revolved about the z axis; this part
# is skipped when PyVista is not installed or cannot render here.
try:
    import pyvista as pv

    from pigfem.report import can_render

    ok, why = can_render()
except ImportError:
    ok, why = False, "PyVista is not installed (pip install 'pigfem[render]')"

if ok:
    pv.OFF_SCREEN = True
    n_theta = 49
    theta = np.linspace(0.0, np.pi, n_theta)
    r, z = deformed
    points = np.column_stack(
        [
            np.outer(np.cos(theta), r).ravel(),
            np.outer(np.sin(theta), r).ravel(),
            np.tile(z, n_theta),
        ]
    )
    # the boundary edges of the section, swept around the axis into quads
    edges = {}
    for a, b in np.vstack([mesh.t[[0, 1]].T, mesh.t[[1, 2]].T, mesh.t[[2, 0]].T]):
        key = (min(a, b), max(a, b))
        edges[key] = edges.get(key, 0) + 1
    boundary = np.array([k for k, n in edges.items() if n == 1])
    faces = []
    for j in range(n_theta - 1):
        for a, b in boundary:
            faces.append([4, j * nv + a, j * nv + b, (j + 1) * nv + b, (j + 1) * nv + a])
    surface = pv.PolyData(points, np.array(faces).ravel())
    surface["von Mises [MPa]"] = np.tile(vm / 1e6, n_theta)
    pl = pv.Plotter(off_screen=True, window_size=(900, 600))
    pl.add_mesh(surface, scalars="von Mises [MPa]", cmap="viridis", smooth_shading=True)
    pl.view_isometric()
    image = pl.screenshot(return_img=True)
    pl.close()
    fig2, ax2 = plt.subplots(figsize=(7, 4.7))
    ax2.imshow(image)
    ax2.set_axis_off()
    ax2.set_title("half of the deformed disk (PyVista, off screen)")
else:
    print(f"3-D view skipped: {why}")
