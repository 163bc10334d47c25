"""Rheology presets (Eqs. 24-26, Table 3, mu(I)) and the command line's input checks."""
import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from isph_fenicsx.rheology import (Regularisation, RheologyError, bulk_density, parse_rheology,
                                   read_cohesion_curve)

TINY = Regularisation(gamma_dot_min=1e-12, p_min=1e-12, mu_max=1e12)
REPO = Path(__file__).resolve().parent.parent


def test_dry_preset_is_eq24_in_the_inertia_number():
    law = parse_rheology("paper-dry", 1e-3, 2660.0).with_regularisation(TINY)
    gamma_dot, p = 10.0, 1000.0
    inertia = gamma_dot * 1e-3 / np.sqrt(p / 2660.0)
    assert law.viscosity(gamma_dot, p) == pytest.approx(0.49 * inertia ** -0.936, rel=1e-12)


@pytest.mark.parametrize("name, a, b", [("paper-S10", 9e-4, 2.39), ("paper-S20", 4.2e-4, 2.58),
                                         ("paper-S30", 1.3e-4, 2.84), ("paper-saturated", 0.17, 0.85)])
def test_table3_presets_follow_eq25(name, a, b):
    law = parse_rheology(name).with_regularisation(TINY)
    inertia = np.array([1e-3, 8e-3, 5e-2])
    p = 500.0
    gamma_dot = inertia * np.sqrt(p / 2660.0) / 1e-3
    assert np.allclose(law.viscosity(gamma_dot, p), a * inertia ** -b, rtol=1e-12)


def test_wet_viscosity_ordering_at_small_inertia_matches_figure_13():
    """At I = 1e-3 Table 3 gives S30 > S20 > S10 > dry > saturated (the paper's Fig. 12/13 trend
    below S_crit reverses above it)."""
    p = 1000.0
    gamma_dot = 1e-3 * np.sqrt(p / 2660.0) / 1e-3
    mus = [parse_rheology(n).with_regularisation(TINY).viscosity(gamma_dot, p)
           for n in ("paper-S30", "paper-S20", "paper-S10", "paper-dry", "paper-saturated")]
    assert all(x > y for x, y in zip(mus, mus[1:]))


def test_mu_i_law_gives_friction_coefficient_times_pressure():
    law = parse_rheology("mu-i:0.38,0.64,0.28", 1e-3, 2500.0).with_regularisation(TINY)
    gamma_dot, p = 20.0, 300.0
    inertia = gamma_dot * 1e-3 / np.sqrt(p / 2500.0)
    friction = 0.38 + 0.26 / (0.28 / inertia + 1)
    assert law.viscosity(gamma_dot, p) * gamma_dot / p == pytest.approx(friction, rel=1e-12)


def test_regularisation_caps_static_zones_and_zero_pressure():
    law = parse_rheology("paper-S30")
    mu = law.viscosity(np.array([0.0, 1e-9]), np.array([0.0, -50.0]))
    assert np.all(np.isfinite(mu)) and np.all(mu == law.regularisation.mu_max)


def test_file_preset_carries_its_own_grain_scale(tmp_path):
    path = tmp_path / "fit.json"
    path.write_text(json.dumps({"A": 0.3, "B": 0.9, "grain_diameter_m": 2e-3,
                                "grain_density_kg_m3": 2500.0}))
    law = parse_rheology(f"file:{path}")
    assert (law.coefficients, law.grain_diameter_m, law.grain_density_kg_m3) == ((0.3, 0.9), 2e-3, 2500.0)
    path.write_text(json.dumps({"A": 0.3}))
    with pytest.raises(RheologyError, match="missing keys B"):
        parse_rheology(f"file:{path}")


def test_eq26_bulk_density_of_table1_sand():
    assert bulk_density(0.476, 2660.0, 0.0, 1000.0) == pytest.approx(0.524 * 2660.0)
    assert bulk_density(0.476, 2660.0, 0.2, 1000.0) == pytest.approx(0.524 * 2660.0 + 0.476 * 200.0)
    with pytest.raises(RheologyError):
        bulk_density(0.476, 2660.0, 1.2, 1000.0)


@pytest.mark.parametrize("args, message", [
    (["run", "--rheology", "paper-S40"], "unknown rheology 'paper-S40'"),
    (["run", "--slip-length", "-0.01"], "slip_length = -0.01"),
    (["run", "--rheology", "mu-i:0.3,0.6"], "three numbers"),
    (["run", "--case", "fig17", "--rheology", "mu-i:0.38,0.64,0.28"], "give its saturation"),
    (["run", "--cells-per-metre", "5"], "cells_per_metre = 5.0"),
    (["run", "--column", "0.2"], "'0.2' is not L,H"),
    (["run", "--column", "0.2,-0.1"], "-0.1 must be > 0"),
    (["run", "--trapezoid", "0.2,0.3,0.1"], "need base >= crest"),
    (["run", "--column", "0.2,0.1", "--trapezoid", "0.2,0.1,0.1"], "not allowed with"),
    (["run", "--column", "0.2,0.1", "--domain", "0.3,0.11"], "needs 0.012 m of air"),
    (["run", "--domain", "1,1"], "--domain applies to --column or --trapezoid only"),
    (["run", "--column", "0.2,0.1", "--material", "nope"], "unknown material 'nope'"),
    (["run", "--tensile-strength", "0"], "tensile_strength = 0.0 must be > 0"),
    (["run", "--tensile-strength", "100"], "applies to a cohesive law only"),
])
def test_cli_rejects_bad_input_with_status_2(args, message):
    proc = subprocess.run([sys.executable, "-m", "isph_fenicsx", *args], capture_output=True,
                          text=True, cwd=REPO, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"})
    assert proc.returncode == 2
    assert message in proc.stderr.strip().splitlines()[-1]


def test_cohesive_law_adds_its_cohesion_to_the_shear_stress():
    """tau = mu_eff |gamma_dot| = c + mu(I) p away from the regularisation bounds."""
    friction = parse_rheology("mu-i:0.36,0.9,0.75", 1e-3, 2660.0).with_regularisation(TINY)
    cohesive = parse_rheology("cohesive-mu-i:0.36,0.9,0.75,280", 1e-3, 2660.0).with_regularisation(TINY)
    gamma_dot, p = np.array([0.5, 5.0, 50.0]), np.array([200.0, 1000.0, 3000.0])
    tau = cohesive.viscosity(gamma_dot, p) * gamma_dot
    np.testing.assert_allclose(tau - friction.viscosity(gamma_dot, p) * gamma_dot, 280.0, rtol=1e-9)


def test_a_tensile_strength_takes_the_cohesion_away_linearly_in_tension():
    """Yield stress tau |gamma_dot| -> c + mu p_min where p < p_min (cohesion kept, the default);
    with sigma_t: c (1 + p / sigma_t) + mu p_min for -sigma_t < p < 0, mu p_min below; in
    compression the law unchanged. At a slow shear rate the friction is mu_s (I -> 0)."""
    c, sigma_t, p_min = 280.0, 700.0, 1e-9
    slow = np.full(5, 1e-9)
    p = np.array([-1400.0, -700.0, -350.0, 0.0, 500.0])
    kept = Regularisation(gamma_dot_min=1e-15, p_min=p_min, mu_max=1e30)
    cut = Regularisation(gamma_dot_min=1e-15, p_min=p_min, mu_max=1e30, tensile_strength=sigma_t)
    law = parse_rheology(f"cohesive-mu-i:0.36,0.9,0.75,{c}", 1e-3, 2660.0)
    tau_kept = law.with_regularisation(kept).viscosity(slow, p) * slow
    tau_cut = law.with_regularisation(cut).viscosity(slow, p) * slow
    mu_p = 0.36 * np.maximum(p, p_min)
    np.testing.assert_allclose(tau_kept, c + mu_p, rtol=1e-6)
    np.testing.assert_allclose(tau_cut, [0.0, 0.0, c / 2, c, c + 0.36 * 500.0], rtol=1e-6,
                               atol=1e-6)
    assert cut.describe()["tensile_strength"] == sigma_t
    assert "tensile_strength" not in kept.describe()  # as the records made before it say
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(RheologyError, match="tensile_strength"):
            Regularisation(tensile_strength=bad)
    for frictional in ("mu-i:0.36,0.9,0.75", "paper-dry"):  # nothing to lose in tension
        with pytest.raises(RheologyError, match="applies to a cohesive law only"):
            parse_rheology(frictional).with_regularisation(cut)


def test_a_cohesion_curve_sets_the_yield_stress_by_the_pressure(tmp_path):
    """Yield stress c(p) + mu_s p (slow shear): c(p) linear between the curve's points, held
    beyond them; a curve constant at c is the constant-c law; with a tensile strength the curve's
    cohesion is lost in tension as a constant one is. Bad curves, a curve on a frictional law and
    a curve file of another saturation are refused."""
    p_min, mu_s = 1e-9, 0.36
    slow = np.full(6, 1e-9)
    p = np.array([-50.0, 10.0, 30.0, 65.0, 100.0, 5000.0])
    reg = Regularisation(gamma_dot_min=1e-15, p_min=p_min, mu_max=1e30)
    law = parse_rheology(f"cohesive-mu-i:{mu_s},0.9,0.75,250", 1e-3, 2660.0).with_regularisation(reg)
    curved = replace(law, cohesion_curve=((30.0, 100.0), (100.0, 170.0), (500.0, 250.0)))
    tau = curved.viscosity(slow, p) * slow
    np.testing.assert_allclose(tau - mu_s * np.maximum(p, p_min),
                               [100.0, 100.0, 100.0, 135.0, 170.0, 250.0], rtol=1e-6)
    flat = replace(law, cohesion_curve=((30.0, 250.0), (500.0, 250.0)))
    gamma_dot, pressure = np.array([0.5, 5.0, 50.0]), np.array([20.0, 1000.0, 3000.0])
    np.testing.assert_allclose(flat.viscosity(gamma_dot, pressure),
                               law.viscosity(gamma_dot, pressure), rtol=1e-12)
    cut = replace(curved, regularisation=replace(reg, tensile_strength=100.0))
    assert cut.viscosity(slow[:1], [-50.0])[0] * slow[0] == pytest.approx(50.0, rel=1e-6)
    assert curved.describe()["cohesion_curve_Pa"] == [[30.0, 100.0], [100.0, 170.0], [500.0, 250.0]]
    assert "cohesion_curve_Pa" not in law.describe()  # as the records made before it say
    for bad in (((100.0, 1.0), (30.0, 2.0)), ((0.0, 1.0),), ((30.0, -1.0),), ((30.0, np.nan),), (),
                ((30.0, 1.0, 2.0),)):
        with pytest.raises(RheologyError, match="cohesion curve needs"):
            replace(law, cohesion_curve=bad)
    with pytest.raises(RheologyError, match="applies to a cohesive law only"):
        replace(parse_rheology("mu-i:0.36,0.9,0.75"), cohesion_curve=((30.0, 1.0),))
    curve_file = tmp_path / "cohesion_curve.json"
    curve_file.write_text(json.dumps({"saturation": 0.2, "cohesion_curve_Pa": [[30, 100], [500, 250]]}))
    assert read_cohesion_curve(curve_file, 0.2) == ((30.0, 100.0), (500.0, 250.0))
    for saturation in (0.1, None):
        with pytest.raises(RheologyError, match="measured at S = 0.2"):
            read_cohesion_curve(curve_file, saturation)
    with pytest.raises(RheologyError, match="does not exist"):
        read_cohesion_curve(tmp_path / "none.json", 0.2)
    curve_file.write_text(json.dumps({"saturation": 0.2}))
    with pytest.raises(RheologyError, match="no saturation and cohesion_curve_Pa"):
        read_cohesion_curve(curve_file, 0.2)


def test_law_of_the_saturation_from_the_project_file(tmp_path):
    """results/rheology.json (schema 2): the cohesion at S, linear between the pendular S it was
    fitted at; none dry; refused outside the fitted pendular range or without a saturation."""
    path = tmp_path / "rheology.json"
    path.write_text(json.dumps({
        "schema_version": 2, "kind": "cohesive-mu-i", "grain_diameter_m": 1e-3,
        "grain_density_kg_m3": 2660.0,
        "coefficients": {k: {"value": v} for k, v in (("mu_s", 0.36), ("mu_2", 0.9), ("I0", 0.75))},
        "cohesion_Pa": [{"saturation": 0.0, "cohesion_Pa": 0.0},
                        {"saturation": 0.1, "cohesion_Pa": 280.0},
                        {"saturation": 0.3, "cohesion_Pa": 260.0},
                        {"saturation": 0.5, "cohesion_Pa": 0.0}]}))
    law = parse_rheology(f"file:{path}", saturation=0.2)
    assert law.kind == "cohesive-mu-i" and law.coefficients[3] == pytest.approx(270.0)
    assert parse_rheology(f"file:{path}", saturation=0.0).coefficients[3] == 0.0
    for bad, why in ((0.05, "outside the saturations"), (None, "give the saturation")):
        with pytest.raises(RheologyError, match=why):
            parse_rheology(f"file:{path}", saturation=bad)


def test_a_column_below_the_stresses_its_law_was_measured_at_is_flagged(tmp_path):
    """A file's validity range of sigma: a column whose rho g H0 lies below it is flagged in its
    record (CollapseConfig.describe), one above its lower end is not; a law without a range
    never is."""
    from isph_fenicsx import cases
    from isph_fenicsx.geometry import rectangle_column
    path = tmp_path / "rheology.json"
    path.write_text(json.dumps({
        "schema_version": 2, "kind": "cohesive-mu-i", "grain_diameter_m": 1e-3,
        "grain_density_kg_m3": 2660.0, "validity": {"normal_stress_Pa": [1000.0, 10000.0]},
        "coefficients": {k: {"value": v} for k, v in (("mu_s", 0.36), ("mu_2", 0.9), ("I0", 0.75))},
        "cohesion_Pa": [{"saturation": 0.1, "cohesion_Pa": 250.0},
                        {"saturation": 0.3, "cohesion_Pa": 250.0}]}))
    law = parse_rheology(f"file:{path}", saturation=0.2)
    assert law.normal_stresses_Pa == (1000.0, 10000.0)
    assert law.extrapolation(999.0) and "999 Pa" in law.extrapolation(999.0)
    assert law.extrapolation(1000.0) is None
    low = cases.shape_config(rectangle_column(0.04, 0.02), f"file:{path}", "table1_sand", 0.2,
                             cells_per_metre=100.0, t_end=0.1)
    tall = cases.shape_config(rectangle_column(0.04, 0.12), f"file:{path}", "table1_sand", 0.2,
                              cells_per_metre=100.0, t_end=0.1)
    assert low.granular_density * 9.81 * 0.02 < 1000.0 < tall.granular_density * 9.81 * 0.12
    assert "extrapolated" in low.describe()["law_extrapolated"]
    assert tall.describe()["law_extrapolated"] is None
    assert parse_rheology("mu-i:0.36,0.9,0.75").extrapolation(1.0) is None


def test_a_column_of_a_material_file_takes_its_grains_and_eq26():
    """--column/--trapezoid (cases.shape_config): the material's grain scale in I, its bulk
    density by Eq. (26) at the saturation, and a box with air above at any resolution."""
    from base.materials import GrainMaterial
    from isph_fenicsx import cases
    from isph_fenicsx.geometry import trapezoid_column
    sand = GrainMaterial.load("table1_sand")
    config = cases.shape_config(trapezoid_column(0.1, 0.05, 0.08), "mu-i:0.36,0.9,0.75",
                                "table1_sand", 0.2, cells_per_metre=40.0, t_end=0.1)
    assert config.rheology.grain_diameter_m == sand.particle_diameter_m
    assert config.granular_density == pytest.approx(
        (1 - sand.porosity) * sand.particle_density_kg_m3 + sand.porosity * 0.2 * 1000.0)
    assert config.domain.length == pytest.approx(0.4)
    assert config.domain.height >= 0.08 + 4 / 40.0 - 1e-12  # four cells of air at h = 2.5 cm
    config.validate()
