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
