"""
Aerodynamic coefficients from the geometry
==========================================

A 3U CubeSat with rear panels, described by a vehicle file: its free-molecular pitching
moment, drag and lift over the whole circle of angles of attack, with the trims marked, and
its panels coloured by the pressure coefficient at 20 deg.
"""
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import dipte
from dipte import aero, plots

data = Path(dipte.__file__).resolve().parents[2] / "data"
vehicle = aero.load_vehicle(data / "vehicle_3u_rear_panels.toml")
database = aero.aero_database(vehicle, np.arange(-180.0, 181.0, 5.0))
print(f"C_ma at alpha = 0: {database.cma:.4f} per rad")
fig, axes = plt.subplots(2, 1, figsize=(8, 7), sharex=True, layout="constrained")
plots.plot_aero_curve(database, ax=axes)
plt.show()

# %%
# The pressure on each panel at 20 deg (shadowed panels grey).
fig, ax = plt.subplots(subplot_kw=dict(projection="3d"))
plots.plot_panel_pressure(aero.make_panel_aero(vehicle), 20.0, ax=ax)
plt.show()
