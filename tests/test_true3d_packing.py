"""The true-3D packing question (postprocess.true3d_packing): a run is read as ordered above
random close packing and as below the wall-free friction by more than two combined errors; the
verdict names the selected state only when the starts separate."""
import math

import pandas as pd

from postprocess import true3d_packing as T

WALL_FREE = pd.Series({"friction_coefficient": 0.367, "error": 0.005})


def runs(*rows):
    """Rows of (run id, start, seed, tau/sigma, its error, packing, coordination[, crystal-like
    fraction, global Q6]): a run recorded before the bond order has none."""
    return pd.DataFrame([dict(zip(("run_id", "packing", "seed", "friction_coefficient",
                                   "friction_coefficient_stderr", "packing_fraction",
                                   "coordination_number", "crystal_fraction",
                                   "global_bond_order_Q6"), (*r, math.nan, math.nan)[:9]))
                         for r in rows])


def test_an_ordered_slow_lattice_and_a_disordered_bulk_flow():
    frame = T.verdicts(runs(("a", "lattice", 1, 0.331, 0.007, 0.661, 4.7),
                            ("b", "lattice", 2, 0.335, 0.006, 0.655, 4.8),
                            ("c", "random", 1, 0.365, 0.006, 0.600, 4.6)), WALL_FREE)
    assert frame.below_wall_free.tolist() == [True, True, False]
    assert frame.ordered.tolist() == [True, True, False]
    text = T.markdown(frame, [])
    assert "selects an ordered specimen" in text and "Not yet run" not in text


def test_within_two_errors_is_not_below_and_a_mixed_friction_is_said_so():
    frame = T.verdicts(runs(("a", "lattice", 1, 0.355, 0.006, 0.661, 4.7),   # 1.5 errors below
                            ("b", "lattice", 2, 0.331, 0.007, 0.661, 4.7),
                            ("c", "random", 1, 0.340, 0.004, 0.600, 4.6)), WALL_FREE)
    assert frame.below_wall_free.tolist() == [False, True, True]
    text = T.markdown(frame, ["d"])
    assert "selects an ordered specimen" in text and "Not yet run: d" in text
    assert "in 1 of 2 lattice seeds, the disordered start's in 1 of 1" in text


def test_an_ordered_disordered_start_does_not_separate_the_starts():
    frame = T.verdicts(runs(("a", "lattice", 1, 0.331, 0.007, 0.661, 4.7),
                            ("c", "random", 1, 0.365, 0.006, 0.650, 4.6)), WALL_FREE)
    assert "do not separate cleanly" in T.markdown(frame, [])


def test_one_start_alone_gives_no_verdict():
    frame = T.verdicts(runs(("a", "lattice", 1, 0.331, 0.007, 0.661, 4.7)), WALL_FREE)
    assert "What the protocol selects" not in T.markdown(frame, ["b", "c"])


def test_the_question_s_runs_are_the_table_and_the_committed_seed_1_lattice_run():
    wanted = T.table_runs()
    assert len(wanted) == 5
    assert "walls_case2_nz5_S0_sig1000_I0.01_seed1" in wanted
    assert {p.packing for p in wanted.values()} == {"lattice", "random"}


def test_the_bond_order_is_shown_where_the_run_recorded_it():
    frame = T.verdicts(runs(("a", "lattice", 1, 0.331, 0.007, 0.661, 4.7),
                            ("b", "lattice", 3, 0.335, 0.006, 0.655, 4.8, 0.784, 0.389)),
                       WALL_FREE)
    text = T.markdown(frame, [])
    assert "| 78% | 0.389 |" in text and "| not recorded | not recorded |" in text
    frame = T.verdicts(pd.concat([frame, runs(("c", "random", 1, 0.365, 0.006, 0.59, 4.1,
                                               0.015, 0.06))]), WALL_FREE)
    assert "where recorded: lattice 78%, disordered 2%" in \
        T.markdown(frame, [])
