"""Steady-state statistics: batch-means error of known noise, drift detection."""
import numpy as np
import pandas as pd
import pytest

from base.steady_state import batch_means, steady_state, mean_profile, profile_nonlinearity


def test_batch_means_recovers_the_error_of_white_noise():
    rng = np.random.default_rng(0)
    errors = []
    for _ in range(400):
        x = 5.0 + rng.normal(0, 2.0, 400)
        errors.append(batch_means(x)[1])
    # the standard error of the mean of 400 samples of sd 2 is 0.1
    assert np.mean(errors) == pytest.approx(0.1, rel=0.06)


def test_steady_signal_is_steady_and_its_mean_is_within_error():
    rng = np.random.default_rng(1)
    strain = np.linspace(0.05, 10, 200)
    tau = 600 + 500 * np.exp(-strain / 0.3) + rng.normal(0, 30, strain.size)
    s = steady_state(strain, tau)
    assert s.start_strain == pytest.approx(5.0, abs=0.1)
    assert s.is_steady
    assert abs(s.mean - 600) < 3 * s.stderr
    assert s.stderr == pytest.approx(30 / np.sqrt(100), rel=0.5)


def test_drifting_signal_is_not_steady():
    rng = np.random.default_rng(2)
    strain = np.linspace(0.05, 10, 200)
    tau = 600 + 40 * strain + rng.normal(0, 10, strain.size)
    assert not steady_state(strain, tau).is_steady


def test_too_short_a_series_is_refused():
    with pytest.raises(ValueError, match="at least 8"):
        steady_state(np.linspace(0.1, 1, 10), np.ones(10))


def _profiles(vx_of_y, snapshots=4, layers=25):
    y = (np.arange(layers) + 0.5) * 1e-3
    rows = [{"strain": float(k), "layer": j, "y_m": y[j], "vx_m_s": vx_of_y(y[j])}
            for k in range(snapshots) for j in range(layers)]
    return pd.DataFrame(rows)


def test_mean_profile_keeps_only_the_steady_snapshots():
    frame = _profiles(lambda y: 2.0 * y)
    frame.loc[frame.strain < 2, "vx_m_s"] = 99.0  # transient snapshots
    profile = mean_profile(frame, start_strain=2.0)
    assert len(profile) == 25 and np.allclose(profile.vx, 2.0 * profile.y)
    with pytest.raises(ValueError, match="strain >= 9"):
        mean_profile(frame, start_strain=9.0)


def test_profile_nonlinearity_of_affine_and_localised_shear():
    rate = 10.0
    affine = mean_profile(_profiles(lambda y: rate * y + 0.3), 0.0)
    assert profile_nonlinearity(affine, rate) == pytest.approx(0.0, abs=1e-12)
    height = 24e-3  # between the first and last layer centres
    slip_mid = mean_profile(_profiles(lambda y: rate * height * (y > 12.5e-3)), 0.0)
    slip_wall = mean_profile(_profiles(lambda y: rate * height * (y > 1e-3)), 0.0)
    assert profile_nonlinearity(slip_mid, rate) == pytest.approx(0.2498, abs=1e-3)
    assert profile_nonlinearity(slip_wall, rate) == pytest.approx(0.1843, abs=1e-3)
