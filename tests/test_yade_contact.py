"""Two-grain checks of the YADE contact behaviour (paper Eqs 21-23) against the theory."""
import math

import numpy as np
import pytest

from tests.conftest import require_yade

from base.materials import GrainMaterial
from base.saturation import S_CRIT

require_yade()
from capillary_law.yade_contact import contact_law  # noqa: E402
from yade_scripts.two_grain import TIME_STEP as DT, build_pair, drive  # noqa: E402

MAT = GrainMaterial.load("table1_sand")
R = MAT.particle_radius_m


def hertz_force(overlap):
    """Hertz normal force between two equal spheres, (4/3) E* sqrt(R*) overlap^(3/2)."""
    e_star = MAT.youngs_modulus_Pa / (2 * (1 - MAT.poisson_ratio**2))
    return 4 / 3 * e_star * math.sqrt(R / 2) * overlap**1.5


@pytest.mark.parametrize("S", [0.02, 0.1, 0.3])
def test_pulled_pair_feels_f_cap_until_rupture(omega, tmp_path, S):
    law = contact_law(MAT, S, tmp_path)
    water = law.water
    a, b = build_pair(omega, law, R, gap=-1e-7)
    speed = 0.05
    steps = int(1.3 * water.rupture_distance_m / speed / DT)
    gap, force, bridges = drive(omega, a, b, speed, steps)
    bridged = (gap > 0) & (gap <= water.rupture_distance_m)
    beyond = gap > water.rupture_distance_m + speed * DT * 10
    assert bridged.sum() > 50 and beyond.sum() > 10
    # Attraction on grain a towards b (+x) equal to F_cap within 0.5 %.
    assert np.allclose(force[bridged], water.capillary_force_N, rtol=5e-3, atol=0)
    assert np.all(force[beyond] == 0.0) and np.all(bridges[beyond] == 0)
    # The bridge breaks within one sampling interval of the rupture distance of Eq. 9.
    last = gap[force > 0].max()
    assert water.rupture_distance_m - speed * DT * 10 <= last <= water.rupture_distance_m


def test_grains_within_rupture_distance_without_contact_feel_nothing(omega, tmp_path):
    law = contact_law(MAT, 0.1, tmp_path)
    delta = law.water.rupture_distance_m
    a, b = build_pair(omega, law, R, gap=0.9 * delta)
    speed = -0.05
    gap, force, bridges = drive(omega, a, b, speed, int(0.85 * delta / -speed / DT))
    assert gap.min() > 0 and gap.min() < 0.1 * delta
    assert np.all(force == 0.0) and np.all(bridges == 0)
    # Now let them touch: the bridge forms and holds on the way back out.
    gap, force, _ = drive(omega, a, b, speed, int(0.1 * delta / -speed / DT))
    assert gap.min() < 0
    gap, force, _ = drive(omega, a, b, -speed, int(0.5 * delta / -speed / DT))
    out = gap > 0
    assert out.sum() > 10
    assert np.allclose(force[out], law.water.capillary_force_N, rtol=5e-3, atol=0)


@pytest.mark.parametrize("S", [0.0, 0.1, 0.5])
def test_pressed_pair_carries_hertz_plus_capillary_force(omega, tmp_path, S):
    law = contact_law(MAT, S, tmp_path)
    overlap = 5e-6
    a, b = build_pair(omega, law, R, gap=-overlap)
    omega.run(1, True)
    expected = -hertz_force(overlap) + law.water.capillary_force_N
    assert omega.forces.f(a)[0] == pytest.approx(expected, rel=5e-3)
    assert omega.forces.f(b)[0] == pytest.approx(-expected, rel=5e-3)


@pytest.mark.parametrize("S, net_density", [(0.0, MAT.particle_density_kg_m3),
                                             (0.5, MAT.particle_density_kg_m3
                                              - MAT.water_density_kg_m3)])
def test_grain_resting_on_a_grain_weighs_its_buoyant_weight(omega, tmp_path, S, net_density):
    law = contact_law(MAT, S, tmp_path, gravity_direction=(-1, 0, 0))
    g = MAT.gravity_m_s2
    a, b = build_pair(omega, law, R, gap=0.0, gravity=(-g, 0, 0), second_fixed=False)
    law.apply_buoyancy(omega, [b])
    omega.engines[-1].damping = 0.4
    omega.dt = 0.5 * MAT.rayleigh_time_step_s
    omega.run(40000, True)
    assert omega.bodies[b].state.vel.norm() < 1e-6
    weight = 4 / 3 * math.pi * R**3 * net_density * g
    assert -omega.forces.f(a)[0] == pytest.approx(weight, rel=5e-3)


def test_buoyancy_only_in_saturated_regime(tmp_path):
    for S, has in ((0.0, False), (0.2, False), (0.35, True), (1.0, True)):
        law = contact_law(MAT, S, tmp_path)
        assert (law.buoyancy.norm() > 0) == has
        assert (len(law.after_interactions) > 0) == (0 < S < S_CRIT)
