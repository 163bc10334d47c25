"""tests/test_yade_contact.py's two-grain checks of Eq. 23, run with the compiled plugin law.

    YADE_PREFIX=<BUILD_DIR>/prefix PYTHONPATH=. /usr/bin/python3 -m pytest -p no:cacheprovider -q \
        capillary_law/plugin/check_two_grain.py
(not named test_*: the project's test run does not collect it, as the plugin is not built there).
"""
import tests.test_yade_contact as T
from tests.conftest import omega  # noqa: F401  (the fixture)

from capillary_law.plugin.plugin_law import LAW2, plugin_contact_law

T.contact_law = plugin_contact_law  # the test functions below look their law up there

test_pulled_pair_feels_f_cap_until_rupture = T.test_pulled_pair_feels_f_cap_until_rupture
test_grains_within_rupture_distance_without_contact_feel_nothing = \
    T.test_grains_within_rupture_distance_without_contact_feel_nothing
test_pressed_pair_carries_hertz_plus_capillary_force = T.test_pressed_pair_carries_hertz_plus_capillary_force
test_grain_resting_on_a_grain_weighs_its_buoyant_weight = T.test_grain_resting_on_a_grain_weighs_its_buoyant_weight


def test_the_plugin_is_the_law(omega, tmp_path):  # noqa: F811
    law = plugin_contact_law(T.MAT, 0.1, tmp_path)
    assert law.after_interactions == []
    assert type(law.interaction_loop.lawDispatcher.functors[0]).__name__ == LAW2
