"""
Aerodynamic moments and the linear pitch history
================================================

The model's moment derivatives over one orbit (strong at perigee, nearly absent at apogee),
then the linear pitch history and its phase plane with the physical forcing and without it,
for the paper's model (aerodynamics only, the atmosphere at rest) with C_ma = -3, where it is
Hill stable with phi well inside (-1, 1), so the forced motion stays within a few degrees. (At
the default C_ma = -1.635 that model is stable too, but phi = 0.98689 and rho = 7.948 lie so
close to the resonance with the once-per-orbit forcing that the linear response grows to
hundreds of degrees.)
"""
import matplotlib.pyplot as plt

import dipte
from dipte import plots

paper = dipte.ModelSpec(coefficients=dipte.model.AeroCoefficients(cmq=-10, cmadot=0, cma=-3.0),
                        gravity_gradient=False, co_rotating=False)
forced = dipte.model.make_pitch_model(paper)
free = dipte.model.make_pitch_model(paper.with_options(forcing="none"))
r = dipte.analyze_point(free)
print(f"{r.hill.classification}: phi = {r.phi:.4f}, rho = {r.rotation_number:.4f} half-turns per orbit")

fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True, layout="constrained")
plots.plot_moments([forced], ax=axes)
plt.show()

# %%
# Twenty orbits from 2 deg at apogee, with and without the forcing; the right-hand panels
# show the last three orbits.
runs = [dipte.run_pitch(forced, alpha0_deg=2.0, orbits=20, label="kepler forcing"),
        dipte.run_pitch(free, alpha0_deg=2.0, orbits=20, label="homogeneous")]
for run in runs:
    print(f"{run.label}: max |alpha| {abs(run.alpha_deg).max():.3f} deg")
fig, axes = plt.subplots(2, 2, figsize=(12, 6.5), sharex="col", layout="constrained")
plots.plot_pitch_history(runs, last_orbits=3, ax=axes)
plt.show()

# %%
# The same runs in the phase plane.
fig, ax = plt.subplots(figsize=(6.5, 6), layout="constrained")
plots.plot_phase_plane(runs, ax=ax)
plt.show()
