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
    assert not list(tmp_path.iterdir())


def test_the_probes_lie_below_the_laws_domain_and_outside_its_data():
    """The probe table's stresses are none of the campaign's (whose runs alone make the law) and
    every one is below P* = 2 at the probes' saturation."""
    from base.run_params import read_table
    from postprocess.saturation_law import campaign_stresses
    probes = read_table(L.PROBE_TABLE)
    assert not {p.normal_stress_Pa for p in probes} & set(campaign_stresses())
    assert {p.saturation for p in probes} == {0.0, L.SATURATION}
    assert max(p.normal_stress_Pa for p in probes) * 1e-6 / 2.8e-4 < 2.0  # d^2 / F_cap at S = 20 %
