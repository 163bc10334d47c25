"""The claim checks say 'holds' only when the numbers show it beyond two standard errors."""
import pandas as pd

from postprocess import claims


def frame(rows):
    return pd.DataFrame([dict(saturation=s, inertia_number=i, normal_stress_Pa=1000.0,
                              apparent_viscosity_Pa_s=mu, apparent_viscosity_stderr_Pa_s=e)
                         for s, i, mu, e in rows])


PAPER_LIKE = frame([(0.0, 0.01, 40, 1), (0.1, 0.01, 60, 1), (0.2, 0.01, 80, 1), (0.5, 0.01, 20, 1),
                    (0.0, 0.1, 5, 0.2), (0.1, 0.1, 6, 0.2), (0.2, 0.1, 7, 0.2), (0.5, 0.1, 4, 0.2)])


def test_paper_like_data_satisfies_the_claims():
    assert claims.dry_viscosity_falls_with_rate(PAPER_LIKE).verdict == "holds"
    assert claims.wet_above_dry(PAPER_LIKE).verdict == "holds"
    assert claims.wet_rises_with_saturation(PAPER_LIKE).verdict == "holds"
    assert claims.saturated_below_dry(PAPER_LIKE).verdict == "holds"
    assert claims.spread_shrinks_with_inertia(PAPER_LIKE).verdict == "holds"


def test_differences_within_errors_do_not_count():
    noisy = frame([(0.0, 0.01, 40, 5), (0.1, 0.01, 45, 5), (0.2, 0.01, 50, 5)])
    assert claims.wet_above_dry(noisy).verdict == "does not hold"
    assert claims.wet_rises_with_saturation(noisy).verdict == "does not hold"


def test_falling_wet_viscosity_breaks_the_claim():
    falling = frame([(0.0, 0.01, 40, 1), (0.1, 0.01, 80, 1), (0.2, 0.01, 60, 1)])
    assert claims.wet_above_dry(falling).verdict == "holds"
    claim = claims.wet_rises_with_saturation(falling)
    assert claim.verdict == "does not hold" and "Broken by: S = 20 % at I = 0.01" in claim.evidence


def test_missing_runs_are_not_checked():
    one_wet = frame([(0.0, 0.01, 40, 1), (0.1, 0.01, 60, 1)])
    assert claims.wet_rises_with_saturation(one_wet).verdict == "not checked"
    assert claims.saturated_below_dry(frame([(0.0, 0.01, 40, 1)])).verdict == "not checked"
    text = claims.markdown([claims.saturated_below_dry(PAPER_LIKE)], "t")
    assert "| above S_crit" in text and "holds" in text


def test_viscosity_rising_with_stress_is_compared_at_equal_shear_rate():
    rows = []
    for sigma, scale in ((1000.0, 1.0), (4000.0, 3.0)):
        for rate in (1.0, 3.0, 10.0):
            rows.append(dict(saturation=0.0, normal_stress_Pa=sigma, shear_rate_1_s=rate,
                             inertia_number=rate / 613 / (sigma / 1000) ** 0.5,
                             apparent_viscosity_Pa_s=scale * 100 / rate,
                             apparent_viscosity_stderr_Pa_s=2.0))
    claim = claims.dry_viscosity_rises_with_stress(pd.DataFrame(rows))
    assert claim.verdict == "holds" and "4 kPa" in claim.evidence
    flipped = pd.DataFrame(rows).assign(normal_stress_Pa=lambda f: 5000.0 - f.normal_stress_Pa)
    assert claims.dry_viscosity_rises_with_stress(flipped).verdict == "does not hold"


def test_spread_compares_the_saturations_every_inertia_number_has():
    # an extra saturation at I = 0.01 alone must not widen that I's spread
    extra = pd.concat([PAPER_LIKE, frame([(0.05, 0.01, 400, 1)])])
    claim = claims.spread_shrinks_with_inertia(extra)
    assert claim.verdict == "holds" and "S = 0, 10, 20, 50 %" in claim.evidence
    assert claims.spread_shrinks_with_inertia(extra, sigma=10000.0).verdict == "not checked"


def test_per_seed_verdicts_differ_when_one_seed_flows_otherwise():
    seed1 = frame([(0.0, 0.005, 200, 4), (0.1, 0.005, 54, 6), (0.2, 0.005, 313, 6)])
    seed2 = frame([(0.0, 0.005, 196, 5), (0.1, 0.005, 326, 8), (0.2, 0.005, 340, 6)])
    seed1["seed"], seed2["seed"] = 1, 2
    verdicts = {c.text: c.verdict for c in claims.per_seed(pd.concat([seed1, seed2]))}
    above = "below S_crit, wet viscosity exceeds dry (sigma = 1 kPa)"
    rises = "below S_crit, wet viscosity rises with S (sigma = 1 kPa)"
    assert verdicts[f"seed 1: {above}"] == "does not hold"
    assert verdicts[f"seed 2: {above}"] == "holds"
    # 340 +- 6 against 326 +- 8 is within two combined errors: not a rise
    assert verdicts[f"seed 2: {rises}"] == "does not hold"
    assert verdicts[f"seed 1: {rises}"] == "holds"
