"""The DEM column collapse as a continuum collapse (isph_fenicsx.dem_comparison): the same column,
the same grains' bulk density and weight (net of buoyancy when saturated), a no-slip bed, the
law of the rheology file at the run's saturation, and the cohesion number c / (rho g H0)."""
import json
import math
import subprocess
from dataclasses import replace

import numpy as np
import pytest

from base.runout import COMMON_FRONT_THICKNESS_D
from isph_fenicsx import cases, dem_comparison as D
from isph_fenicsx.geometry import trapezoid_column
from isph_fenicsx.campaign import dem_comparison_cases
from tests.conftest import ROOT

MATERIAL = {"particle_radius_m": 5e-4, "particle_density_kg_m3": 2660.0,
            "water_density_kg_m3": 1000.0, "gravity_m_s2": 9.81}
LAW = {"schema_version": 2, "kind": "cohesive-mu-i", "grain_diameter_m": 1e-3,
       "grain_density_kg_m3": 2660.0,
       "coefficients": {"mu_s": {"value": 0.37}, "mu_2": {"value": 0.7}, "I0": {"value": 0.3}},
       "cohesion_Pa": [{"saturation": 0.0, "cohesion_Pa": 0.0},
                       {"saturation": 0.1, "cohesion_Pa": 200.0},
                       {"saturation": 0.3, "cohesion_Pa": 300.0},
                       {"saturation": 0.5, "cohesion_Pa": 0.0}]}


def dem_run(folder, saturation=0.1, aspect_ratio=0.5, packing=0.6, **params):
    L0 = 0.04
    folder.mkdir(parents=True)
    (folder / "params.json").write_text(json.dumps(
        {"saturation": saturation, "bed_end_m": 0.16, "material_values": MATERIAL, **params}))
    (folder / "summary.json").write_text(json.dumps(
        {"run_id": folder.name, "saturation": saturation, "aspect_ratio": aspect_ratio,
         "column_length_m": L0, "column_height_m": aspect_ratio * L0, "packing_fraction": packing,
         "time_scale_s": math.sqrt(aspect_ratio * L0 / 9.81), "runout": 0.8, "height_ratio": 0.9,
         "at_rest": True}))
    (folder / "timeseries.csv").write_text("step,time_s,time_tau,runout\n1,0,0,0\n2,0.2,4.4,0.8\n")
    (folder / "free_surface.csv").write_text("step,time_s,x_m,thickness_m,top_m,grains\n"
                                             "2,0.2,0.001,0.01,0.01,9\n2,0.2,0.003,0,0,0\n")
    return folder


@pytest.fixture
def law_file(tmp_path):
    path = tmp_path / "rheology.json"
    path.write_text(json.dumps(LAW))
    return path


def test_a_wet_dem_column_becomes_the_same_cohesive_column(tmp_path, law_file):
    dem = D.DemCollapse.read(dem_run(tmp_path / "wet", saturation=0.2))
    config = D.continuum_config(dem, law_file)
    L0, H0 = 0.04, 0.02
    assert config.shape.toe == pytest.approx(L0) and config.shape.height == pytest.approx(H0)
    assert config.granular_density == pytest.approx(0.6 * 2660.0)   # phi0 rho_p, no water mass
    assert config.gravity == 9.81
    assert config.slip_length * config.cells_per_metre == pytest.approx(cases.NO_SLIP_CELLS)
    assert cases.NO_SLIP_CELLS < 1e-2  # a slip length far below the cell: no slip
    assert config.cells_per_metre * H0 == pytest.approx(D.MIN_CELLS_PER_HEIGHT)  # cells of 1 d
    assert config.domain.length == 0.16 and config.t_end == pytest.approx(0.2)
    assert config.rheology.kind == "cohesive-mu-i"
    assert config.rheology.coefficients == pytest.approx((0.37, 0.7, 0.3, 250.0))  # c(0.2) linear
    assert D.cohesion_number(config, H0) == pytest.approx(250.0 / (0.6 * 2660.0 * 9.81 * H0))


@pytest.mark.parametrize("aspect_ratio, cells_over_height, cell_diameters",
                         [(0.5, 20, 1.0), (1.0, 20, 2.0), (2.0, 40, 2.0), (4.0, 80, 2.0)])
def test_the_mesh_resolves_the_common_fronts_at_every_aspect_ratio(
        tmp_path, law_file, aspect_ratio, cells_over_height, cell_diameters):
    """At least 20 cells over H0, and no cell thicker than the thickest common-front
    thickness (2 d): a taller column of the same grains gets more cells, not coarser ones."""
    dem = D.DemCollapse.read(dem_run(tmp_path / "run", saturation=0.0, aspect_ratio=aspect_ratio))
    config = D.continuum_config(dem, law_file)
    d = dem.grain_diameter_m
    assert config.cells_per_metre * dem.column_height_m == pytest.approx(cells_over_height)
    assert 1.0 / (config.cells_per_metre * d) == pytest.approx(cell_diameters)
    assert 1.0 / (config.cells_per_metre * d) <= max(COMMON_FRONT_THICKNESS_D)
    override = D.continuum_config(dem, law_file, cells_per_height=30)
    assert override.cells_per_metre * dem.column_height_m == pytest.approx(30)


def test_a_dem_trapezoid_becomes_the_same_trapezoid(tmp_path, law_file):
    folder = dem_run(tmp_path / "fig17", saturation=0.0)
    summary = json.loads((folder / "summary.json").read_text())
    (folder / "summary.json").write_text(json.dumps({**summary, "crest_length_m": 0.02}))
    dem = D.DemCollapse.read(folder)
    shape = D.continuum_config(dem, law_file).shape
    assert shape.toe == pytest.approx(0.04) and shape.height == pytest.approx(0.02)
    assert shape.area == pytest.approx(0.5 * (0.04 + 0.02) * 0.02)  # the summary's crest
    rectangle = D.continuum_config(D.DemCollapse.read(dem_run(tmp_path / "rect")), law_file)
    assert rectangle.shape.area == pytest.approx(0.04 * 0.02)


def test_dry_has_no_cohesion_and_saturated_grains_weigh_less(tmp_path, law_file):
    dry = D.continuum_config(D.DemCollapse.read(dem_run(tmp_path / "dry", saturation=0.0)), law_file)
    assert dry.rheology.coefficients[3] == 0.0 and D.cohesion_number(dry, 0.02) == 0.0
    saturated = D.DemCollapse.read(dem_run(tmp_path / "sat", saturation=1.0))
    config = D.continuum_config(saturated, law_file)
    assert config.gravity == pytest.approx(9.81 * (1.0 - 1000.0 / 2660.0))  # Eq. 22 per grain
    assert config.granular_density == pytest.approx(0.6 * 2660.0)           # inertia unchanged
    assert config.rheology.coefficients[3] == 0.0


def test_an_unfinished_dem_run_is_refused(tmp_path, law_file):
    folder = dem_run(tmp_path / "runs" / "a", saturation=0.0)
    (folder / "summary.json").unlink()
    with pytest.raises(D.DemRunError, match="no finished DEM collapse"):
        dem_comparison_cases(tmp_path / "runs", law_file)
    with pytest.raises(D.DemRunError, match="not a finished DEM collapse"):
        D.DemCollapse.read(folder)
    finished = dem_run(tmp_path / "runs" / "b", saturation=0.0)
    (finished / "free_surface.csv").unlink()
    with pytest.raises(D.DemRunError, match="no free_surface.csv"):
        D.DemCollapse.read(finished)


def test_two_runs_of_one_column_are_refused_until_one_is_kept(tmp_path, law_file):
    """The same column run with the engines and with the compiled law is one column: the
    comparison does not count it twice (and says which folders to choose from)."""
    dem_run(tmp_path / "runs" / "a1_S0.2", saturation=0.2, run_id="")
    dem_run(tmp_path / "runs" / "a1_S0.2_plugin", saturation=0.2, wet_law="plugin",
            run_id="", out_dir="elsewhere")
    with pytest.raises(D.DemRunError, match="a1_S0.2 and a1_S0.2_plugin are runs of one column"):
        dem_comparison_cases(tmp_path / "runs", law_file)
    dem_run(tmp_path / "other" / "a1_S0.2_plugin", saturation=0.2, wet_law="plugin")
    (only,) = dem_comparison_cases(tmp_path / "other", law_file)
    assert only[1].wet_law == "plugin"


def test_the_command_line_names_an_empty_dem_folder_in_one_line(tmp_path):
    proc = subprocess.run(["/usr/bin/python3", "-m", "isph_fenicsx", "sim-dem-comparison",
                           "--dem-runs", str(tmp_path)], cwd=ROOT, capture_output=True, text=True,
                          env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}, timeout=300)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.strip() == f"isph_fenicsx: error: no finished DEM collapse in {tmp_path} (make sim-collapse-dem)"


def test_the_common_front_of_a_wedge_is_where_it_is_as_thick_as_the_threshold():
    x = np.linspace(0.0, 0.1, 101)
    wedge = np.maximum(0.02 * (1.0 - x / 0.08), 0.0)     # 2 cm at the wall, 0 at x = 8 cm
    for threshold in (1e-3, 2e-3, 5e-3):
        assert D.profile_front(x, wedge, threshold) == pytest.approx(0.08 * (1 - threshold / 0.02))
    assert math.isnan(D.profile_front(x, wedge, 0.03))    # nowhere as thick as h*
    short = np.where(x < 0.005, 0.0, wedge)               # a contour short of the back wall
    assert D.profile_front(x, short, 2e-3) == pytest.approx(0.08 * (1 - 2e-3 / 0.02))
    assert D.profile_front(x, np.full_like(x, 0.01), 1e-3) == 0.1  # never thinner: the last x


def test_the_common_fronts_agree_for_the_same_profiles_in_both_codes(tmp_path, law_file):
    """A trapezoid (base 4 cm, crest and height 2 cm) that ends as a wedge to 7 cm, as a DEM
    profile and as a continuum contour: both codes give the advance of each h* front over its
    start on the face, x = 4 cm - h*."""
    folder = dem_run(tmp_path / "dry", saturation=0.0)
    shape = trapezoid_column(0.04, 0.02, 0.02)
    bins = np.arange(0.001, 0.16, 0.002)
    wedge = lambda x: np.maximum(0.02 * (1.0 - x / 0.07), 0.0)
    (folder / "free_surface.csv").write_text("step,time_s,x_m,thickness_m,top_m,grains\n" + "".join(
        f"{step},0,{x:.6g},{h:.6g},{h:.6g},1\n" for step, profile in
        ((1, shape.surface_height(bins)), (2, wedge(bins))) for x, h in zip(bins, profile)))
    dem = D.DemCollapse.read(folder)
    xs = np.linspace(0.0, 0.07, 71)
    contour = np.array([[[x0, wedge(x0)], [x1, wedge(x1)]] for x0, x1 in zip(xs[:-1], xs[1:])])
    row = D.common_fronts(dem, contour, shape)
    for n in COMMON_FRONT_THICKNESS_D:
        h = n * 1e-3
        expected = (0.07 * (1 - h / 0.02) - (0.04 - h)) / 0.04
        assert row[f"dem_runout_h{n}d"] == pytest.approx(expected, rel=1e-3)
        assert row[f"continuum_runout_h{n}d"] == pytest.approx(expected, rel=1e-3)
    at_rest = D.common_fronts(dem, np.array([[[0.0, 0.02], [0.02, 0.02]], [[0.02, 0.02], [0.04, 0.0]]]),
                              shape)
    assert at_rest["continuum_runout_h1d"] == pytest.approx(0.0, abs=1e-9)  # did not move


def test_the_collapsed_area_is_the_area_the_material_moved_into(tmp_path):
    """A step h0 = 1 cm to x = 4 cm that ends as a wedge: the area gained past the step."""
    folder = dem_run(tmp_path / "dry", saturation=0.0)
    x = np.arange(0.001, 0.16, 0.002)
    h0 = np.where(x < 0.04, 0.01, 0.0)
    h1 = np.maximum(0.012 * (1 - x / 0.08), 0.0)  # not the same area: the gain is all counted
    (folder / "free_surface.csv").write_text("step,time_s,x_m,thickness_m,top_m,grains\n" + "".join(
        f"{step},0,{xi:.6g},{hi:.6g},0,1\n" for step, h in ((1, h0), (2, h1)) for xi, hi in zip(x, h)))
    gained = 0.5 * 0.04 * 0.006 + 0.5 * 0.04 / 3 * 0.002  # past x = 4 cm, and above 1 cm to 4/3 cm
    assert D.dem_collapsed_area(D.DemCollapse.read(folder)) == pytest.approx(gained, rel=0.05)


def test_the_fig17_rows_are_the_trapezoids_in_metres():
    row = {"column_length_m": 0.04, "crest_length_m": 0.02, "column_height_m": 0.02,
           "grain_diameter_m": 1e-3, "cells_per_metre": 500.0, "run_id": "t", "dem_runout": 0.5,
           "continuum_runout": 0.25, "dem_collapsed_area_m2": 2e-4, "continuum_collapsed_area_m2": 1e-4,
           **{f"{side}_runout_h{n}d": 0.1 * n for side in ("dem", "continuum")
              for n in COMMON_FRONT_THICKNESS_D}}
    rows = [{**row, "saturation": s, "run_id": f"t{s}"} for s in (0.2, 0.0, 1.0)]
    rows.append({**row, "crest_length_m": 0.04, "saturation": 0.1})  # a rectangle: not Fig. 17
    dem = D.fig17_rows(rows, "dem")
    assert [r["case"] for r in dem] == ["dry", "S20", "saturated"]
    assert dem[0]["runout_m"] == pytest.approx(0.02) and dem[0]["resolution_m"] == 1e-3
    continuum = D.fig17_rows(rows, "continuum")
    assert continuum[0]["runout_m"] == pytest.approx(0.01) and continuum[0]["resolution_m"] == 2e-3
    assert continuum[0]["collapsed_area_m2"] == 1e-4


def test_a_frictionless_face_stands_between_two_and_four_c_over_rho_g(tmp_path, law_file):
    """Without friction (mu_s = 0, tan(pi/4) = 1) the vertical-cut bounds are 2 c / (rho g)
    (the tension crack) and 4 c / (rho g) (Culmann); friction raises both by
    tan(pi/4 + phi/2) / cos(phi), phi = asin(mu_s) (the law's Mohr-Coulomb angle in plane
    strain); a law of mu_s >= 1 stands at any height; no cohesion, no standing face."""
    wet = D.continuum_config(D.DemCollapse.read(dem_run(tmp_path / "wet", saturation=0.2)),
                             law_file)
    weight = wet.granular_density * wet.gravity
    frictionless = replace(wet, rheology=replace(wet.rheology, coefficients=(0.0, 0.7, 0.3, 250.0)))
    assert D.standing_face_heights(frictionless) == pytest.approx((500.0 / weight, 1000.0 / weight))
    low, high = D.standing_face_heights(wet)
    # the Drucker-Prager law's Mohr-Coulomb bounds in closed form: tan(pi/4 + phi/2) / cos(phi)
    # = 1 / (1 - sin(phi)) with sin(phi) = mu_s
    assert (low, high) == pytest.approx((500.0 / weight / (1 - 0.37), 1000.0 / weight / (1 - 0.37)))
    steep = replace(wet, rheology=replace(wet.rheology, coefficients=(1.0, 1.2, 0.3, 250.0)))
    assert D.standing_face_heights(steep) == (math.inf, math.inf)  # any face stands
    dry = D.continuum_config(D.DemCollapse.read(dem_run(tmp_path / "dry", saturation=0.0)),
                             law_file)
    assert D.standing_face_heights(dry) == (0.0, 0.0)


# --- the law scan (one DEM column, the continuum's law changed) ---------------------------------
def test_a_law_scan_changes_only_what_it_names(tmp_path, law_file):
    """The law as fitted first; each cohesion replaces c (tension kept); each tensile strength
    keeps c and gives sigma_t: a number, the apex c / mu_s, Rumpf's c / k; the rest equal; a
    variant that is another's law, or that changes nothing, is refused."""
    from isph_fenicsx.campaign import law_scan_cases
    rumpf = tmp_path / "rumpf.json"
    rumpf.write_text(json.dumps({**LAW, "form": "rumpf_cohesion",
                                 "coefficients": {**LAW["coefficients"], "k": {"value": 0.5}}}))
    run = dem_run(tmp_path / "wet", saturation=0.2)
    dem, variants = law_scan_cases(run, [100.0, 0.0], ["300", "apex", "rumpf"], rumpf)
    apex = 250.0 / 0.37
    assert [slug for slug, _, _ in variants] == ["law", "c100", "c0", "st300", f"st{apex:g}",
                                                 "st500"]
    assert [label for _, label, _ in variants][-2:] == [f"sigma_t = {apex:g} Pa (apex)",
                                                        "sigma_t = 500 Pa (rumpf)"]
    fitted = variants[0][2]
    assert fitted == D.continuum_config(dem, rumpf)
    expected = [(250.0, None), (100.0, None), (0.0, None), (250.0, 300.0), (250.0, apex),
                (250.0, 500.0)]
    for (slug, _, config), (c, sigma_t) in zip(variants, expected):
        assert config.rheology.coefficients[3] == pytest.approx(c), slug
        assert config.rheology.regularisation.tensile_strength == pytest.approx(sigma_t), slug
        assert config.rheology.coefficients[:3] == fitted.rheology.coefficients[:3]
        assert replace(config, rheology=fitted.rheology) == fitted
    refused = [
        ([], ["rumpf"], law_file, "not of the form rumpf_cohesion"),  # no k
        ([], ["250", "250.0"], law_file, "sigma_t = 250 Pa is the law of sigma_t = 250 Pa again"),
        ([], ["soft"], law_file, "'soft': not a number"),
        ([], ["-5"], law_file, "tensile_strength = -5"),
    ]
    for cohesions, strengths, law, message in refused:
        with pytest.raises(ValueError, match=message):
            law_scan_cases(run, cohesions, strengths, law)
    rumpf.write_text(json.dumps({**LAW, "form": "rumpf_cohesion",
                                 "coefficients": {**LAW["coefficients"], "k": {"value": 0.0}}}))
    with pytest.raises(ValueError, match="k = 0.0"):
        law_scan_cases(run, [], ["rumpf"], rumpf)
    frictionless = tmp_path / "frictionless.json"
    frictionless.write_text(json.dumps({**LAW, "coefficients": {
        **LAW["coefficients"], "mu_s": {"value": 0.0}}}))
    with pytest.raises(ValueError, match="frictionless"):
        law_scan_cases(run, [], ["apex"], frictionless)
    dry = dem_run(tmp_path / "dry", saturation=0.0)
    for strengths in (["100"], ["apex"]):
        with pytest.raises(ValueError, match="has no cohesion"):
            law_scan_cases(dry, [], strengths, law_file)
    with pytest.raises(ValueError, match="c = 0 Pa is the law of as fitted again"):
        law_scan_cases(dry, [0.0], [], law_file)


def test_a_law_scan_takes_a_cohesion_curve_at_the_columns_saturation(tmp_path, law_file):
    """--cohesion-curve adds one variant, ``cp``: the law's mu(I), c and regularisation kept, its
    cohesion the file's curve; a curve of another saturation, or none for a dry column, refused."""
    from isph_fenicsx.campaign import law_scan_cases
    curve = tmp_path / "cohesion_curve.json"
    curve.write_text(json.dumps({"saturation": 0.2, "cohesion_curve_Pa": [[30, 90], [560, 250]]}))
    run = dem_run(tmp_path / "wet", saturation=0.2)
    dem, variants = law_scan_cases(run, [100.0], [], law_file, curve)
    assert [slug for slug, _, _ in variants] == ["law", "c100", "cp"]
    fitted, curved = variants[0][2].rheology, variants[2][2].rheology
    assert curved.cohesion_curve == ((30.0, 90.0), (560.0, 250.0))
    assert replace(curved, name=fitted.name, cohesion_curve=None) == fitted
    assert curved.cohesion([10.0, 295.0, 1e4]) == pytest.approx([90.0, 170.0, 250.0])
    other = dem_run(tmp_path / "S0.1", saturation=0.1)
    with pytest.raises(ValueError, match="measured at S = 0.2, the law is at S = 0.1"):
        law_scan_cases(other, [], [], law_file, curve)
    dry_curve = tmp_path / "dry_curve.json"
    dry_curve.write_text(json.dumps({"saturation": 0.0, "cohesion_curve_Pa": [[30, 90], [560, 0]]}))
    with pytest.raises(ValueError, match="has no cohesion: a cohesion curve would give it one"):
        law_scan_cases(dem_run(tmp_path / "dry", saturation=0.0), [], [], law_file, dry_curve)
    curve.write_text(json.dumps({"saturation": 0.2, "cohesion_curve_Pa": [[30, 90], [560, 240]]}))
    with pytest.raises(ValueError, match="ends at c = 240 Pa, the law of .* has c = 250 Pa"):
        law_scan_cases(run, [], [], law_file, curve)
    assert D.law_variant(variants[2][2], cohesion=100.0).rheology.cohesion_curve is None


@pytest.mark.parametrize("args, named", [
    (["--cohesions", "100,-1"], "need a cohesion c >= 0 (Pa), got -1.0"),
    (["--tensile-strengths", "soft"], "'soft'"),
    (["--tensile-strengths", "0"], "tensile_strength = 0.0"),
    (["--cohesion-curve", "no_such_curve.json"], "'no_such_curve.json' does not exist"),
])
def test_the_law_scan_command_refuses_bad_values_before_any_run(tmp_path, law_file, args, named,
                                                                monkeypatch, capsys):
    from isph_fenicsx import __main__ as isph_main, campaign
    run = dem_run(tmp_path / "wet", saturation=0.2)
    monkeypatch.setattr(campaign, "RUNS", tmp_path / "runs")
    monkeypatch.setattr(campaign, "RESULTS", tmp_path / "results")
    monkeypatch.setattr(campaign, "run_config", None)  # a run would fail loudly
    try:
        status = isph_main.main(["sim-dem-law-scan", "--dem-run", str(run), "--law-file",
                                 str(law_file), *args])
    except SystemExit as stop:  # argparse's refusals
        status = stop.code
    assert status == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and named in lines[0], lines
    assert not (tmp_path / "runs").exists() and not (tmp_path / "results").exists()


def test_a_law_scan_writes_one_row_per_variant_beside_the_dem(tmp_path, law_file, monkeypatch):
    """A few steps of a small wet column (the real solver): the law as fitted and c = 0 side by
    side, each row naming its law; the same DEM numbers in every row."""
    from isph_fenicsx import campaign
    run = dem_run(tmp_path / "wet", saturation=0.2)
    (run / "timeseries.csv").write_text("step,time_s,time_tau,runout\n1,0,0,0\n2,0.004,0.09,0\n")
    monkeypatch.setattr(campaign, "RUNS", tmp_path / "runs")
    dem, variants = campaign.law_scan_cases(run, [0.0], ["100"], law_file)
    rows = campaign.sim_law_scan(dem, variants, law_file, results=tmp_path)
    table = (tmp_path / "collapse_dem_law_scan.csv").read_text().splitlines()
    assert table[0].split(",") == campaign.LAW_SCAN_COLUMNS and len(table) == 4
    assert [r["variant"] for r in rows] == ["as fitted", "c = 0 Pa", "sigma_t = 100 Pa"]
    assert [r["cohesion_Pa"] for r in rows] == pytest.approx([250.0, 0.0, 250.0])
    assert [r["tensile_strength_Pa"] for r in rows] == [None, None, 100.0]
    assert {r["dem_runout"] for r in rows} == {0.8}
    assert all(np.isfinite(r["continuum_runout"]) for r in rows)
    assert (tmp_path / "collapse_dem_law_scan.provenance.json").is_file()
    from isph_fenicsx import plotting
    monkeypatch.setattr(plotting, "FIGURES", tmp_path)
    assert [p.name for p in plotting.plot_law_scan(results=tmp_path)] == [
        "collapse_dem_law_scan.png", "collapse_dem_law_scan.pdf"]
