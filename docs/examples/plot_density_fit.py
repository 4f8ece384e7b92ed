"""
Density over one orbit and its elliptic-basis fit
=================================================

The paper approximates the density the vehicle meets over one orbit by a series of Jacobi
elliptic functions. dipte fits it on a periodic basis (sncn, every function of period T/j) to
the logarithm of the density; the paper's choice (sn, its argument scaling) cannot represent
the even rho(t). The lower panel gives each fit's relative error at the held-out midpoints.
"""
import matplotlib.pyplot as plt

import dipte
from dipte import plots

orbit = dipte.Orbit.from_altitudes_km(700, 200)
profile = dipte.orbit.DensityProfile.embedded("mean")
fit = dipte.model.FitSource(orbit, profile)
print(f"held-out relative error of the default fit: {fit.density.held_out.max_rel:.2g}")
fig, axes = plt.subplots(2, 1, figsize=(8, 7), sharex=True, layout="constrained")
plots.plot_density_fit(orbit, profile, ax=axes)
plt.show()
