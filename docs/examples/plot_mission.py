"""
Over the mission: decay to re-entry and the verdict at every orbit
==================================================================

A light vehicle on a 400 km x 200 km orbit decays in days: the orbit is averaged over each
revolution, drag lowers it, and the Floquet verdict is computed at every orbit from its own
elements. The timeline shows the altitudes coloured by the Hill class, phi, and the linear
amplification from deployment.
"""
import matplotlib.pyplot as plt

import dipte
from dipte import plots

m = dipte.mission(model=dipte.ModelSpec(apogee_km=400, perigee_km=200),
                  options=dipte.timeline.MissionOptions(mass_kg=0.2))
print(f"{m.orbits} orbits, re-entry after {m.day[-1]:.2f} days")
fig, axes = plt.subplots(3, 1, figsize=(10, 9), sharex=True, layout="constrained")
plots.plot_mission(m, ax=axes)
plt.show()
