"""
Beyond small angles: the nonlinear pitch and the forced periodic motion
=======================================================================

The nonlinear pitch equation (here with the linear moment curve C_m = C_ma alpha, the
default of ``aero.moment_curve``) against the linear model from the same state; then the forced periodic motion (found by Newton shooting)
continued in C_ma, with its amplitude, its multipliers and the bifurcations where they cross
+1 or -1. The first model is the paper's (aerodynamics only, the atmosphere at rest) at
C_ma = -3, where it is Hill stable; the continuation follows the default vehicle's periodic
motion in still air (with the gravity gradient) from C_ma = -1.84 to -1.9, where it meets the
period doubling and the fold printed below.
"""
import matplotlib.pyplot as plt

import dipte
from dipte import plots

spec = dipte.ModelSpec(coefficients=dipte.model.AeroCoefficients(cmq=-10, cmadot=0, cma=-3.0),
                       gravity_gradient=False, co_rotating=False)
nonlinear = dipte.nonlinear.nonlinear_run(spec, alpha0_deg=2.0, orbits=10)
linear = dipte.run_pitch(dipte.model.make_pitch_model(spec), alpha0_deg=2.0, orbits=10)
print(nonlinear.describe())
fig, axes = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True, layout="constrained")
plots.plot_nonlinear_history(nonlinear, linear=linear, ax=axes)
plt.show()

# %%
# The periodic motion along C_ma; each bifurcation is marked where it is found.
branch = dipte.nonlinear.continue_periodic_motion(dipte.ModelSpec(co_rotating=False), "cma", -1.84, -1.9)
for b in branch.bifurcations:
    print(f"{b['kind']} at C_ma = {b['parameter']:.6f}")
fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, layout="constrained")
plots.plot_continuation(branch, ax=axes)
plt.show()
