"""The water-force calculator: its JSON, its table and its refusals (exit 2, one line)."""
import json
import math
import subprocess
import sys

import pytest

from base import saturation
from capillary_law import bridge
from tests.conftest import ROOT

KEYS = {"saturation", "regime", "phi_deg", "meniscus_radius_m", "bridge_volume_m3",
        "pressure_force_N", "tension_force_N", "capillary_force_N", "rupture_distance_m",
        "buoyancy_force_N"}


def run(*args):
    return subprocess.run([sys.executable, "-m", "capillary_law", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)


def test_json_pendular():
    out = run("--saturation", "0.1", "--json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert KEYS <= d.keys()
    assert d["regime"] == "pendular"
    phi = math.radians(d["phi_deg"])
    assert saturation.saturation(phi) == pytest.approx(0.1, rel=1e-10)
    assert d["capillary_force_N"] == pytest.approx(d["pressure_force_N"] + d["tension_force_N"])
    assert d["capillary_force_N"] == pytest.approx(
        bridge.capillary_force(phi, 0.5e-3, math.radians(30), 0.0728), rel=1e-12)
    assert d["buoyancy_force_N"] == 0.0


def test_json_saturated_and_parameters():
    out = run("--saturation", "0.75", "--radius", "1e-3", "--json")
    d = json.loads(out.stdout)
    assert d["regime"] == "saturated"
    assert d["capillary_force_N"] == 0.0 and d["phi_deg"] is None
    assert d["buoyancy_force_N"] == pytest.approx(4 / 3 * math.pi * 1e-9 * 1000 * 9.81, rel=1e-12)


def test_table_is_readable():
    out = run("--saturation", "0.2", "--contact-angle", "10")
    assert out.returncode == 0
    assert "capillary force F_cap (Eq. 8)" in out.stdout and "pendular" in out.stdout


@pytest.mark.parametrize("args, named", [
    (("--saturation", "1.5"), "1.5"),
    (("--saturation", "-0.01"), "-0.01"),
    (("--saturation", "ten"), "ten"),
    (("--saturation", "0.1", "--contact-angle", "90"), "90"),
    (("--saturation", "0.1", "--contact-angle", "-5"), "-5"),
    (("--saturation", "0.1", "--radius", "0"), "0"),
    (("--saturation", "0.1", "--surface-tension", "-0.07"), "-0.07"),
    (("--saturation", "nan"), "nan"),
])
def test_bad_input_exits_2_naming_the_value(args, named):
    out = run(*args)
    assert out.returncode == 2
    assert out.stdout == ""
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and named in lines[0]
