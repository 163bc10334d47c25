"""Fits of the rheology: the paper's power law (Eqs 24-25) and the mu(I) friction law.

* ``fit_power_law``: apparent viscosity mu = A I^-B (Eq. 24 for the dry data, Eq. 25 per
  saturation, Table 3), weighted least squares of log mu against log I with weights from the
  standard errors of the runs.
* ``fit_friction_law``: tau / sigma = mu_s + (mu_2 - mu_s) / (1 + I0 / I) (Jop, Forterre &
  Pouliquen 2006), weighted nonlinear least squares.
* ``fit_cohesive_friction_law``: the same plus a cohesion, tau = c + sigma mu(I), so
  tau / sigma = mu(I) + c / sigma: capillary bridges add a stress that does not scale with sigma,
  seen only in runs at two or more normal stresses.

Both give 95 % confidence intervals from the parameter covariance scaled by the reduced chi-square
(so an imperfect model widens them) and Student's t with n - p degrees of freedom. A parameter the
data do not determine ends on a bound of the search (e.g. mu_2 and I0 when every I is far below
I0, where only the initial slope (mu_2 - mu_s) / I0 is seen): ``Fit.at_bound`` names it, and its
interval means nothing.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize, stats


@dataclass(frozen=True)
class Fit:
    names: tuple[str, ...]
    values: tuple[float, ...]
    ci95: tuple[tuple[float, float], ...]
    """(low, high) bounds of the 95 % confidence intervals."""
    n: int
    reduced_chi2: float
    at_bound: tuple[str, ...] = ()
    """Parameters that ended on a bound of the search: not determined by the data."""

    def __getitem__(self, name: str) -> float:
        return self.values[self.names.index(name)]

    def interval(self, name: str) -> tuple[float, float]:
        return self.ci95[self.names.index(name)]

    def contains(self, name: str, value: float) -> bool:
        low, high = self.interval(name)
        return low <= value <= high

    def to_dict(self) -> dict:
        out = {"n_points": self.n, "reduced_chi2": self.reduced_chi2,
               "at_bound": ";".join(self.at_bound)}
        for name, value, (low, high) in zip(self.names, self.values, self.ci95):
            out[name] = value
            out[f"{name}_ci95_low"] = low
            out[f"{name}_ci95_high"] = high
        return out


def _check(x, y, err, minimum):
    x, y = np.asarray(x, float), np.asarray(y, float)
    err = np.ones_like(y) if err is None else np.asarray(err, float)
    if x.size < minimum:
        raise ValueError(f"{x.size} points are too few for this fit (need {minimum})")
    if np.any(x <= 0) or np.any(err <= 0) or not np.all(np.isfinite(np.r_[x, y, err])):
        raise ValueError("fit data must be finite, with positive I and positive errors")
    return x, y, err


def fit_model(model, x, y, err, p0, names, bounds=(-np.inf, np.inf)) -> Fit:
    """Weighted least squares of ``model(x, *params)`` on ``y`` with errors ``err``: the fit with
    95 % intervals (covariance scaled by the reduced chi-square, Student's t with n - p degrees of
    freedom) and the parameters that ended on a bound."""
    values, cov = optimize.curve_fit(model, x, y, p0=p0, sigma=err, absolute_sigma=False,
                                     bounds=bounds, maxfev=20000)
    dof = y.size - len(values)
    chi2 = float(np.sum(((y - model(x, *values)) / err) ** 2) / dof) if dof > 0 else math.nan
    t = stats.t.ppf(0.975, dof) if dof > 0 else math.inf
    half = [float(t * math.sqrt(c)) for c in np.diag(cov)]
    low, high = np.broadcast_to(bounds[0], values.shape), np.broadcast_to(bounds[1], values.shape)
    on_bound = np.isclose(values, low, rtol=1e-6, atol=1e-9) | np.isclose(values, high, rtol=1e-6,
                                                                          atol=1e-9)
    return Fit(names, tuple(float(v) for v in values),
               tuple((float(v) - h, float(v) + h) for v, h in zip(values, half)), y.size, chi2,
               tuple(name for name, hit in zip(names, on_bound) if hit))


def fit_power_law(inertia, viscosity, viscosity_err=None) -> Fit:
    """mu = A I^-B; ``A`` in Pa s (I dimensionless); A's interval is that of log A, mapped back."""
    x, y, err = _check(inertia, viscosity, viscosity_err, 3)
    if np.any(y <= 0):
        raise ValueError("a power law needs positive viscosities")
    logfit = fit_model(lambda lx, la, b: la - b * lx, np.log(x), np.log(y), err / y,
                  (0.0, 1.0), ("logA", "B"))
    log_a, b = logfit.values
    (low_log_a, high_log_a), b_interval = logfit.ci95
    return Fit(("A", "B"), (math.exp(log_a), b),
               ((math.exp(low_log_a), math.exp(high_log_a)), b_interval),
               logfit.n, logfit.reduced_chi2)


def friction_law(inertia, mu_s, mu_2, inertia_0):
    """tau / sigma = mu_s + (mu_2 - mu_s) / (1 + I0 / I)."""
    return mu_s + (mu_2 - mu_s) / (1.0 + inertia_0 / inertia)


def fit_friction_law(inertia, friction, friction_err=None) -> Fit:
    x, y, err = _check(inertia, friction, friction_err, 4)
    p0 = (float(y.min()), float(y.max()) + 0.1, float(np.median(x)))
    return fit_model(friction_law, x, y, err, p0, ("mu_s", "mu_2", "I0"),
                bounds=([-2.0, -2.0, 1e-8], [5.0, 5.0, 10.0]))


def cohesive_friction_law(inertia_and_stress, mu_s, mu_2, inertia_0, cohesion):
    """tau / sigma = mu_s + (mu_2 - mu_s) / (1 + I0 / I) + c / sigma; x = (I, sigma)."""
    inertia, stress = inertia_and_stress
    return friction_law(inertia, mu_s, mu_2, inertia_0) + cohesion / stress


def fit_cohesive_friction_law(inertia, normal_stress, friction, friction_err=None) -> Fit:
    """``cohesion`` in Pa; needs runs at two or more normal stresses."""
    x, y, err = _check(inertia, friction, friction_err, 5)
    stress = np.asarray(normal_stress, float)
    if stress.shape != x.shape or np.any(stress <= 0) or np.unique(stress).size < 2:
        raise ValueError("a cohesion needs positive normal stresses, two or more distinct ones")
    p0 = (float(y.min()), float(y.max()) + 0.1, float(np.median(x)), 0.0)
    return fit_model(cohesive_friction_law, np.vstack([x, stress]), y, err, p0,
                ("mu_s", "mu_2", "I0", "cohesion"),
                bounds=([-2.0, -2.0, 1e-8, -1e5], [5.0, 5.0, 10.0, 1e5]))
