"""
Stability charts and sensitivity curves
=======================================

Any two registry parameters make a chart's axes (the parameter reference lists them). Here
C_ma against the apogee altitude: the instability bands move as the orbit changes, and bands
narrower than a cell are marked where the rotation number shows them. Below, phi along C_ma
and along J through the design point.
"""
import matplotlib.pyplot as plt
import numpy as np

import dipte
from dipte import plots

spec = dipte.ModelSpec(forcing="none")
chart = dipte.stability_chart([dipte.axis("cma", -4, -0.5, 81), dipte.axis("apogee_km", 400, 900, 51)],
                              model=spec)
print(f"stable: {chart.fraction('stable'):.3f} of {chart.cells} cells")
fig, ax = plt.subplots(figsize=(11, 6), layout="constrained")
plots.plot_chart(chart, design_point=(-1.635, 700), ax=ax)
plt.show()

# %%
# Sensitivity: phi against one parameter at a time, the others at their defaults.
curves = []
for name, label, values, design in (("cma", "C_ma [-]", np.linspace(-3, -1, 201), -1.635),
                                    ("inertia", "J [kg m^2]", np.linspace(0.03, 0.06, 151), 0.042)):
    cells = dipte.stability_chart([dipte.axis(name, values[0], values[-1], len(values))], model=spec)
    curves.append((label, values, cells.phi, design))
fig, axes = plt.subplots(1, len(curves), figsize=(10, 4), layout="constrained")
plots.plot_sensitivity(curves, ax=axes)
plt.show()
