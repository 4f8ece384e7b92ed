"""
Tutorial: from an orbit to a stability chart
============================================

The steps of a first study with dipte, each building on the one before: the orbit and the
atmosphere it flies through, the model's verdict at the design point, the margins to the
nearest stability boundaries, a chart around the design point, and the pitch motion itself.
Everything is in SI units unless a name says otherwise (``apogee_km``, ``alpha0_deg``); the
equations are in the model page of these docs.
"""

# %%
# The orbit and the atmosphere
# ----------------------------
# An orbit of 700 km apogee and 200 km perigee altitude, and the embedded NRLMSISE-00 density
# profile for mean solar activity (F10.7 = 150). Time t = 0 is at apogee.
import matplotlib.pyplot as plt

import dipte
from dipte import plots

orbit = dipte.Orbit.from_altitudes_km(700, 200)
profile = dipte.orbit.DensityProfile.embedded("mean")
print(f"eccentricity {orbit.eccentricity:.6f}, period {orbit.period:.2f} s")
print(f"density at 200 km {profile.density(200e3):.4g} kg/m^3, at 700 km {profile.density(700e3):.4g} kg/m^3")

profiles = {name: dipte.orbit.DensityProfile.embedded(name) for name in ("low", "mean", "high")}
fig, ax = plt.subplots(layout="constrained")
plots.plot_density_profiles(profiles, orbit=orbit, ax=ax)
plt.show()

# %%
# The verdict at the design point
# -------------------------------
# ``ModelSpec()`` is the DiPTE default vehicle (J = 0.042 kg m^2, C_ma = -1.635, damping
# sum w = -10) with the gravity-gradient torque and the atmosphere turning with the Earth.
# Hill's equation over one orbit gives phi = tr(Phi)/2: the pitch motion is stable when
# ``|phi| < 1``. Without the forcing (``forcing="none"``) the model is the homogeneous equation
# whose stability the Floquet analysis decides.
spec = dipte.ModelSpec(forcing="none")
model = dipte.model.make_pitch_model(spec)
r = dipte.analyze_point(model)
print(f"{r.hill.classification}: phi = {r.phi:.6g}, "
      f"rotation number {r.rotation_number:g} half-turns per orbit")

# %%
# The margins
# -----------
# How far is the nearest boundary? ``stability_margin`` searches any registry parameter
# (here C_ma, within +-1 of the design value) for the values where ``|phi| = 1``.
print(dipte.stability_margin(model, "cma", 1.0))

# %%
# A stability chart
# -----------------
# The same verdict over a grid of C_ma and sigma = (I_zz - I_xx)/J, the inertia ratio that
# sets the gravity-gradient torque: colour is the relative amplitude change per orbit (blue
# damped, red growing), the black line Hill's boundary ``|phi| = 1``, the star the design point.
# The default vehicle (sigma = 0.84, a long body flown along track) sits in a region the
# gravity gradient destabilises; stiffer or flatter vehicles find stable bands.
chart = dipte.stability_chart([dipte.axis("cma", -4, -0.5, 71), dipte.axis("sigma", -1, 1, 41)], model=spec)
print(f"{chart.cells} cells, Hill-stable fraction {chart.fraction('stable'):.3f}")
fig, ax = plt.subplots(figsize=(11, 6), layout="constrained")
plots.plot_chart(chart, design_point=(-1.635, spec.vehicle.sigma), ax=ax)
plt.show()

# %%
# The pitch motion
# ----------------
# The linear pitch history with the physical forcing, from 2 deg at apogee, for 3 orbits. At
# the default point the motion is unstable, so the linear response soon leaves the linear
# model's range (about 10 deg): the figure switches to a symlog axis and says so. The
# nonlinear equation (next examples in the gallery) tells what the vehicle does then.
run = dipte.run_pitch(dipte.model.make_pitch_model(dipte.ModelSpec()), alpha0_deg=2.0, orbits=3)
print(f"after 3 orbits: alpha = {run.alpha_deg[-1]:.4g} deg")
fig, axes = plt.subplots(2, 2, figsize=(12, 6.5), sharex="col", layout="constrained")
plots.plot_pitch_history([run], last_orbits=1, ax=axes)
plt.show()
