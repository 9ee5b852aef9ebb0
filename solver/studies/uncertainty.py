"""Intervals on the designer metrics (issue 22 part 3): the uncertain inputs drawn, propagated
through the batched solver, and the 5-95 % range of each metric over the draws.

A source is one group of uncertain vehicle keys, each drawn uniformly in [low, high] and
independently of the others unless tied: a tie (the nominal load N0, one value for both tyres as
its calibration gives it) draws one value for several keys. `propagate` solves the metric
function once for all draws of all sources together (the interval) and once per source alone
(the largest contributor: the source whose propagation alone gives the widest interval). The
same seed gives the same draws for every vehicle, so the difference of two vehicles' metrics,
draw by draw (`paired_difference`), is the paired comparison.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..kernel.batch import vehicle_batch

QUANTILES = (0.05, 0.95)
DRAWS = 256
UNCERTAIN_TYRE_KEYS = ("d1", "d2", "d4", "d5", "d6", "d7", "C", "C_phi")


@dataclass(frozen=True)
class Source:
    """Uncertain keys of one origin: key -> (low, high); `tied` keys share one draw."""

    name: str
    bounds: dict
    tied: bool = False
    text: str = ""


def tyre_source(vehicle, relative_spread):
    """The Magic Formula coefficients and the camber stiffness of both tyres, each uniform over
    its value x (1 -+ relative_spread)."""
    bounds = {}
    for wheel in ("f", "r"):
        for key in UNCERTAIN_TYRE_KEYS:
            value = float(vehicle.params[f"{key}_{wheel}"])
            low, high = sorted((value * (1 - relative_spread), value * (1 + relative_spread)))
            bounds[f"{key}_{wheel}"] = (low, high)
    return Source("tyre", bounds, text=f"Magic Formula coefficients and C_phi, "
                                        f"±{relative_spread:.0%} each")


def nominal_load_source(n0_low, n0_high):
    """N0 for both tyres (one draw) between the values the two calibration targets give."""
    low, high = sorted((float(n0_low), float(n0_high)))
    return Source("N0", {"N0_f": (low, high), "N0_r": (low, high)}, tied=True,
                  text=f"nominal load N0 {low:.1f} to {high:.1f} N (the two calibration targets)")


def estimate_source(vehicle, rule_errors):
    """Each key the vehicle's file left to an estimate rule, uniform over its estimate x
    (1 -+ the rule's relative error); None when the vehicle has no estimated key."""
    bounds = {}
    for record in vehicle.estimated:
        key = record["key"]
        error = abs(float(rule_errors[key]))
        value = float(vehicle.params[key])
        bounds[key] = tuple(sorted((value * (1 - error), value * (1 + error))))
    return Source("estimates", bounds, text="estimated keys, each ± its rule's error") \
        if bounds else None


def draw(sources, n, seed):
    """{key: values (n,)}: every source's keys drawn from one seeded generator, in the order of
    the sources and their keys, so the same sources and seed give the same draws."""
    rng = np.random.default_rng(seed)
    out = {}
    for source in sources:
        shared = rng.random(n) if source.tied else None
        for key, (low, high) in source.bounds.items():
            u = shared if source.tied else rng.random(n)
            out[key] = low + (high - low) * u
    return out


def _interval(values):
    """(low, high) quantiles of the finite draws; NaN if any draw is not finite (an interval
    from a part of the draws would hide that some inputs leave the model)."""
    values = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(values)):
        return np.nan, np.nan
    low, high = np.quantile(values, QUANTILES)
    return float(low), float(high)


def propagate(metric_fn, base, sources, *, n=DRAWS, seed=0):
    """Per metric: {"value", "low", "high", "contributor", "widths"}.

    `metric_fn(vehicle_or_batch)` returns {name: array (samples,)}; it is called on the base
    vehicle (the value), on a batch of all draws (the interval) and on a batch per source (its
    width alone). The widest source is the largest contributor."""
    sources = [s for s in sources if s is not None and s.bounds]
    nominal = metric_fn(base)
    joint = metric_fn(vehicle_batch(base, **draw(sources, n, seed)))
    alone = {s.name: metric_fn(vehicle_batch(base, **draw([s], n, seed))) for s in sources}
    out = {}
    for name, value in nominal.items():
        low, high = _interval(joint[name])
        widths = {}
        for s in sources:
            a, b = _interval(alone[s.name][name])
            widths[s.name] = b - a
        finite = {k: w for k, w in widths.items() if np.isfinite(w)}
        out[name] = {"value": float(np.asarray(value, dtype=float).ravel()[0]), "low": low,
                     "high": high, "widths": widths,
                     "contributor": max(finite, key=finite.get) if finite else ""}
    return out


def paired_difference(metric_fn, first, second, sources_first, sources_second, *, n=DRAWS,
                      seed=0):
    """Per metric, the (low, high) range of first minus second over the same draws of their
    common sources (the same generator and seed, key for key)."""
    a = metric_fn(vehicle_batch(first, **draw(sources_first, n, seed)))
    b = metric_fn(vehicle_batch(second, **draw(sources_second, n, seed)))
    return {name: _interval(np.asarray(a[name]) - np.asarray(b[name])) for name in a}


def differs(interval) -> bool:
    """True where a paired difference's 5-95 % range excludes zero."""
    low, high = interval
    return bool(np.isfinite(low) and np.isfinite(high) and (low > 0 or high < 0))
