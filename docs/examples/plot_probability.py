"""
Probability of stability
========================

Uncertain inputs as distributions, the probability that the vehicle is Hill stable from
scrambled Sobol' samples, with its interval, how it converges with the number of samples,
and how it depends on each input. A small run of 1024 samples over C_ma and the inertia
ratio sigma, the other inputs at the defaults.
"""
import matplotlib.pyplot as plt

from dipte import plots, uq

inputs = [uq.distribution("cma", "uniform", low=-2.5, high=-1.0),
          uq.distribution("sigma", "uniform", low=0.0, high=1.0)]
result = uq.probability_of_stability(inputs, samples=1024, seed=1, indices=False)
p = result.probability["hill_stable"]
print(f"P(Hill stable) = {p['estimate']:.3f}, from {p['low']:.3f} to {p['high']:.3f} ({p['interval']})")
fig, axes = plt.subplots(2, 1, figsize=(7, 7), sharex=True, layout="constrained")
plots.plot_uq_convergence(result, ax=axes)
plt.show()

# %%
# The samples binned by each input's quantiles: each bin's share of stable samples.
fig, axes = plt.subplots(1, 2, figsize=(8.4, 3.4), layout="constrained")
plots.plot_uq_inputs(result, bins=8, ax=axes)
plt.show()
