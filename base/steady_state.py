"""Steady-state statistics of a rheometer time series. Pure (numpy), no YADE.

A run writes one row per strain window (window means of the wall forces). The steady part is
taken as the second half of the strain reached (a run shears at least ``min_strain`` before it
may stop). Its mean has a standard error from batch means (the window means grouped into at most
``N_BATCHES`` consecutive batches, which absorbs the correlation between neighbouring windows). The series is called
steady when the means of the first and second halves of that part differ by less than twice
their combined standard error (no drift left).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

N_BATCHES = 8


def batch_means(values, n_batches: int = N_BATCHES) -> tuple[float, float]:
    """Mean and its standard error from ``n_batches`` consecutive batch means."""
    x = np.asarray(values, dtype=float)
    if x.size < 2 * n_batches:
        raise ValueError(f"{x.size} samples are too few for {n_batches} batches of two or more")
    usable = x.size - x.size % n_batches
    batches = x[x.size - usable:].reshape(n_batches, -1).mean(axis=1)
    return float(x.mean()), float(batches.std(ddof=1) / math.sqrt(n_batches))


@dataclass(frozen=True)
class SteadyState:
    start_strain: float
    mean: float
    stderr: float
    drift: float
    """Second-half mean minus first-half mean of the steady part."""
    drift_stderr: float
    samples: int

    @property
    def is_steady(self) -> bool:
        return abs(self.drift) <= 2.0 * self.drift_stderr

    @property
    def rel_error(self) -> float:
        return self.stderr / abs(self.mean) if self.mean else math.inf

    def converged(self, target_rel_error: float) -> bool:
        """A run's stopping test: steady, and the mean's relative error at most the target."""
        return self.is_steady and self.rel_error <= target_rel_error


def steady_part(strain):
    """Boolean mask of the steady part: the second half of the strain reached."""
    strain = np.asarray(strain, dtype=float)
    return strain > 0.5 * strain.max()


def steady_state(strain, values) -> SteadyState:
    """Steady-state mean, standard error and drift test of ``values`` sampled at ``strain``."""
    mask = steady_part(strain)
    x = np.asarray(values, dtype=float)[mask]
    if x.size < 8:
        raise ValueError(f"only {x.size} samples in the steady part; at least 8 are needed")
    n_batches = min(N_BATCHES, x.size // 2)
    mean, stderr = batch_means(x, n_batches)
    half = x.size // 2
    first, se1 = batch_means(x[:half], n_batches // 2)
    second, se2 = batch_means(x[half:], n_batches // 2)
    return SteadyState(start_strain=float(np.asarray(strain)[mask][0]), mean=mean, stderr=stderr,
                       drift=second - first, drift_stderr=math.hypot(se1, se2), samples=int(x.size))


def mean_profile(profiles, start_strain: float):
    """The steady mean velocity profile: per layer, mean height ``y`` and x velocity ``vx`` over
    the snapshots of ``profiles.csv`` (columns strain, layer, y_m, vx_m_s) from ``start_strain``."""
    steady = profiles[profiles.strain >= start_strain]
    if steady.empty:
        raise ValueError(f"no velocity profile at strain >= {start_strain:g}")
    return steady.groupby("layer").agg(y=("y_m", "mean"), vx=("vx_m_s", "mean"))


def profile_nonlinearity(profile, shear_rate: float) -> float:
    """RMS deviation of a mean profile from its straight-line fit, as a fraction of the velocity
    difference the nominal ``shear_rate`` makes across the layers. 0 for homogeneous shear; with all
    the shear between two neighbouring layers of 25 (a slip plane), 0.25 mid-cell, 0.18 at a wall."""
    y, vx = profile.y.to_numpy(), profile.vx.to_numpy()
    residual = vx - np.polyval(np.polyfit(y, vx, 1), y)
    return float(np.sqrt(np.mean(residual ** 2)) / (shear_rate * (y.max() - y.min())))


def series_statistics(series, normal_stress_Pa: float, shear_rate: float,
                      target_rel_error: float) -> dict:
    """The steady-state numbers of a run's summary.json that follow from its time series alone
    (columns step, strain, shear_stress_Pa, normal_stress_Pa, packing_fraction,
    coordination_number, bridges): means over the steady part with batch-means errors, tau/sigma
    with sigma the applied ``normal_stress_Pa``, the apparent viscosity tau / ``shear_rate``,
    and the stopping test at ``target_rel_error``."""
    tau = steady_state(series.strain, series.shear_stress_Pa)
    sigma = steady_state(series.strain, series.normal_stress_Pa)
    steady = series[series.strain >= tau.start_strain]
    return {
        "shear_stress_Pa": tau.mean, "shear_stress_stderr_Pa": tau.stderr,
        "friction_coefficient": tau.mean / normal_stress_Pa,
        "friction_coefficient_stderr": tau.stderr / normal_stress_Pa,
        "apparent_viscosity_Pa_s": tau.mean / shear_rate,
        "apparent_viscosity_stderr_Pa_s": tau.stderr / shear_rate,
        "measured_normal_stress_Pa": sigma.mean, "measured_normal_stress_stderr_Pa": sigma.stderr,
        "packing_fraction": float(steady.packing_fraction.mean()),
        "coordination_number": float(steady.coordination_number.mean()),
        "bridges": float(steady.bridges.mean()),
        "steady_from_strain": tau.start_strain, "strain": float(series.strain.iloc[-1]),
        "steady": tau.is_steady, "shear_stress_rel_error": tau.rel_error,
        "converged": tau.converged(target_rel_error), "steps": int(series.step.iloc[-1]),
    }
