"""Bond-orientational order (base.bond_order): the analytic q6 of the cubic and close-packed
crystals, every grain of a crystal crystal-like and hardly any of a random set, invariance under
a rotation, periodic images."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from base.bond_order import bond_order

D = 1e-3


def fcc(cells):
    """A face-centred cubic crystal of nearest-neighbour distance D, cells^3 cubic cells."""
    a = D * np.sqrt(2.0)
    basis = np.array([(0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5)])
    grid = np.array([(i, j, k) for i in range(cells) for j in range(cells) for k in range(cells)])
    return (grid[:, None, :] + basis[None]).reshape(-1, 3) * a, cells * a


def test_a_periodic_fcc_crystal_has_the_analytic_q6_and_is_all_crystal_like():
    positions, length = fcc(4)
    order = bond_order(positions, D, (length, length, length))
    assert order["neighbours_per_grain"] == pytest.approx(12)
    assert order["bond_order_q6"] == pytest.approx(0.57452, abs=1e-4)  # Steinhardt et al. 1983
    assert order["global_bond_order_Q6"] == pytest.approx(0.57452, abs=1e-4)  # one orientation
    assert order["crystal_fraction"] == 1.0


def test_hcp_and_simple_cubic_have_their_analytic_q6():
    n = 6  # hexagonal close packing: ABAB stacking of triangular layers
    layer = np.array([(i + 0.5 * (j % 2), j * np.sqrt(3) / 2) for i in range(n) for j in range(n)])
    shift = np.array([0.5, np.sqrt(3) / 6])
    hcp = np.array([(*(xy + (k % 2) * shift), k * np.sqrt(2 / 3)) for k in range(n)
                    for xy in layer]) * D
    periods = (n * D, n * np.sqrt(3) / 2 * D, n * np.sqrt(2 / 3) * D)
    assert bond_order(hcp, D, periods)["bond_order_q6"] == pytest.approx(0.48476, abs=1e-4)
    sc = np.array([(i, j, k) for i in range(5) for j in range(5) for k in range(5)]) * D
    order = bond_order(sc, D, (5 * D,) * 3)
    assert order["bond_order_q6"] == pytest.approx(np.sqrt(2) / 4, abs=1e-6)  # 0.35355
    assert order["crystal_fraction"] == 0.0  # six neighbours: fewer than seven solid bonds


def test_random_centres_are_not_crystal_like():
    rng = np.random.default_rng(1)
    length = 12 * D
    positions = rng.uniform(0, length, (2500, 3))  # about 10 neighbours within 1.2 D
    order = bond_order(positions, D, (length,) * 3)
    assert 8 < order["neighbours_per_grain"] < 12
    assert order["crystal_fraction"] < 0.02
    assert order["global_bond_order_Q6"] < 0.05


def test_the_order_of_a_cluster_does_not_depend_on_its_orientation():
    positions, _ = fcc(4)
    rotated = Rotation.from_euler("zyx", [0.3, 1.1, -0.7]).apply(positions)
    free = (None, None, None)  # no periodic axis: a finite cluster with its surface
    a, b = bond_order(positions, D, free), bond_order(rotated, D, free)
    for key in ("bond_order_q6", "global_bond_order_Q6", "crystal_fraction"):
        assert a[key] == pytest.approx(b[key], abs=1e-9)
    assert a["neighbours_per_grain"] < 12  # the surface grains have fewer neighbours


def test_a_periodic_length_shorter_than_two_cutoffs_is_refused():
    with pytest.raises(ValueError, match="periodic length"):
        bond_order(np.zeros((1, 3)), D, (2 * D, None, None))
