"""Rebuilding an output from unchanged inputs gives the same bytes and leaves the files untouched;
a missing input stops with exit status 2 and writes nothing; a collection without the runs'
profiles.csv keeps the committed profile_nonlinearity."""
import json
import os
import shutil

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from base.figures import save_figure
from base.provenance import read_result, write_with_provenance
from postprocess import claims_report, collect, long_strain, seed_scatter

ROOT = collect.ROOT
PAST = 1_000_000_000  # an mtime long before any test runs


def figure():
    fig, ax = plt.subplots()
    ax.plot([0, 1, 2], [0, 1, 4], label="a line")
    ax.set_title("S_crit = 34.14 %")
    ax.legend()
    return fig


def age(*paths):
    for path in paths:
        os.utime(path, (PAST, PAST))


def test_the_same_figure_saved_twice_gives_the_same_png_and_pdf_bytes(tmp_path):
    first = save_figure(figure(), tmp_path / "a")
    second = save_figure(figure(), tmp_path / "b")
    assert [p.suffix for p in first] == [".png", ".pdf"]
    for a, b in zip(first, second):
        assert a.read_bytes() == b.read_bytes()
    pdf = first[1].read_bytes()
    assert b"CreationDate" not in pdf and b"ModDate" not in pdf
    assert b"tIME" not in first[0].read_bytes()  # the PNG chunk of a modification time


def test_a_figure_saved_again_unchanged_is_not_rewritten(tmp_path):
    paths = save_figure(figure(), tmp_path / "fig")
    age(*paths)
    save_figure(figure(), tmp_path / "fig")
    assert all(p.stat().st_mtime == PAST for p in paths)
    changed = figure()
    changed.axes[0].set_title("another title")
    save_figure(changed, tmp_path / "fig")
    assert all(p.stat().st_mtime != PAST for p in paths)


def test_an_identical_table_leaves_the_csv_and_its_sidecar_untouched(tmp_path):
    csv = tmp_path / "table.csv"
    frame = pd.DataFrame({"run_id": ["a", "b"], "x": [1.0, 2.0 / 3.0]})
    sidecar = write_with_provenance(frame, csv, {"source": "test"})
    assert sidecar == tmp_path / "table.provenance.json"
    before = csv.read_bytes(), sidecar.read_bytes()
    age(csv, sidecar)
    write_with_provenance(frame.copy(), csv, {"source": "another"})
    assert (csv.read_bytes(), sidecar.read_bytes()) == before
    assert csv.stat().st_mtime == sidecar.stat().st_mtime == PAST
    write_with_provenance(frame.assign(x=[1.0, 3.0]), csv, {"source": "changed"})
    assert pd.read_csv(csv).x.tolist() == [1.0, 3.0]
    assert json.loads(sidecar.read_text())["parameters"] == {"source": "changed"}
    assert csv.stat().st_mtime != PAST and sidecar.stat().st_mtime != PAST


def test_a_table_without_its_sidecar_gets_one(tmp_path):
    csv = tmp_path / "table.csv"
    frame = pd.DataFrame({"x": [1.0]})
    sidecar = write_with_provenance(frame, csv)
    sidecar.unlink()
    write_with_provenance(frame, csv)
    assert {"git_commit", "git_dirty", "date_utc"} <= set(json.loads(sidecar.read_text()))


def test_the_collapse_tables_share_the_one_provenance_format(tmp_path):
    records = pytest.importorskip("isph_fenicsx.records")
    csv = tmp_path / "fig15.csv"
    rows = [{"time_s": 0.0, "front_m": 0.2}, {"time_s": 0.1, "front_m": None}]
    sidecar = records.write_result(csv, rows, ["time_s", "front_m"], {"case": "t"}, 1.234,
                                   steps=3)
    assert csv.read_bytes() == b"time_s,front_m\r\n0.0,0.2\r\n0.1,\r\n"
    record = json.loads(sidecar.read_text())
    assert isinstance(record["git_dirty"], bool) and "+" not in record["git_commit"]
    assert record["wall_time_s"] == 1.23 and record["steps"] == 3
    assert {"dolfinx_version", "command", "parameters"} <= set(record)
    age(csv, sidecar)
    records.write_result(csv, rows, ["time_s", "front_m"], {"case": "t"}, 9.0)
    assert csv.stat().st_mtime == sidecar.stat().st_mtime == PAST


def test_a_missing_result_stops_with_status_2_and_one_line_naming_what_builds_it(tmp_path,
                                                                                   capsys):
    with pytest.raises(SystemExit) as stopped:
        read_result(tmp_path / "fig13.csv")
    assert stopped.value.code == 2
    message = capsys.readouterr().err
    assert message.count("\n") == 1 and "fig13.csv" in message and "make sim-fig13" in message


@pytest.fixture
def results(tmp_path, monkeypatch):
    """A copy of the committed inputs of ``make claims``, where claims_report writes."""
    for name in claims_report.SOURCES:
        shutil.copy(ROOT / "results" / f"{name}.csv", tmp_path)
    monkeypatch.setattr(claims_report, "RESULTS", tmp_path)
    return tmp_path


@pytest.mark.parametrize("missing", list(claims_report.SOURCES))
def test_claims_with_a_missing_input_exit_2_and_write_nothing(results, missing, capsys):
    (results / f"{missing}.csv").unlink()
    before = sorted(results.iterdir())
    with pytest.raises(SystemExit) as stopped:
        claims_report.main([])
    assert stopped.value.code == 2
    message = capsys.readouterr().err
    assert message.count("\n") == 1
    assert f"{missing}.csv" in message and claims_report.SOURCES[missing] in message
    assert sorted(results.iterdir()) == before


def test_claims_are_written_once_and_a_rerun_leaves_them_untouched(results, capsys):
    claims_report.main([])
    written = results / "claims.md", results / "claims.provenance.json"
    output = capsys.readouterr().out
    assert output.count("\n") == 1 and "claims.md" in output
    assert all(p.exists() for p in written)
    age(*written)
    claims_report.main([])
    assert all(p.stat().st_mtime == PAST for p in written)


def copy_runs(run_ids, runs):
    """The committed files of runs (no profiles.csv: it is not committed)."""
    for run_id in run_ids:
        (runs / run_id).mkdir(parents=True)
        for name in ("params.json", "summary.json", "timeseries.csv"):
            shutil.copy(ROOT / "runs" / run_id / name, runs / run_id)


@pytest.mark.parametrize("table, select", [
    ("long_runs.csv", long_strain.long_runs),
    ("seed_runs.csv", lambda frame: seed_scatter.seeded_runs(seed_scatter.standard_runs(frame)))])
def test_a_collection_without_profiles_keeps_the_committed_profile_nonlinearity(tmp_path, table,
                                                                                select):
    committed = pd.read_csv(ROOT / "results" / table)
    point = committed.iloc[0]
    # every seed of the first point, so that seed_scatter still sees several seeds
    chosen = committed[(committed.saturation == point.saturation)
                       & (committed.inertia_number == point.inertia_number)].head(3)
    runs, results = tmp_path / "runs", tmp_path / "results"
    copy_runs(chosen.run_id, runs)
    results.mkdir()
    assert collect.load_summaries(runs, results).profile_nonlinearity.isna().all()
    shutil.copy(ROOT / "results" / table, results)
    collected = select(collect.load_summaries(runs, results)).set_index("run_id")
    expected = chosen.set_index("run_id").profile_nonlinearity
    assert np.array_equal(collected.profile_nonlinearity.loc[expected.index], expected)


def test_a_committed_value_of_another_run_of_the_same_id_is_not_taken(tmp_path):
    committed = pd.read_csv(ROOT / "results" / "long_runs.csv")
    runs, results = tmp_path / "runs", tmp_path / "results"
    copy_runs(committed.run_id[:1], runs)
    results.mkdir()
    committed.assign(git_commit="another commit").to_csv(results / "long_runs.csv", index=False)
    assert collect.load_summaries(runs, results).profile_nonlinearity.isna().all()


def test_tables_that_disagree_on_a_run_stop_the_collection(tmp_path, capsys):
    values = {"run_id": ["r"], "git_commit": ["c"]}
    pd.DataFrame({**values, "profile_nonlinearity": [0.1]}).to_csv(tmp_path / "a.csv")
    pd.DataFrame({**values, "profile_nonlinearity": [0.2]}).to_csv(tmp_path / "b.csv")
    with pytest.raises(SystemExit) as stopped:
        collect.committed_profile_nonlinearity(tmp_path)
    assert stopped.value.code == 2 and "a.csv, b.csv" in capsys.readouterr().err
