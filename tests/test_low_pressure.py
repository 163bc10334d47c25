"""The periodic cell's cohesion below the law's domain (postprocess.low_pressure)."""
import numpy as np
import pandas as pd
import pytest

from postprocess import low_pressure as L


def table(stresses, cohesions, reduced_per_stress=1.0 / 282.0, law=259.0):
    """A cohesion table as ``cohesion_vs_stress`` makes it: each stress at I = 0.03 and 0.1 with
    the given cohesion at both, and at I = 0.01 with ten times it (not a shared I)."""
    rows = [{"normal_stress_Pa": s, "reduced_pressure": s * reduced_per_stress,
             "inertia_number": i, "cohesion_Pa": c * (10 if i == 0.01 else 1),
             "law_cohesion_Pa": law}
            for s, c in zip(stresses, cohesions) for i in (0.01, 0.03, 0.1)]
    return pd.DataFrame(rows)


def test_the_curve_is_measured_below_p_star_2_and_the_law_above():
    """Below P* = 2 each stress's mean cohesion over the shared I (I = 0.01 left out); then the
    law's c at the stress of P* = 2; the stresses above it (the law's domain) not repeated."""
    curve = L.cohesion_curve(table([30.0, 100.0, 300.0, 1000.0], [60.0, 120.0, 200.0, 290.0]))
    np.testing.assert_allclose(curve, [[30.0, 60.0], [100.0, 120.0], [300.0, 200.0], [564.0, 259.0]])


def test_a_missing_probe_is_an_error_naming_it(tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:
        L.main(["--runs", str(tmp_path)])
    assert stop.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "10 probe rows not done" in err[0]
    assert "periodic_N1000_random_S0.2_sig30_I0.1_seed1" in err[0]



def test_the_cohesion_is_the_wet_increment_times_sigma_and_a_gap_is_an_error():
    """On the committed campaign runs at S = 20 %: c = (tau/sigma - mu_dry) sigma point by point,
    as results/saturation_law_wet_increment.csv has it; P* proportional to sigma (one F_cap);
    the probe table's stresses below P* = 2; a stress with no runs (50 Pa) an error naming it."""
    from base.run_params import read_table
    from postprocess.saturation_law import campaign_stresses
    runs, law = L.ROOT / "runs", L.ROOT / "results" / "rheology.json"
    stresses = campaign_stresses()
    table = L.cohesion_vs_stress(runs, law, stresses)
    np.testing.assert_allclose(table.cohesion_Pa, table.wet_increment * table.normal_stress_Pa)
    committed = pd.read_csv(L.ROOT / "results" / "saturation_law_wet_increment.csv", comment="#")
    committed = committed[committed.saturation == L.SATURATION].reset_index(drop=True)
    np.testing.assert_allclose(table.cohesion_Pa, committed.cohesion_Pa, rtol=1e-9)
    ratio = table.reduced_pressure / table.normal_stress_Pa
    np.testing.assert_allclose(ratio, ratio.iloc[0], rtol=0.05)
    assert set(table.normal_stress_Pa) == set(stresses)
    probes = {p.normal_stress_Pa for p in read_table(L.PROBE_TABLE)}
    assert not probes & set(stresses)  # the probes never enter the law's data
    assert max(probes) * ratio.iloc[0] < L.MOHR_COULOMB_REDUCED_PRESSURE
    with pytest.raises(ValueError, match="sigma = 50 Pa, I = 0.03, 0.1"):
        L.cohesion_vs_stress(runs, law, [*stresses, 50.0])
