"""Calibration: vehicle parameters fitted to measured tests with scipy.optimize.least_squares.

Residual of one point and output: w_o (measured - predicted) / sigma, sigma the point's stated
standard deviation or else the output's default scale. Confidence intervals come from the
Jacobian J at the optimum: cov = s^2 (J^T J)^-1 with s^2 = chi^2 / (m - n) (the residual
variance, as scipy.optimize.curve_fit with absolute_sigma=False), interval = x +- t_{0.975, m-n}
sqrt(diag cov). Identifiability: a pairwise |correlation| above 0.95, or a condition index of
the column-normalised Jacobian above 30 (Belsley, Kuh & Welsch, Regression Diagnostics, 1980:
indices above 30 mean strong near-dependence), or a singular Jacobian, gives a warning.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import yaml

from ..base.errors import InputError
from .measure.files import SOLVER_FIELD
from .measure.overlay import predict

# One fitted value may set several vehicle keys: the nominal load is one value for both tyres
# (as the project's N0 calibration on Grand King's phi10).
TIED = {"N0": ("N0_f", "N0_r")}
DEFAULT_PARAMETERS = {"N0_f": (20.0, 2000.0), "N0_r": (20.0, 2000.0), "C_phi_f": (0.0, 0.2),
                      "t0_f": (0.0, 0.05), "M1_f": (0.0, 0.1)}
DEFAULT_SCALES = {"roll_deg": 0.5, "steer_deg": 0.1, "steering_torque_Nm": 1.0}
CORRELATION_LIMIT = 0.95
CONDITION_LIMIT = 30.0
# a point the solver cannot solve at some trial parameters counts as this many sigmas off
NO_SOLUTION_PENALTY = 100.0


@dataclass
class FitResult:
    names: tuple
    initial: np.ndarray
    value: np.ndarray
    stderr: np.ndarray
    ci_low: np.ndarray
    ci_high: np.ndarray
    correlation: np.ndarray
    condition_index: float
    n_residuals: int
    chi2: float
    success: bool
    message: str
    nfev: int
    at_bound: tuple
    warnings: list = field(default_factory=list)

    def records(self) -> list[dict]:
        """One plain record per parameter (for tables and YAML/JSON)."""
        return [{"parameter": n, "initial": float(i), "value": float(v), "stderr": float(s),
                 "ci95_low": float(lo), "ci95_high": float(hi), "at_bound": bool(b)}
                for n, i, v, s, lo, hi, b in zip(self.names, self.initial, self.value,
                                                 self.stderr, self.ci_low, self.ci_high,
                                                 self.at_bound, strict=True)]


def singular_rtol(diff_step):
    """The smallest singular value, over the largest, that a forward-difference Jacobian with
    relative step `diff_step` resolves."""
    return 100.0 * np.finfo(float).eps / diff_step


def fit_least_squares(residuals, x0, lower, upper, names, diff_step=1e-6) -> FitResult:
    """Minimise sum(residuals(x)^2) within bounds; intervals and identifiability at the optimum.

    Generic in the model: `residuals(x)` returns the weighted residual vector."""
    from scipy import optimize, stats  # here, not at import: the workflow parse imports TIED

    x0 = np.clip(np.asarray(x0, float), lower, upper)
    scale = np.where(np.abs(x0) > 0, np.abs(x0), np.asarray(upper, float) - lower)
    res = optimize.least_squares(residuals, x0, bounds=(lower, upper), x_scale=scale,
                                 diff_step=diff_step, method="trf", xtol=1e-10, ftol=1e-10)
    x, J, r = res.x, res.jac, res.fun
    m, n = J.shape
    dof = max(m - n, 1)
    chi2 = float(r @ r)
    s2 = chi2 / dof
    norms = np.linalg.norm(J, axis=0)
    warnings = []
    with np.errstate(divide="ignore", invalid="ignore"):
        Jn = J / np.where(norms > 0, norms, 1.0)
        sv = np.linalg.svd(Jn, compute_uv=False)
        # A forward difference with relative step diff_step carries a relative error of about
        # eps / diff_step in every column, so a singular value below a hundred times that, over
        # the largest, cannot be told from zero: two columns equal up to round-off then count
        # as singular on any CPU, whatever the round-off happens to leave (1e-10 or 1e-16).
        singular = norms.min() == 0 or sv[-1] <= sv[0] * singular_rtol(diff_step)
        if not singular:
            try:
                cov_n = np.linalg.inv(Jn.T @ Jn) * s2
            except np.linalg.LinAlgError:
                singular = True
            else:
                singular = not np.all(np.diag(cov_n) > 0)
        condition = float(np.inf if singular else sv[0] / sv[-1])
        if singular:
            cov = np.full((n, n), np.inf)
            corr = np.full((n, n), np.nan)
            np.fill_diagonal(corr, 1.0)
        else:
            cov = cov_n / np.outer(norms, norms)
            d = np.sqrt(np.diag(cov_n))
            corr = cov_n / np.outer(d, d)
    stderr = np.sqrt(np.diag(cov))
    half = stats.t.ppf(0.975, dof) * stderr
    lower_a, upper_a = np.broadcast_to(lower, x.shape), np.broadcast_to(upper, x.shape)
    span = upper_a - lower_a
    at_bound = tuple(bool(b) for b in (np.abs(x - lower_a) <= 1e-6 * span)
                     | (np.abs(upper_a - x) <= 1e-6 * span))
    if singular:
        warnings.append("not identifiable: the Jacobian is singular at the optimum (a parameter "
                        "has no effect, or parameters act only in combination); intervals are "
                        "unbounded")
    else:
        pairs = [(names[i], names[j], corr[i, j]) for i in range(n) for j in range(i + 1, n)
                 if abs(corr[i, j]) > CORRELATION_LIMIT]
        for a, b, c in pairs:
            warnings.append(f"not identifiable apart: {a} and {b} are correlated {c:+.3f} "
                            f"(|r| > {CORRELATION_LIMIT}); the data fix only a combination")
        if condition > CONDITION_LIMIT and not pairs:
            warnings.append(f"poorly identifiable: condition index {condition:.0f} of the "
                            f"normalised Jacobian exceeds {CONDITION_LIMIT:g}")
    for name, b in zip(names, at_bound, strict=True):
        if b:
            warnings.append(f"{name} ends at a bound: its interval is not a confidence interval")
    return FitResult(names=tuple(names), initial=x0, value=x, stderr=stderr, ci_low=x - half,
                     ci_high=x + half, correlation=corr, condition_index=condition,
                     n_residuals=m, chi2=chi2, success=bool(res.success), message=res.message,
                     nfev=int(res.nfev), at_bound=at_bound, warnings=warnings)


def point_residuals(vehicle, measurements, weights=None, scales=None, **options):
    """Weighted residuals of every measured output of every test (one solve per test)."""
    weights = weights or {}
    scales = {**DEFAULT_SCALES, **(scales or {})}
    parts = []
    for m in measurements:
        fields = predict(vehicle, m, **options).table()
        ok = fields["converged"]
        for out in m.outputs:
            w = float(weights.get(out, 1.0))
            if w == 0:
                continue
            sd = m.sd(out)
            sigma = sd if sd is not None else np.full(m.n_points, scales[out])
            r = w * (m.columns[out] - np.asarray(fields[SOLVER_FIELD[out]], float)) / sigma
            parts.append(np.where(ok & np.isfinite(r), r, NO_SOLUTION_PENALTY))
    return np.concatenate(parts) if parts else np.zeros(0)


def vehicle_keys(names, values) -> dict:
    """The vehicle keys a fitted parameter vector sets (tied names expanded)."""
    out = {}
    for name, value in zip(names, values, strict=True):
        for key in TIED.get(name, (name,)):
            out[key] = float(value)
    return out


def calibrate(vehicle, measurements, parameters=None, weights=None, scales=None,
              **options) -> FitResult:
    """Fit `parameters` {vehicle key: (low, high)} of `vehicle` to the measured tests."""
    parameters = DEFAULT_PARAMETERS if parameters is None else parameters
    names = tuple(parameters)
    for name in names:
        if name not in vehicle.params and name not in TIED:
            raise InputError(f"calibration.parameters: {name!r} is not a key of vehicle "
                             f"{vehicle.name!r}; expected a numeric vehicle key")
    lower = np.array([float(parameters[k][0]) for k in names])
    upper = np.array([float(parameters[k][1]) for k in names])
    for name, lo, hi in zip(names, lower, upper, strict=True):
        if not lo < hi:
            raise InputError(f"calibration.parameters.{name}: bounds [{lo:g}, {hi:g}]; expected "
                             "low < high")
    x0 = np.array([float(vehicle.params[TIED.get(k, (k,))[0]]) for k in names])

    def residuals(x):
        trial = vehicle.with_params(**vehicle_keys(names, x))
        return point_residuals(trial, measurements, weights, scales, **options)

    if residuals(x0).size <= len(names):
        raise InputError(f"calibration of {vehicle.name!r}: {residuals(x0).size} weighted "
                         f"residuals for {len(names)} parameters; expected more points")
    return fit_least_squares(residuals, x0, lower, upper, names)


def calibrated_mapping(raw: dict, fit: FitResult) -> dict:
    """The vehicle file's mapping with the fitted keys replaced (a valid vehicle file)."""
    keys = vehicle_keys(fit.names, fit.value)
    out = dict(raw)
    for key, value in keys.items():
        out[key] = float(f"{value:.6g}")     # six digits: far below any interval's width
    return out


def calibrated_yaml(raw: dict, fit: FitResult, tests) -> str:
    """Text of results/calibrated/<vehicle_id>.yaml: a header saying what was fitted, then keys."""
    lines = ["# Calibrated by the measurement pipeline (solver.studies.fitting, scipy "
             "least_squares) to: "
             + ", ".join(tests), "# fitted (value, 95 % interval):"]
    for r in fit.records():
        lines.append(f"#   {r['parameter']} = {r['value']:.6g} "
                     f"[{r['ci95_low']:.6g}, {r['ci95_high']:.6g}]")
    lines += [f"# warning: {w}" for w in fit.warnings]
    body = yaml.safe_dump(calibrated_mapping(raw, fit), sort_keys=False, allow_unicode=True)
    return "\n".join(lines) + "\n" + body
