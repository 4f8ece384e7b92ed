"""
Three axes: roll, pitch and yaw
===============================

The nonlinear three-axis attitude with the same torques as the pitch model, started with a
milliradian of roll and yaw. The default vehicle is symmetric about its long axis, so roll
has no restoring torque: the linear roll-yaw verdict is neutral (a repeated multiplier +1),
and roll drifts slowly while pitch behaves as the pitch model predicts.
"""
import matplotlib.pyplot as plt

import dipte
from dipte import plots
from dipte.floquet import format_roll_yaw, roll_yaw_point

spec = dipte.ModelSpec()
print(format_roll_yaw(roll_yaw_point(spec)).strip())
model = dipte.model.make_pitch_model(spec)
run = dipte.attitude.simulate_attitude(model, 3, roll0=1e-3, yaw0=1e-3, label="default vehicle")
fig, axes = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True, layout="constrained")
plots.plot_attitude_history(run, ax=axes)
plt.show()

# %%
# The linear roll-yaw class over the inertias I_xx and I_zz, drawn in the plane of the inertia
# ratios k_R and k_Y (about alpha = 0 here, a labelled comparison; the report charts it about the
# forced periodic motion), with the design point: I_zz = I_yy puts it on the k_R = 0 line, the
# knife edge between stable and unstable.
J, ixx, izz = spec.vehicle.inertia, spec.vehicle.inertia_xx, spec.vehicle.inertia_zz
grid = dipte.floquet.roll_yaw_chart([dipte.axis("inertia_xx", 0.8 * ixx, 1.5 * ixx, 8),
                                     dipte.axis("inertia_zz", 0.95 * izz, 1.05 * izz, 8)], spec, reference="alpha_zero")
fig, ax = plt.subplots(figsize=(8, 5.5), layout="constrained")
plots.plot_roll_yaw_chart(grid, inertia=J, design=((J - izz) / ixx, (J - ixx) / izz), ax=ax)
plt.show()
