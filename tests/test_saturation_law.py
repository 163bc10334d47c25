"""The saturation-law fits: known coefficients recovered from synthetic data with the stated
coverage, cross-validation that prefers the law the data came from, seed-scatter errors."""
import numpy as np
import pandas as pd
import pytest

from postprocess import saturation_law as law

TRUE = {"mu_s": 0.36, "mu_2": 0.95, "I0": 0.3, "k": 0.6}
FORM = {form.name: form for form in law.FORMS}


def synthetic_points(rng, noise=0.01, form="rumpf_cohesion"):
    """Points on the campaign's grid; the Rumpf stress grows with S as the bridges' does."""
    grid = [(S, sigma, I) for S in (0.0, 0.01, 0.05, 0.1, 0.3) for sigma in (300.0, 1e3, 3e3, 1e4)
            for I in (3e-3, 1e-2, 3e-2, 0.1, 0.3)]
    points = pd.DataFrame(grid, columns=law.POINT)
    points["rumpf_stress_Pa"] = np.where(points.saturation > 0, 300.0 + 500.0 * points.saturation, 0.0)
    exact = FORM[form].model(points, *list(TRUE.values())[:len(FORM[form].params)])
    points["error"] = noise * exact
    points["friction_coefficient"] = exact + rng.normal(0.0, 1.0, len(points)) * points.error
    return points


@pytest.mark.parametrize("form", ["rumpf_cohesion", "effective_stress", "contact_effective_stress"])
def test_a_fit_recovers_known_coefficients_with_the_stated_coverage(form):
    rng = np.random.default_rng(1)
    truth = dict(zip(FORM[form].params, TRUE.values()))
    trials, inside = 60, {name: 0 for name in truth}
    for _ in range(trials):
        fit = law.fit_form(FORM[form], synthetic_points(rng, form=form))[None]
        for name, value in truth.items():
            inside[name] += fit.contains(name, value)
    for name, hits in inside.items():  # 95 % intervals: 57 of 60 expected, 51 is 3 sigma below
        assert hits >= 51, f"{form} {name}: {hits} of {trials} intervals hold the true value"


def test_cross_validation_prefers_the_law_the_data_came_from():
    points = synthetic_points(np.random.default_rng(2), noise=0.02)
    ranked = law.ranking(law.cross_validate(law.FORMS, points))
    assert ranked.form.iloc[0] == "rumpf_cohesion"
    worst = ranked.set_index("form").common_out_of_sample_rms_log_error
    assert worst["mu_i"] > 3 * worst["rumpf_cohesion"]  # a cohesion seen as friction fails elsewhere


def test_the_forms_are_ranked_on_the_points_all_of_them_predict():
    """A saturation run at one normal stress only is predicted by the one-law forms, not by the
    per-S ones: the ranking compares every form on the same points."""
    points = synthetic_points(np.random.default_rng(5), noise=0.02)
    lone = points[points.saturation > 0].iloc[[0]].assign(saturation=0.15)
    points = pd.concat([points, lone], ignore_index=True)
    cv = law.cross_validate(law.FORMS, points)
    ranked = law.ranking(cv).set_index("form")
    assert ranked.loc["cohesive", "not_predicted"] == 1 and ranked.loc["rumpf_cohesion", "not_predicted"] == 0
    assert (ranked.common_points == len(points) - 1).all()
    assert ranked.loc["rumpf_cohesion", "points"] == len(points)


def test_a_cohesive_fit_needs_two_normal_stresses():
    points = synthetic_points(np.random.default_rng(3))
    one_stress = points[points.normal_stress_Pa == 1e3]
    assert law.fit_form(FORM["cohesive"], one_stress) == {}
    assert set(law.fit_form(FORM["cohesive"], points)) == set(points.saturation.unique())


def test_without_bridges_the_cohesive_forms_reduce_to_mu_i():
    points = synthetic_points(np.random.default_rng(4))
    dry = points[points.saturation == 0]
    mu_i = FORM["mu_i"].model(dry, TRUE["mu_s"], TRUE["mu_2"], TRUE["I0"])
    for name in ("rumpf_cohesion", "effective_stress", "contact_effective_stress"):
        np.testing.assert_allclose(FORM[name].model(dry, *TRUE.values()), mu_i, rtol=1e-12)


def test_points_carry_the_seed_scatter():
    runs = pd.DataFrame({
        "saturation": [0.1] * 3 + [0.2], "normal_stress_Pa": 1e3, "inertia_number": 0.01,
        "friction_coefficient": [0.60, 0.64, 0.68, 0.70],
        "friction_coefficient_stderr": [0.01] * 4, "rumpf_stress_Pa": 400.0,
        "bridge_coordination": 8.0, "packing_fraction": 0.58, "capillary_force_N": 3e-4,
        "rupture_distance_m": 3e-4, "shear_rate_1_s": 6.0})
    points, factor = law.campaign_points(runs)
    assert factor == pytest.approx(0.04 / 0.01)  # seed std 0.04 against run errors of 0.01
    three, one = points.iloc[0], points.iloc[1]
    assert three.seeds == 3 and three.error == pytest.approx(0.04 / np.sqrt(3))
    assert one.seeds == 1 and one.error == pytest.approx(0.01 * factor)


def test_the_stress_split_of_contacts_obeying_the_dry_law_under_the_contact_pressure():
    """Points built as Badetti et al.'s split: sigma_cont = sigma + sigma_R, the contacts at the
    dry mu(I_c), the bridges' shear 0.1 sigma_R: the split recovers exactly these ratios."""
    points = synthetic_points(np.random.default_rng(5), noise=1e-3, form="mu_i")
    s_r = points.rumpf_stress_Pa
    points["contact_normal_stress_Pa"] = points.normal_stress_Pa + s_r
    contact_inertia = points.inertia_number * np.sqrt(points.normal_stress_Pa
                                                      / points.contact_normal_stress_Pa)
    dry = law.friction_law(contact_inertia, TRUE["mu_s"], TRUE["mu_2"], TRUE["I0"])
    points["contact_shear_stress_Pa"] = dry * points.contact_normal_stress_Pa
    points["capillary_normal_stress_Pa"] = -s_r
    points["capillary_shear_stress_Pa"] = 0.1 * s_r
    split = law.stress_split(points)
    assert len(split) == (points.saturation > 0).sum()
    np.testing.assert_allclose(split.capillary_normal_stress_over_rumpf, 1.0, rtol=1e-12)
    np.testing.assert_allclose(split.capillary_shear_stress_over_rumpf, 0.1, rtol=1e-12)
    # the dry mu(I) is fitted on the noisy dry points: the ratio is 1 within that fit's error
    np.testing.assert_allclose(split.contact_friction_ratio_to_dry, 1.0, atol=5e-3)


def test_the_claims_are_read_at_each_normal_stress_from_the_points():
    """A cohesion c = k sigma_R adds a wet increment that falls as 1 / sigma: at 1 kPa the wet
    viscosity is well above the dry one; at 1e6 Pa (an increment of 3e-4, below the 1 %
    errors) it is not, so the same claim holds at one stress and not at the other."""
    points = synthetic_points(np.random.default_rng(5), noise=0.0)
    points = pd.concat([points[points.normal_stress_Pa == 1e3],
                        points[points.normal_stress_Pa == 1e4].assign(normal_stress_Pa=1e6)])
    points = points.assign(
        friction_coefficient=FORM["rumpf_cohesion"].model(points, *TRUE.values()),
        shear_rate_1_s=points.inertia_number * np.sqrt(points.normal_stress_Pa / 2660.0) / 1e-3)
    points["error"] = 0.01 * points.friction_coefficient
    table = law.claims_markdown(points)
    dry = points[(points.saturation == 0) & (points.normal_stress_Pa == 1e3)
                 & (points.inertia_number == 1e-2)].iloc[0]
    viscosity = dry.friction_coefficient * 1e3 / dry.shear_rate_1_s  # tau / gamma_dot, Pa s
    assert f"I = 0.01: dry {viscosity:.3g} +- {0.01 * viscosity:.2g};" in table
    assert "by construction" in table
    assert "| below S_crit, wet viscosity exceeds dry (sigma = 1 kPa) | holds |" in table
    assert "| below S_crit, wet viscosity exceeds dry (sigma = 1000 kPa) | does not hold |" in table
    assert "above S_crit, viscosity drops below the dry one (sigma = 1 kPa) | not checked" in table


def test_a_stress_independent_cohesion_is_the_same_cohesion_at_every_stress():
    """tau = mu(I) sigma + k sigma_R: the wet increment over dry is k sigma_R / sigma, so the
    cohesion read from it, increment x sigma, is k sigma_R at every stress."""
    points = synthetic_points(np.random.default_rng(6), noise=0.0)
    points["friction_coefficient"] = FORM["rumpf_cohesion"].model(points, *TRUE.values())
    increment = law.wet_increment(points)
    assert len(increment) == (points.saturation > 0).sum()
    np.testing.assert_allclose(increment.cohesion_Pa, TRUE["k"] * increment.rumpf_stress_Pa)
    np.testing.assert_allclose(increment.wet_increment * increment.normal_stress_Pa,
                               increment.cohesion_Pa)


def test_the_validity_domain_gives_the_reduced_pressure_of_the_pendular_points():
    """P* = sigma d^2 / F_cap: at 3e-4 N, d = 1 mm, 300 Pa is P* = 1 and 10 kPa P* = 33.3."""
    points = synthetic_points(np.random.default_rng(6))
    points["capillary_force_N"] = np.where(points.saturation > 0, 3e-4, 0.0)
    domain = law.validity(points)
    assert domain["normal_stress_Pa"] == [300.0, 1e4]
    assert domain["reduced_pressure"] == pytest.approx([1.0, 100.0 / 3.0])
    dry = law.validity(points[points.saturation == 0])
    assert "reduced_pressure" not in dry


def test_the_law_is_fitted_on_its_mohr_coulomb_domain_and_says_how_far_off_it_is_outside():
    """Wet points at P* < 2 (300 Pa with F_cap = 3e-4 N, d = 1 mm: P* = 1) are left out of the
    fit, dry points at every stress kept; a cohesion halved there shows as a positive log error."""
    points = synthetic_points(np.random.default_rng(7), noise=1e-3)
    points["capillary_force_N"] = np.where(points.saturation > 0, 3e-4, 0.0)
    domain = law.law_domain(points)
    low = (points.normal_stress_Pa == 300.0) & (points.saturation > 0)
    assert set(domain.index) == set(points.index[~low])
    weak = points.copy()
    half = 0.5 * TRUE["k"] * weak.rumpf_stress_Pa / weak.normal_stress_Pa
    weak.loc[low, "friction_coefficient"] -= half[low]
    fits = law.fit_form(law.LAW, law.law_domain(weak))
    assert fits[None].contains("k", TRUE["k"])
    outside = law._outside_error(fits, weak[low])
    expected = np.log(weak.friction_coefficient[low] + half[low]) - np.log(weak.friction_coefficient[low])
    assert outside["points"] == low.sum()
    assert outside["mean_log_error"] == pytest.approx(expected.mean(), rel=0.05)


class _Closure:
    def to_dict(self):
        return {"form": "test"}


def test_the_record_of_the_law_rests_on_its_domain_and_ranks_on_it_alone():
    """law_record as main() calls it: fitted on the domain (its validity starts at P* >= 2),
    the points outside counted, the ranking taken from the domain's CV rows only."""
    points = synthetic_points(np.random.default_rng(8), noise=1e-3)
    points["capillary_force_N"] = np.where(points.saturation > 0, 3e-4, 0.0)
    domain = law.law_domain(points)
    cv = law.cross_validate([law.LAW], domain).assign(domain=law.DOMAIN_NAME)
    record = law.law_record(domain, _Closure(), cv, points.drop(domain.index))
    assert record["validity"]["reduced_pressure"][0] >= law.MOHR_COULOMB_REDUCED_PRESSURE
    assert record["outside_domain"]["points"] == len(points) - len(domain) > 0
    assert record["coefficients"]["k"]["ci95"][0] <= TRUE["k"] <= record["coefficients"]["k"]["ci95"][1]
    assert [r["form"] for r in record["ranking"]] == ["rumpf_cohesion"]
    assert record["ranking"][0]["points"] == len(domain)


def test_a_point_without_a_recorded_capillary_force_is_an_error():
    points = synthetic_points(np.random.default_rng(9))
    points["capillary_force_N"] = np.where(points.saturation > 0, 3e-4, 0.0)
    points.loc[points.index[0], "capillary_force_N"] = np.nan
    with pytest.raises(ValueError, match="capillary_force_N"):
        law.law_domain(points)


def test_the_reduced_pressure_is_the_inverse_cohesion_number_and_infinite_without_bridges():
    from base.dimensionless import cohesion_number, reduced_pressure
    assert reduced_pressure(3e-4, 1e3, 1e-3) == pytest.approx(1.0 / cohesion_number(3e-4, 1e3, 1e-3))
    assert reduced_pressure(0.0, 1e3, 1e-3) == np.inf
