"""Probability of stability under uncertain inputs (docs/uq.md).

Inputs: distributions of model parameters (any registry parameter, or ``f107``, solar
activity between the embedded NRLMSISE-00 profiles), checked by the engine against each
parameter's valid range. Sampling: scrambled Sobol quasi-Monte Carlo (``method="sobol"``,
independent scramblings give the interval) or plain Monte Carlo (``method="mc"``, the
reference; Wilson score interval). Every sample goes through the engine's point evaluation
(``_core.evaluate_points_dipte``: one call, OpenMP, GIL released) and is kept with its result.

Outputs: P(Hill stable) (|phi| < 1, class stable) and P(asymptotically stable)
(max |lambda_D| < 1) with confidence intervals, a convergence record (the interval against
the number of samples), first-order (Saltelli 2010) and total (Jansen 1999) Sobol indices
of both indicators, Spearman rank correlations, and the samples nearest each boundary.

Needs scipy (the optional extra ``dipte[uq]``).
"""
from __future__ import annotations

import io
import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from ._core import (
    Distribution, InputError, ModelSpec, SweepOptions, UqOptions, chart_bytes, check_distributions, check_interrupt,
    check_support, choices, mathieu_fast_options, model_from_config, roll_yaw_points, sweep_options,
    uncertain_parameter,
)
from ._export import Variable, dataframe, dataset, html_table, number
from ._files import NpzReader, atomic_write_bytes, finite_or_none
from .chart import (FIELD_FLAGS, FIELD_UNITS, FIELDS, _Progress, evaluate_points, known_names, missing_fields,
                    read_fields)
from .distributed import points_engine
from .nonlinear import _to_moment_curve, curve_for

#: What the probabilities are of, as stored in results and files.
OUTCOMES = ("hill_stable", "asymptotically_stable")
#: The roll-yaw outcomes of a run with roll_yaw=True (docs/uq.md, "Roll and yaw"), over the
#: probability samples A: roll_yaw_stable (class stable or asymptotically_stable),
#: roll_yaw_not_unstable (no multiplier outside the unit circle: also neutral and boundary) and
#: all_axes_stable (hill_stable and roll_yaw_stable).
ROLL_YAW_OUTCOMES = ("roll_yaw_stable", "roll_yaw_not_unstable", "all_axes_stable")
#: The roll-yaw classes in the order of their codes (-1: no periodic reference).
ROLL_YAW_CLASS_NAMES = tuple(name for name, _ in choices()["roll_yaw_class"])
#: Per-point engine arrays kept for every sample.
#: Fewest base samples for Sobol indices (below: rank correlations only). With fewer than
#: 256 the index estimates of an indicator scatter by more than about +-0.1.
MIN_INDEX_SAMPLES = 256
#: Fewest samples of each value (0 and 1) of an indicator among A and B for its Sobol
#: indices: below, V = P (1 - P) rests on a handful of samples and the ratio estimators
#: scatter without bound (an index of 4 was seen with one stable sample in 512).
MIN_OUTCOME_COUNT = 10
#: Scrambled Sobol points are multiples of 2^-bits; the midpoint of each cell is used
#: (u + 2^-(bits+1)), so that no unit coordinate is 0 or 1 (inverse CDFs are finite).
SOBOL_BITS = 30


def _scipy():
    """scipy.stats, scipy.special, or an ImportError naming the extra that installs them."""
    try:
        import scipy.special
        import scipy.stats
        from scipy.stats import qmc  # noqa: F401 (scipy >= 1.7; the extra asks for 1.10)
    except ImportError as exc:
        raise ImportError("dipte.uq needs scipy >= 1.10: install the optional extra with "
                          "pip install 'dipte[uq]'") from exc
    return scipy


def distribution(name: str, distribution: str, family: str = "dipte", **fields) -> Distribution:
    """One uncertain input, checked.

    Parameters
    ----------
    name : str
        The parameter (dipte.model.parameters(); f107, solar activity [sfu]; a or q for the Mathieu
        family).
    distribution : str
        uniform (low, high), normal (mean, std), lognormal (median, log_std: standard deviation
        of ln x) or truncated_normal (mean, std, low, high).
    family : str
        "dipte" or "mathieu".
    **fields
        The distribution's fields, in the parameter's unit (log_std [-]).

    Returns
    -------
    Distribution
        The input, for probability_of_stability.

    Raises
    ------
    InputError
        Where the name, the distribution or its fields are not valid.

    Examples
    --------
    >>> from dipte import uq
    >>> cma = uq.distribution("cma", "normal", mean=-1.635, std=0.2)
    >>> sigma = uq.distribution("sigma", "uniform", low=-0.3, high=0.3)
    """
    return Distribution(name, distribution, family=family, **fields)


def _as_distributions(inputs, family: str) -> list:
    """Distribution objects from Distribution objects, or from dicts / a mapping
    name -> dict of fields (the configuration's shape)."""
    if isinstance(inputs, Mapping):
        inputs = [dict(name=k, **v) for k, v in inputs.items()]
    out = []
    for d in inputs:
        if isinstance(d, Distribution):
            out.append(d)
        elif isinstance(d, Mapping):
            d = dict(d)
            out.append(distribution(d.pop("name"), d.pop("distribution"), family=family, **d))
        else:
            raise InputError(f"uq: an uncertain input must be a dipte.uq.distribution(...) or a dict, "
                             f"got a {type(d).__name__}")
    check_distributions(out, "uq", family)
    return out


#: Samples between two interruption checks of the sampling (about 10 ms of an inverse CDF,
#: 50 ms of the slowest, the truncated normal's): the interpreter runs a signal's handler
#: between two chunks, not inside one numpy call.
SAMPLING_CHUNK = 1 << 16


def _chunks(n: int):
    """Slices of range(n) of SAMPLING_CHUNK each, with the engine's interruption check
    (dipte._core.check_interrupt) before each."""
    for start in range(0, n, SAMPLING_CHUNK):
        check_interrupt("uq sampling")
        yield slice(start, min(start + SAMPLING_CHUNK, n))


def _waiting(what: str, fn, *args):
    """fn(*args) on a helper thread while this one waits in steps of 20 ms: one numpy sort of
    millions of samples (a rank correlation, the nearest samples) runs for longer than a signal
    may wait, and the interpreter runs a signal's handler only between two calls, which a
    timed wait is. The engine's interruption check comes before and after (two per call,
    whatever the time taken: the test hook counts them). The helper is a daemon: an
    interrupted run exits without waiting for it."""
    import threading
    box = {}

    def work():
        try:
            box["value"] = fn(*args)
        except BaseException as exc:  # noqa: BLE001 (re-raised on the calling thread)
            box["error"] = exc

    check_interrupt(what)
    thread = threading.Thread(target=work, name=f"dipte {what}", daemon=True)
    thread.start()
    while thread.is_alive():
        thread.join(0.02)
    check_interrupt(what)
    if "error" in box:
        raise box["error"]
    return box["value"]


def transform(d: Distribution, u: np.ndarray) -> np.ndarray:
    """Values of distribution d at unit values u in (0, 1) (the inverse CDF), in chunks.

    Parameters
    ----------
    d : Distribution
        The distribution.
    u : numpy.ndarray
        Unit values in (0, 1) [-].

    Returns
    -------
    numpy.ndarray
        The values [the parameter's unit], the shape of u.
    """
    u = np.asarray(u, dtype=float)
    if u.ndim != 1 or u.size <= SAMPLING_CHUNK:
        return _transform(d, u)
    out = np.empty_like(u)
    for part in _chunks(u.size):
        out[part] = _transform(d, u[part])
    return out


def _transform(d: Distribution, u: np.ndarray) -> np.ndarray:
    sp = _scipy()
    if d.distribution == "uniform":
        return d.low + u * (d.high - d.low)
    if d.distribution == "normal":
        return d.mean + d.std * sp.special.ndtri(u)
    if d.distribution == "lognormal":
        return d.median * np.exp(d.log_std * sp.special.ndtri(u))
    a, b = (d.low - d.mean) / d.std, (d.high - d.mean) / d.std
    x = sp.stats.truncnorm.ppf(u, a, b, loc=d.mean, scale=d.std)
    # The ppf can round a hair outside [low, high] at the ends: the support is exact.
    return np.minimum(np.maximum(x, d.low), d.high)


def distribution_fields(d: Distribution) -> dict:
    """The fields of d its kind uses (name, distribution and e.g. low and high).

    Parameters
    ----------
    d : Distribution
        The distribution.

    Returns
    -------
    dict
        Field name -> value.
    """
    out = {"name": d.name, "distribution": d.distribution}
    for k in ("low", "high", "mean", "std", "median", "log_std"):
        v = getattr(d, k)
        if not math.isnan(v):
            out[k] = v
    return out


# --- sampling ------------------------------------------------------------------------------

def unit_samples(dim: int, options: UqOptions) -> tuple[np.ndarray, np.ndarray]:
    """options.samples points in (0, 1)^dim and the replica of each.

    Sobol: options.scramblings independent scramblings (seeds spawned from options.seed), each
    2^m points, replica-major; Monte Carlo: one stream from options.seed, cut into
    options.scramblings consecutive batches (the replicas of the index intervals).

    Parameters
    ----------
    dim : int
        Number of inputs [-].
    options : UqOptions
        method, samples, scramblings, seed.

    Returns
    -------
    tuple of numpy.ndarray
        (points of shape (samples, dim), the replica of each point).
    """
    sp = _scipy()
    n, r = int(options.samples), int(options.scramblings)
    if options.method == "sobol":
        per = n // r
        m = per.bit_length() - 1
        blocks = []
        out = np.empty((r * 2 ** m, dim))
        for k, child in enumerate(np.random.SeedSequence(options.seed).spawn(r)):
            sobol = sp.stats.qmc.Sobol(dim, scramble=True, bits=SOBOL_BITS, seed=np.random.default_rng(child))
            # random_base2(m) is random(2^m): drawn in chunks of a power of 2, the same points.
            for part in _chunks(2 ** m):
                out[k * 2 ** m + part.start:k * 2 ** m + part.stop] = sobol.random(part.stop - part.start)
        out += 2.0 ** -(SOBOL_BITS + 1)
        return out, np.repeat(np.arange(r), per)
    rng = np.random.default_rng(options.seed)
    # The centres of a 2^-52 grid: strictly inside (0, 1), exactly (adding 2^-54 to rng.random()
    # is a rounding tie above 0.5 and can reach 1.0, where an inverse CDF is infinite). Drawn
    # by rows in chunks: the same stream as one (n, dim) draw.
    u = np.empty((n, dim))
    for part in _chunks(n):
        u[part] = (rng.integers(0, 2 ** 52, size=(part.stop - part.start, dim)) + 0.5) * 2.0 ** -52
    return u, (np.arange(n) * r) // n


# --- estimators ----------------------------------------------------------------------------

def wilson_interval(successes: int, n: int, confidence: float) -> tuple[float, float]:
    """Wilson's score interval for a binomial proportion.

    Inside [0, 1], close to nominal coverage even near 0 and 1 and for small n (unlike the
    normal approximation).

    Parameters
    ----------
    successes : int
        Successes [-].
    n : int
        Trials [-].
    confidence : float
        The intervals' confidence level [-] (e.g. 0.95).

    Returns
    -------
    tuple of float
        (low, high) [-].
    """
    z = _scipy().stats.norm.ppf(0.5 + confidence / 2)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def replica_interval(estimate: float, replicas: np.ndarray, confidence: float) -> tuple[float, float]:
    """estimate +- t_(R-1) s / sqrt(R), s the spread of R independent replica estimates.

    Parameters
    ----------
    estimate : float
        The pooled estimate.
    replicas : numpy.ndarray
        The R replicas' estimates.
    confidence : float
        The intervals' confidence level [-] (e.g. 0.95).

    Returns
    -------
    tuple of float
        (low, high).
    """
    reps = np.asarray(replicas, dtype=float)
    t = _scipy().stats.t.ppf(0.5 + confidence / 2, len(reps) - 1)
    half = t * reps.std(ddof=1) / math.sqrt(len(reps))
    return estimate - half, estimate + half


def probability(indicator: np.ndarray, replica: np.ndarray, method: str, confidence: float) -> dict:
    """P(indicator) and its interval.

    Sobol: the mean over all points and the t interval of the replicas' means (clipped to
    [0, 1]); when every replica gives the same mean (no spread to measure) the Wilson interval
    of all points stands in, and says so. Monte Carlo: the Wilson interval.

    Parameters
    ----------
    indicator : numpy.ndarray
        True or false per point.
    replica : numpy.ndarray
        The replica of each point.
    method : str
        "sobol" or "mc".
    confidence : float
        The intervals' confidence level [-] (e.g. 0.95).

    Returns
    -------
    dict
        estimate, low, high [-], samples and the interval's kind.
    """
    y = np.asarray(indicator, dtype=bool)
    n, k = y.size, int(y.sum())
    p = k / n
    if method == "sobol":
        # Each replica's mean: exact integer counts over the replica's size (one pass, no sort).
        index = np.asarray(replica, dtype=np.intp)
        counts = np.bincount(index)
        means = np.bincount(index, weights=y)[counts > 0] / counts[counts > 0]
        if np.ptp(means) > 0:
            lo, hi = replica_interval(p, means, confidence)
            return {"estimate": p, "low": max(0.0, lo), "high": min(1.0, hi), "samples": n,
                    "interval": f"t over {len(means)} independent scramblings"}
        lo, hi = wilson_interval(k, n, confidence)
        return {"estimate": p, "low": lo, "high": hi, "samples": n,
                "interval": f"Wilson score (all {len(means)} scramblings gave {p:g})"}
    lo, hi = wilson_interval(k, n, confidence)
    return {"estimate": p, "low": lo, "high": hi, "samples": n, "interval": "Wilson score"}


def convergence_levels(samples: int, scramblings: int, method: str) -> list:
    """Sample counts of the convergence record.

    Sobol: scramblings x 2^k (each scrambling's first 2^k points, a balanced net), k from 2;
    Monte Carlo: the same counts up to the total, and the total.

    Parameters
    ----------
    samples : int
        The run's samples [-].
    scramblings : int
        Its scramblings (replicas) [-].
    method : str
        "sobol" or "mc".

    Returns
    -------
    list of int
        The counts [-].
    """
    per = samples // scramblings
    levels = [scramblings * 2 ** k for k in range(2, max(per, 4).bit_length()) if 2 ** k <= per]
    if method != "sobol":
        levels = [n for n in levels if n < samples] + [samples]
    return levels or [samples]


def convergence(indicators: Mapping, replica: np.ndarray, method: str, confidence: float,
                scramblings: int) -> list:
    """The interval against the number of samples: one row per level (convergence_levels).

    Parameters
    ----------
    indicators : mapping
        Outcome name -> indicator per point.
    replica : numpy.ndarray
        The replica of each point.
    method : str
        "sobol" or "mc".
    confidence : float
        The intervals' confidence level [-] (e.g. 0.95).
    scramblings : int
        The run's scramblings [-].

    Returns
    -------
    list of dict
        samples, and per outcome [estimate, low, high].
    """
    n = len(replica)
    rows = []
    members = []
    if method == "sobol":
        for i in range(scramblings):
            check_interrupt("uq estimates")
            members.append(np.flatnonzero(replica == i))
    for level in convergence_levels(n, scramblings, method):
        check_interrupt("uq estimates")
        if method == "sobol":
            per = level // scramblings
            take = np.concatenate([m[:per] for m in members])
        else:
            take = np.arange(level)
        row = {"samples": int(level)}
        for name, y in indicators.items():
            p = probability(np.asarray(y)[take], replica[take], method, confidence)
            row[name] = [p["estimate"], p["low"], p["high"]]
        rows.append(row)
    return rows


def sobol_indices(f_a: np.ndarray, f_b: np.ndarray, f_ab: np.ndarray, replica: np.ndarray,
                  confidence: float) -> list[dict]:
    """First-order and total Sobol indices of an output.

    With base samples f(A), f(B) and f(AB_i) (A with column i from B):
        V = Var over A and B together,
        S_i = mean(f(B) (f(AB_i) - f(A))) / V              (Saltelli et al. 2010),
        ST_i = mean((f(A) - f(AB_i))^2) / (2 V)            (Jansen 1999).

    Intervals: the pooled estimate +- t s / sqrt(R) from the same estimators on each of the R
    replicas. NaN when V = 0 (a constant output has no indices).

    Parameters
    ----------
    f_a, f_b : numpy.ndarray
        f(A) and f(B), shape (N,).
    f_ab : numpy.ndarray
        f(AB_i), shape (d, N).
    replica : numpy.ndarray
        The replica of each base sample.
    confidence : float
        The intervals' confidence level [-] (e.g. 0.95).

    Returns
    -------
    list of dict
        Per input: first and total, each [estimate, low, high] [-].
    """
    f_a, f_b, f_ab = (np.asarray(x, dtype=float) for x in (f_a, f_b, f_ab))

    def estimate(a, b, ab):
        v = np.concatenate([a, b]).var()
        if v == 0:
            return np.full(len(ab), np.nan), np.full(len(ab), np.nan)
        first = (b * (ab - a)).mean(axis=1) / v
        total = 0.5 * ((a - ab) ** 2).mean(axis=1) / v
        return first, total

    first, total = estimate(f_a, f_b, f_ab)
    reps = []
    for r in np.unique(replica):
        check_interrupt("uq estimates")
        reps.append(estimate(f_a[replica == r], f_b[replica == r], f_ab[:, replica == r]))
    out = []
    for i in range(len(f_ab)):
        row = {}
        for key, value, k in (("first", first[i], 0), ("total", total[i], 1)):
            per = np.array([rep[k][i] for rep in reps])
            if np.isnan(value) or np.isnan(per).any():
                row[key] = [float(value), math.nan, math.nan]
            else:
                lo, hi = replica_interval(value, per, confidence)
                row[key] = [float(value), float(lo), float(hi)]
        out.append(row)
    return out


def rank_correlations(values: np.ndarray, outputs: Mapping) -> list[dict]:
    """Spearman's rank correlation of each input column with each output.

    NaN for a constant column or output.

    Parameters
    ----------
    values : numpy.ndarray
        The inputs, one column each.
    outputs : mapping
        Output name -> values per point.

    Returns
    -------
    list of dict
        Per input: output name -> correlation [-].
    """
    sp = _scipy()
    out = []
    for j in range(values.shape[1]):
        row = {}
        for name, y in outputs.items():
            x = values[:, j]
            if np.ptp(x) == 0 or np.ptp(y) == 0:
                row[name] = math.nan
            else:
                row[name] = float(_waiting("uq estimates", sp.stats.spearmanr, x, y).statistic)
        out.append(row)
    return out


# --- the run -------------------------------------------------------------------------------

@dataclass
class UqResult:
    """A probability run: the inputs, every evaluated point with its result, and the estimates.

    Parameters
    ----------
    names : list of str
        The uncertain inputs.
    values : numpy.ndarray
        (M, d) every evaluated point (block 0: the probability samples A; with indices also
        block 1: B and block 2 + i: AB_i) [the parameters' units].
    unit : numpy.ndarray
        Its unit values (0, 1).
    block : numpy.ndarray
        The block of each point.
    replica : numpy.ndarray
        The replica of each point.
    results : dict
        Engine results per point (FIELDS: phi, rotation_number [half-turns per period], ...).
    summary : dict
        The estimates, the JSON document.
    roll_yaw : dict
        With roll_yaw=True: per probability sample 'classes' (codes of ROLL_YAW_CLASS_NAMES, -1:
        no periodic reference) and 'spectral_radius' [-] per orbit; empty otherwise.
    """

    names: list
    #: (M, d) every evaluated point (block 0: the probability samples A; with indices also
    #: block 1: B and block 2 + i: AB_i), its unit values and replica.
    values: np.ndarray
    unit: np.ndarray
    block: np.ndarray
    replica: np.ndarray
    #: Engine results per point (FIELDS: phi, rotation_number [half-turns per period], ...).
    results: dict
    summary: dict = field(default_factory=dict)
    #: With roll_yaw=True: per probability sample (block 0) 'classes' (codes of
    #: ROLL_YAW_CLASS_NAMES, -1: no periodic reference) and 'spectral_radius' [-] per orbit.
    roll_yaw: dict = field(default_factory=dict)

    @property
    def samples(self) -> np.ndarray:
        """The probability samples (block 0), (N, d), each column in its input's unit [the parameter's unit]."""
        return self.values[self.block == 0]

    def outcome(self, name: str, block: int = 0) -> np.ndarray:
        """The indicator hill_stable or asymptotically_stable of every point of a block.

        Parameters
        ----------
        name : str
            hill_stable or asymptotically_stable.
        block : int
            The block (0: the base samples A).

        Returns
        -------
        numpy.ndarray
            bool per point.

        Raises
        ------
        InputError
            For another name.
        """
        if name in ROLL_YAW_OUTCOMES:
            return self._roll_yaw_outcome(name, block)
        take = self.block == block
        if name == "hill_stable":
            return self.results["hill_class"][take] == 0
        if name == "asymptotically_stable":
            return self.results["damped_spectral_radius"][take] < 1
        raise InputError(f"outcome must be one of {OUTCOMES + ROLL_YAW_OUTCOMES}, got {name!r}")

    def _roll_yaw_outcome(self, name: str, block: int) -> np.ndarray:
        """A roll-yaw indicator over the probability samples (the run's roll_yaw=True)."""
        if not self.roll_yaw:
            raise InputError(f"outcome {name!r} needs a run with roll_yaw=True (dipte uq --roll-yaw)")
        if block != 0:
            raise InputError(f"outcome {name!r} exists for the probability samples (block 0) only, got block {block}")
        code = {n: i for i, n in enumerate(ROLL_YAW_CLASS_NAMES)}
        c = np.asarray(self.roll_yaw["classes"])
        stable = (c == code["stable"]) | (c == code["asymptotically_stable"])
        if name == "roll_yaw_stable":
            return stable
        if name == "roll_yaw_not_unstable":
            return (c >= 0) & (c != code["unstable"])
        return stable & self.outcome("hill_stable", 0)

    @property
    def probability(self) -> dict:
        """Each outcome's probability [-]: {outcome: {estimate, low, high, interval, samples}}."""
        return self.summary["probability"]

    # --- display and exports (docs/usage.md, "Exporting to xarray and pandas") --------------

    def _estimates(self) -> list:
        """'P(hill stable) = 0.4512 [0.4301, 0.4725]' for each outcome the summary holds."""
        return [f"P({k.replace('_', ' ')}) = {p['estimate']:.4f} [{p['low']:.4f}, {p['high']:.4f}]"
                for k, p in self.summary.get("probability", {}).items()]

    def __repr__(self) -> str:
        s = self.summary
        how = f" ({s['method']})" if "method" in s else ""
        return (f"UqResult({len(self.names)} inputs {', '.join(self.names)}; {int(np.sum(self.block == 0))} "
                f"samples{how}, {len(self.values)} evaluations" + "".join(f"; {e}" for e in self._estimates()) + ")")

    def _repr_html_(self) -> str:
        s = self.summary
        rows = [("inputs", ", ".join(self.names)), ("samples", number(int(np.sum(self.block == 0)))),
                ("evaluations", number(len(self.values)))]
        rows += [(k, number(s[k])) for k in ("method", "confidence", "seed", "seconds") if k in s]
        rows += [(e.split(" = ")[0], e.split(" = ")[1]) for e in self._estimates()]
        return html_table("UqResult", rows)

    def _units(self) -> dict:
        """Each input's unit (the registry's; f107 [sfu])."""
        family = self.summary.get("family", "mathieu" if set(self.names) <= {"a", "q"} else "dipte")
        return {n: uncertain_parameter(n, family).unit for n in self.names}

    def _variables(self) -> tuple:
        units = self._units()
        point = ("point",)
        coords = [Variable("point", point, np.arange(len(self.values)), "-", "the point's index"),
                  Variable("block", point, self.block, "-", "0: the probability samples A; with indices 1: B, "
                                                            "2 + i: AB_i"),
                  Variable("replica", point, self.replica, "-", "the scrambling (Sobol) or replica of the point")]
        variables = [Variable(n, point, self.values[:, j], units[n], f"the uncertain input {n}", {"parameter": n})
                     for j, n in enumerate(self.names)]
        variables.append(Variable("unit_sample", point, self.unit, "-", "the point in the unit cube",
                                  components=tuple(self.names), component_dim="input"))
        variables += [Variable(k, point, self.results[k], FIELD_UNITS[k][0], FIELD_UNITS[k][1], FIELD_FLAGS.get(k))
                      for k in FIELDS]
        variables += [Variable("hill_stable", point, self.results["hill_class"] == 0, "-", "|phi| < 1, class stable"),
                      Variable("asymptotically_stable", point, self.results["damped_spectral_radius"] < 1, "-",
                               "max |lambda_D| < 1")]
        return coords, variables

    def _scalars(self) -> dict:
        """The summary's scalars and each probability with its interval: the exports' attrs."""
        out = {k: v for k, v in self.summary.items() if not isinstance(v, (list, tuple, dict))}
        out["inputs"] = self.summary.get("inputs", [])
        for k, p in self.summary.get("probability", {}).items():
            out.update({f"probability_{k}": p["estimate"], f"probability_{k}_low": p["low"],
                        f"probability_{k}_high": p["high"]})
        return out

    def to_xarray(self):
        """The run as an xarray Dataset.

        Needs xarray (pip install 'dipte[xarray]').

        Returns
        -------
        xarray.Dataset
            Dimension `point` (every evaluated point; `block` and `replica` beside it), one
            variable per input (named with its unit, e.g. `inertia_kg_m2`, `f107_sfu`),
            `unit_sample` over (point, input), the engine's fields (FIELDS, units as a chart's) and
            the indicators `hill_stable`, `asymptotically_stable`; the convergence record over
            dimension `level` (`convergence_samples`, and per outcome `convergence_<outcome>` over
            (level, bound: estimate, low, high)); attrs: the summary's scalars, each probability
            with its interval and the inputs' distributions (JSON text).
        """
        coords, variables = self._variables()
        ds = dataset(coords, variables, self._scalars())
        rows = self.summary.get("convergence") or []
        if rows:
            ds = ds.assign_coords(bound=("bound", ["estimate", "low", "high"]))
            ds["convergence_samples"] = (("level",), np.array([r["samples"] for r in rows]),
                                         {"units": "-", "long_name": "samples of the level"})
            for k in OUTCOMES:
                if k in rows[0]:
                    ds[f"convergence_{k}"] = (("level", "bound"), np.array([r[k] for r in rows], dtype=float),
                                              {"units": "-", "long_name": f"P({k.replace('_', ' ')}) and its "
                                                                          "interval at the level"})
        return ds

    def to_dataframe(self):
        """The run as a pandas DataFrame, one row per evaluated point (index `point`).

        Needs pandas (pip install 'dipte[xarray]').

        Returns
        -------
        pandas.DataFrame
            block, replica, the inputs (named with their units), unit_sample_<input>, the fields
            and the indicators; attrs as to_xarray's and "units".
        """
        (point, block, replica), variables = self._variables()
        return dataframe([point], variables, self._scalars(), columns=[block, replica])

    def save(self, npz=None, json_path=None) -> list:
        """Writes the .npz and/or the JSON summary, each atomically.

        Parameters
        ----------
        npz : str or os.PathLike, optional
            The .npz written: every point and result, and the summary as JSON text.
        json_path : str or os.PathLike, optional
            The JSON summary written.

        Returns
        -------
        list of pathlib.Path
            The paths written.
        """
        written = []
        text = json.dumps(finite_or_none(self.summary), indent=2, allow_nan=False)
        if npz is not None:
            buffer = io.BytesIO()
            np.savez(buffer, names=np.array(self.names), values=self.values, unit=self.unit, block=self.block,
                     replica=self.replica, summary_json=np.array(text),
                     **{k: self.results[k] for k in FIELDS},
                     **{f"roll_yaw_sample_{k}": np.asarray(v) for k, v in self.roll_yaw.items()})
            written.append(atomic_write_bytes(npz, buffer.getvalue()))
        if json_path is not None:
            written.append(atomic_write_bytes(json_path, (text + "\n").encode()))
        return written

    @classmethod
    def load_npz(cls, path) -> "UqResult":
        """A UqResult read back from the .npz that save(npz=...) wrote.

        Parameters
        ----------
        path : str or os.PathLike or file
            A path or a binary file object.

        Returns
        -------
        UqResult
            The run.

        Raises
        ------
        InputError
            For anything else, naming the file and the array.
        """
        with NpzReader(path, "probability run") as z:
            names = known_names(z, "names", z.array("names", "U", ndim=1))
            values = z.array("values", "f", shape=(z.array("block", "iu", ndim=1).shape[0], len(names)), itemsize=8)
            m = values.shape[0]
            unit = z.array("unit", "f", shape=values.shape, itemsize=8)
            block, replica = z.array("block", "iu", shape=(m,)), z.array("replica", "iu", shape=(m,))
            for key, a in (("values", values), ("unit", unit)):
                z.finite(key, a)
            for key, a in (("block", block), ("replica", replica)):
                if a.size and a.min() < 0:
                    raise z.error(f"has array '{key}' holding {a.min().item()}, expected integers >= 0")
            samples = int(np.sum(block == 0))
            roll_yaw = {}
            # Named roll_yaw_sample_*: one per probability sample (block 0), not one per result row
            # as the chart-field names roll_yaw_class ... that read_fields reads.
            if "roll_yaw_sample_classes" in z._z.files:
                roll_yaw = {"classes": z.array("roll_yaw_sample_classes", "iu", shape=(samples,)),
                            "spectral_radius": z.array("roll_yaw_sample_spectral_radius", "f", shape=(samples,))}
            return cls(names=names, values=values, unit=unit, block=block, replica=replica,
                       results=read_fields(z, (m,)), summary=z.json("summary_json"), roll_yaw=roll_yaw)


#: UqOptions fields, accepted as keywords by probability_of_stability.
UQ_KEYS = ("method", "samples", "scramblings", "seed", "indices", "confidence", "nearest")


def probability_of_stability(inputs, model=None, family: str = "dipte", options: UqOptions = None,
                             sweep: SweepOptions = None, fixed: Mapping = None, quiet: bool = True,
                             progress=None, engine: Callable = None, roll_yaw: bool = False,
                             moment_curve: str = "linear", **settings) -> UqResult:
    """P(Hill stable) and P(asymptotically stable) over uncertain inputs.

    Parameters
    ----------
    inputs : list or mapping
        Distributions (dipte.uq.distribution(...), dicts with name and distribution, or a mapping
        name -> fields).
    model : ModelSpec, optional
        The model (default: the DiPTE case) for family "dipte"; none for "mathieu" (inputs a and
        q).
    family : str
        "dipte" or "mathieu".
    options : UqOptions, optional
        The run's options, or its fields as keywords (method "sobol" or "mc", samples,
        scramblings, seed, indices, confidence, nearest).
    sweep : SweepOptions, optional
        The engine's SweepOptions, or its fields as keywords (path, fast, cvode,
        boundary_tolerance, max_memory_bytes, threads, progress_interval; Mathieu's default fast
        path takes at least 64 steps per period).
    fixed : mapping, optional
        parameter -> value held at that value in every sample (e.g. Mathieu's q; for DiPTE it
        overrides the model's value) [the parameter's unit].
    quiet : bool
        No progress on stderr.
    progress : callable, optional
        progress(done, total), called instead of the progress shown on stderr.
    engine : callable, optional
        engine(names, values, progress): evaluates the points instead of one engine call here
        (dipte.distributed.points_engine: in chunks, on a cluster).
    roll_yaw : bool
        Also the roll-yaw verdict of every probability sample (add_roll_yaw: a CVODE run each,
        about the periodic motion; ROLL_YAW_OUTCOMES beside the pitch outcomes). Off by default:
        it costs tens of milliseconds per sample against microseconds for pitch.
    moment_curve : str
        C_m(alpha) of the roll-yaw periodic reference ("linear" or "plate"; the geometry's when
        the model has one).
    **settings
        The fields of UqOptions and of SweepOptions, as keywords.

    Returns
    -------
    UqResult
        The inputs, every evaluated point with its result, and the estimates.

    Examples
    --------
    >>> from dipte import uq
    >>> u = uq.probability_of_stability([uq.distribution("cma", "normal", mean=-1.635, std=0.2),
    ...                                  uq.distribution("sigma", "uniform", low=-0.3, high=0.3)],
    ...                                 samples=256)
    >>> p = u.probability
    """
    _scipy()
    given = {k: settings.pop(k) for k in list(settings) if k in UQ_KEYS}
    if options is not None and given:
        raise InputError(f"uq: give options= or its fields as keywords, not both (got {sorted(given)})")
    if sweep is not None and settings:
        raise InputError(f"uq: give sweep= or its fields as keywords, not both (got {sorted(settings)})")
    options = options if options is not None else UqOptions(**given)
    if sweep is None:
        if family == "mathieu":
            settings.setdefault("fast", mathieu_fast_options)
        sweep = SweepOptions(**settings)
    distributions = _as_distributions(inputs, family)
    if family == "mathieu" and model is not None:
        raise InputError("uq: the Mathieu family takes no model (its parameters are a and q)")

    if engine is None:
        def engine(names, values, callback):
            return evaluate_points(names, values, model, family, sweep, callback)

    fixed = dict(fixed or {})
    clash = sorted(set(fixed) & {d.name for d in distributions})
    if clash:
        raise InputError(f"uq: {clash} both fixed and uncertain (give each parameter once)")
    if family == "dipte":  # every sample a valid model, decided on the inputs' ranges before any sample exists
        check_support(model if model is not None else ModelSpec(), distributions,
                      [(k, float(v)) for k, v in fixed.items()], "uq")

    def evaluate(names, values, callback):
        if not fixed:
            return engine(names, values, callback)
        constant = np.broadcast_to(np.array(list(fixed.values()), dtype=float), (len(values), len(fixed)))
        return engine(list(names) + list(fixed), np.column_stack([values, constant]), callback)

    shown = _Progress("dipte uq", quiet, unit="points")
    callback = progress if progress is not None else shown
    start = time.perf_counter()
    try:
        result = run(distributions, options, lambda names, values: evaluate(names, values, callback),
                     max_memory_bytes=sweep.max_memory_bytes)
    finally:
        shown.close()
    result.summary["family"] = family
    result.summary["fixed"] = {k: float(v) for k, v in fixed.items()}
    result.summary["seconds"] = time.perf_counter() - start
    result.summary["seconds_per_evaluation"] = result.summary["seconds"] / len(result.values)
    if roll_yaw:
        if family != "dipte":
            raise InputError("uq: roll_yaw needs the dipte family (the Mathieu family has no roll and yaw)")
        add_roll_yaw(result, model if model is not None else ModelSpec(), fixed, moment_curve, quiet=quiet,
                     progress=progress)
    return result


def add_roll_yaw(result: UqResult, spec: ModelSpec, fixed: Mapping = None, moment_curve: str = "linear",
                 quiet: bool = True, progress=None) -> UqResult:
    """The roll-yaw verdict of every probability sample of a run, and its probabilities.

    Each sample (block 0, with the `fixed` values) through the engine's roll-yaw analysis
    (dipte._core.roll_yaw_points: roll_yaw_floquet per point, about the periodic motion when the
    spec's forcing is kepler, else about alpha = 0). The Sobol index blocks are not evaluated
    (no roll-yaw indices). Fills result.roll_yaw and, in the summary, the probabilities of
    ROLL_YAW_OUTCOMES (beside the pitch outcomes, same interval rules), the counts of each class
    and 'roll_yaw' (reference, note, seconds).

    Parameters
    ----------
    result : UqResult
        The run (its summary's method, confidence and scramblings are used).
    spec : ModelSpec
        Its model.
    fixed : mapping, optional
        Parameters held at one value in every sample [their units].
    moment_curve : str
        "linear" or "plate" (the geometry's curve when the spec has one).
    quiet : bool
        No progress on stderr.
    progress : callable, optional
        progress(done, total).

    Returns
    -------
    UqResult
        The same result, filled.
    """
    fixed = dict(fixed or {})
    take = result.block == 0
    values = result.values[take]
    names = list(result.names) + list(fixed)
    if fixed:
        values = np.column_stack([values, np.broadcast_to(np.array(list(fixed.values()), dtype=float),
                                                          (len(values), len(fixed)))])
    curve, _ = curve_for(spec, moment_curve)
    shown = _Progress("dipte uq roll-yaw", quiet, unit="points")
    start = time.perf_counter()
    try:
        out = roll_yaw_points(spec, names, values, None if curve is None else _to_moment_curve(curve),
                              progress=progress if progress is not None else shown)
    finally:
        shown.close()
    seconds = time.perf_counter() - start
    result.roll_yaw = {"classes": np.asarray(out["classes"]), "spectral_radius": np.asarray(out["spectral_radius"])}
    s = result.summary
    method, conf = s.get("method", "sobol"), float(s.get("confidence", 0.95))
    replica = result.replica[take]
    for k in ROLL_YAW_OUTCOMES:
        s["probability"][k] = probability(result.outcome(k), replica, method, conf)
    counts = {n: int(np.sum(result.roll_yaw["classes"] == i)) for i, n in enumerate(ROLL_YAW_CLASS_NAMES)}
    counts["no_reference"] = int(np.sum(result.roll_yaw["classes"] < 0))
    s["roll_yaw"] = {"reference": out["reference"], "note": out["note"], "class_counts": counts,
                     "samples": int(len(values)), "seconds": seconds,
                     "seconds_per_sample": seconds / max(1, len(values))}
    return result


def run_bytes(samples: int, inputs: int, indices: bool) -> int:
    """Memory [bytes] a probability run of `samples` samples of `inputs` inputs holds.

    Every point (samples x (inputs + 2) with indices) as unit values, values and their stacking
    (3 doubles per input), its block and replica, and the engine's per-point results.

    Parameters
    ----------
    samples : int
        Samples [-].
    inputs : int
        Uncertain inputs [-].
    indices : bool
        With the Sobol indices' points.

    Returns
    -------
    int
        The memory [bytes].
    """
    points = samples * (inputs + 2 if indices else 1)
    return points * (3 * 8 * inputs + 2 * 8) + chart_bytes(points)


def run(distributions: Sequence, options: UqOptions, evaluate: Callable,
        max_memory_bytes: int = 4 << 30) -> UqResult:
    """The sampling and the estimates around any evaluate(names, values (M, d)).

    evaluate returns the engine's per-point dict (FIELDS, inputs, tabulations, threads): the
    engine for probability_of_stability, a closed-form function in tests.

    Parameters
    ----------
    distributions : sequence of Distribution
        The inputs.
    options : UqOptions
        The run's options.
    evaluate : callable
        evaluate(names, values) -> the per-point dict.
    max_memory_bytes : int
        The run is refused before any sample exists when run_bytes is above it [bytes]
        (sweep.max_memory_mb).

    Returns
    -------
    UqResult
        The run.

    Raises
    ------
    InputError
        Where run_bytes is above max_memory_bytes.
    """
    names = [d.name for d in distributions]
    d = len(names)
    n = int(options.samples)
    with_indices = bool(options.indices) and n >= MIN_INDEX_SAMPLES
    need = run_bytes(n, d, with_indices)
    if need > max_memory_bytes:
        raise InputError(
            f"uq: {n:,} samples of {d} inputs{' with Sobol indices' if with_indices else ''} need about "
            f"{need / 2**20:,.0f} MiB, above the limit of {max_memory_bytes / 2**20:,.0f} MiB "
            "(sweep.max_memory_mb): take fewer samples, or indices = false")
    unit, replica = unit_samples(2 * d if with_indices else d, options)
    u_a = unit[:, :d]
    blocks = [u_a]
    if with_indices:
        u_b = unit[:, d:]
        blocks.append(u_b)
        for i in range(d):
            ab = u_a.copy()
            ab[:, i] = u_b[:, i]
            blocks.append(ab)
    u_all = np.concatenate(blocks)
    values = np.column_stack([transform(dist, u_all[:, j]) for j, dist in enumerate(distributions)])
    block = np.repeat(np.arange(len(blocks)), n)
    replica_all = np.tile(replica, len(blocks))
    out = evaluate(names, values)
    missing_fields(out, "uq: the engine's result")
    results = {k: np.asarray(out[k]) for k in FIELDS}
    r = UqResult(names=names, values=values, unit=u_all, block=block, replica=replica_all, results=results)

    conf = float(options.confidence)
    indicators = {k: r.outcome(k) for k in OUTCOMES}
    phi_a = results["phi"][block == 0]
    radius_a = results["damped_spectral_radius"][block == 0]
    estimate_a = results["error_estimate"][block == 0]
    hill_distance = np.abs(np.abs(phi_a) - 1)
    summary = {
        "method": options.method, "samples": n, "scramblings": int(options.scramblings), "seed": int(options.seed),
        "confidence": conf, "evaluations": int(len(values)),
        "tabulations": int(out.get("tabulations", 0)), "threads": int(out.get("threads", 0)),
        "inputs": [distribution_fields(x) for x in distributions],
        "engine_inputs": dict(out.get("inputs", {})),
        "probability": {k: probability(y, replica, options.method, conf) for k, y in indicators.items()},
        "convergence": convergence(indicators, replica, options.method, conf, int(options.scramblings)),
        # A Hill class the error estimate cannot decide: the estimate reaches the boundary.
        # None where there is no estimate (the CVODE path) to decide with.
        "undecided_hill_class": (int(np.sum(estimate_a >= hill_distance)) if np.all(np.isfinite(estimate_a))
                                 else None),
        "boundary_class": int(np.sum(results["hill_class"][block == 0] == 3)),
        # False: the estimates were made on coefficients not known to be smooth (the engine
        # warned, UntrustedEstimateWarning); None where there is no estimate.
        "error_estimate_trusted": (bool(out.get("error_estimate_trusted", False)) if np.any(np.isfinite(estimate_a))
                                   else None),
    }
    outputs = {"hill_margin": np.abs(phi_a) - 1, "log_damped_spectral_radius": np.log(radius_a)}
    summary["rank_correlations"] = dict(zip(names, rank_correlations(values[block == 0], outputs)))
    if with_indices:
        summary["sobol_indices"] = {name: {} for name in names}
        notes = []
        for k in OUTCOMES:
            ab = np.concatenate([r.outcome(k, 0), r.outcome(k, 1)])
            fewest = int(min(ab.sum(), (~ab).sum()))
            if fewest < MIN_OUTCOME_COUNT:
                notes.append(f"{k}: only {fewest} of {ab.size} samples of A and B on one side "
                             f"(fewer than {MIN_OUTCOME_COUNT}): no indices")
                for name in names:
                    summary["sobol_indices"][name][k] = None
                continue
            per = sobol_indices(r.outcome(k, 0), r.outcome(k, 1), np.array([r.outcome(k, 2 + i) for i in range(d)]),
                                replica, conf)
            for i, name in enumerate(names):
                summary["sobol_indices"][name][k] = per[i]
        if notes:
            summary["sobol_indices_note"] = "; ".join(notes)
    else:
        summary["sobol_indices"] = None
        summary["sobol_indices_note"] = (f"off: {n} samples, below {MIN_INDEX_SAMPLES}; rank correlations only"
                                         if options.indices else "off (indices = false)")

    def nearest(distance):
        rows = []
        order = _waiting("uq estimates", np.argsort, distance, -1, "stable")
        for i in order[: int(options.nearest)]:
            rows.append({"sample": int(i), "values": dict(zip(names, map(float, values[i]))),
                         "phi": float(phi_a[i]), "rotation_number": float(results["rotation_number"][i]),
                         "damped_spectral_radius": float(radius_a[i]),
                         "error_estimate": float(estimate_a[i]),
                         "error_estimate_trusted": summary["error_estimate_trusted"],
                         "hill_class": int(results["hill_class"][i])})
        return rows

    summary["nearest_boundary"] = {"hill": nearest(hill_distance), "asymptotic": nearest(np.abs(radius_a - 1))}
    r.summary = summary
    return r


def from_config(config, quiet: bool = True, progress=None, client=None, zarr=None, chunk=None,
                stats=None, roll_yaw: bool = False) -> UqResult:
    """The probability run a configuration's [uq] section describes.

    On its model and its [sweep] engine options (path, theta, min_steps, error_estimate, cvode
    tolerances, boundary_tolerance, max_memory_mb, threads).

    Parameters
    ----------
    config : Config
        The configuration.
    quiet : bool
        No progress on stderr.
    progress : callable, optional
        progress(done, total), called instead of the progress shown on stderr.
    client : dask.distributed.Client, optional
        The points in chunks on the cluster, bit for bit the one-call run (docs/distributed.md).
    zarr : str or os.PathLike, optional
        A store path: the points in chunks, written there.
    chunk : int, optional
        Points per task [-].
    stats : RunStats, optional
        A distributed.RunStats to fill.
    roll_yaw : bool
        Also the roll-yaw verdict of every probability sample (probability_of_stability's), on
        this machine, C_m(alpha) of the configuration's aero.moment_curve.

    Returns
    -------
    UqResult
        The run.
    """
    if not config.uq_inputs:
        raise InputError("[uq]: no uncertain inputs; add [[uq.inputs]] tables (name, distribution and its "
                         "fields; see `dipte config --keys` and docs/uq.md)")
    model = model_from_config(config)  # checks the configuration, [uq] included
    engine = None
    if client is not None or zarr is not None or chunk is not None:
        engine = points_engine(config, client=client, zarr=zarr, chunk=chunk, quiet=quiet, stats=stats)
    return probability_of_stability(list(config.uq_inputs), model=model, options=config.uq_options,
                                    sweep=sweep_options(config), quiet=quiet, progress=progress, engine=engine,
                                    roll_yaw=roll_yaw, moment_curve=config.aero_moment_curve)


def format_summary(summary: dict) -> str:
    """A few lines for the terminal.

    Parameters
    ----------
    summary : dict
        UqResult.summary.

    Returns
    -------
    str
        The lines.
    """
    lines = []
    for k in OUTCOMES:
        p = summary["probability"][k]
        lines.append(f"P({k.replace('_', ' ')}) = {p['estimate']:.4f}, {100 * summary['confidence']:g} % interval "
                     f"[{p['low']:.4f}, {p['high']:.4f}] ({p['interval']})")
    for k in ROLL_YAW_OUTCOMES:
        p = summary["probability"].get(k)
        if p is not None:
            lines.append(f"P({k.replace('_', ' ')}) = {p['estimate']:.4f}, {100 * summary['confidence']:g} % "
                         f"interval [{p['low']:.4f}, {p['high']:.4f}] ({p['interval']})")
    if "roll_yaw" in summary:
        r = summary["roll_yaw"]
        counts = ", ".join(f"{n} {c}" for n, c in r["class_counts"].items() if c)
        lines.append(f"roll-yaw (about {r['reference'].replace('_', ' ')}): {counts}; "
                     f"{r['seconds']:.2f} s ({1e3 * r['seconds_per_sample']:.1f} ms per sample)"
                     + (f"; {r['note']}" if r["note"] else ""))
    lines.append(f"{summary['samples']} samples ({summary['method']}, seed {summary['seed']}), "
                 f"{summary['evaluations']} evaluations, {summary['tabulations']} tabulations, "
                 f"{summary.get('seconds', math.nan):.2f} s")
    indices = summary.get("sobol_indices") or {}
    for k in OUTCOMES:
        rows = {name: v[k] for name, v in indices.items() if v.get(k)}
        if rows:
            ranked = sorted(rows.items(), key=lambda kv: -np.nan_to_num(kv[1]["total"][0]))
            lines.append(f"total Sobol index of {k.replace('_', ' ')}: " +
                         ", ".join(f"{name} {v['total'][0]:.3f} [{v['total'][1]:.3f}, {v['total'][2]:.3f}]"
                                   for name, v in ranked))
    if summary.get("sobol_indices_note"):
        lines.append(f"Sobol indices: {summary['sobol_indices_note']}")
    return "\n".join(lines)
