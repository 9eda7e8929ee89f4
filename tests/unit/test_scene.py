"""Scene validation: one-line errors naming the key, the value and what is allowed (exit 2)."""
import subprocess
import sys

import numpy as np
import pytest

from scoursph.scene import SceneError, load_scene

from ..conftest import SCENES


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "scoursph.cli", *args], capture_output=True,
                          text=True, timeout=120)


@pytest.mark.parametrize("override, expected", [
    ("resolution.foo=1", "unknown key 'resolution.foo' (allowed keys: dx, h_over_dx)"),
    ("resolution.dx=-0.01", "'resolution.dx' = -0.01 is out of range (must be > 0)"),
    ("fluid.0.material=oil", "'fluid.0.material' = 'oil' is not a declared material"),
    ("numerics.wall_slip=sticky", "(allowed: no_slip, free_slip)"),
])
def test_bad_scene_gives_one_line_error_and_exit_2(tmp_path, override, expected):
    result = run_cli("run", str(SCENES / "dam_break.yaml"), "--out", str(tmp_path / "run"),
                     "--set", override)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and expected in lines[0] and "Traceback" not in result.stderr
    assert not (tmp_path / "run").exists()     # nothing half-written


def test_missing_material_block_is_named(tmp_path):
    text = (SCENES / "hydrostatic.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("materials:\n  water: {phase: water, density: 1000.0, "
                                "viscosity: 1.0e-6}\n", ""))
    with pytest.raises(SceneError, match="missing key 'materials'"):
        load_scene(bad)


def test_every_shipped_scene_is_valid():
    for path in sorted(SCENES.glob("*.yaml")):
        scene = load_scene(path)
        assert scene.h == pytest.approx(scene.dx * scene.config["resolution"]["h_over_dx"])


def test_released_start_needs_a_rectangle(tmp_path):
    text = (SCENES / "dam_break.yaml").read_text()
    bad = tmp_path / "polygon_column.yaml"
    bad.write_text(text.replace("rectangle: [0.0, 0.0, 0.1, 0.2]",
                                "polygon: [[0.0, 0.0], [0.1, 0.0], [0.1, 0.2], [0.0, 0.2]]"))
    with pytest.raises(SceneError, match="'fluid.0.initial_pressure' = 'released_at_x_max' "
                                         "needs a 'rectangle' block"):
        load_scene(bad)


def test_short_periodic_domain_is_refused():
    # 0.4 mm is 2.4 search cells of 2.2 h (h = 75 um): a cell would be scanned twice
    with pytest.raises(SceneError, match="at least 3 neighbour-search cells"):
        load_scene(SCENES / "poiseuille.yaml", ["domain.x_max=0.0004"])


def test_a_dx_coarser_than_a_block_is_refused_before_the_run():
    """Issue 16: --set resolution.dx=0.5 on the dam break (a 0.1 m wide column) ran 43 steps
    with no water particle; a block thinner than 2 particles is now a one-line scene error."""
    with pytest.raises(SceneError, match=r"'fluid.0' is 0.1 m thick: fewer than 2 particles "
                                         r"across at 'resolution.dx' = 0.5 m"):
        load_scene(SCENES / "dam_break.yaml", ["resolution.dx=0.5"])


@pytest.mark.parametrize("override, expected", [
    ("materials.sand.concentration_thresholds=[0.6,0.3,0.99]",
     "'materials.sand.concentration_thresholds' = [0.6, 0.3, 0.99] must increase"),
    ("materials.sand.pore_water_level=0.1",
     "'materials.sand.pore_water_level' needs 'materials.sand.yield_pressure' = 'effective'"),
    ("numerics.interface_viscosity=geometric", "(allowed: arithmetic, harmonic)"),
    ("materials.sand.freeze_flow_test=stress", "(allowed: strain_rate, shields)"),
    ("materials.sand.grain_diameter=0", "'materials.sand.grain_diameter'"),
    ("materials.sand.bed_load_law=einstein", "(allowed: wong_parker, meyer_peter_mueller)"),
])
def test_bad_sediment_options_give_one_line_error_and_exit_2(tmp_path, override, expected):
    # checked with the scene, before any particle is built: no traceback, nothing written
    result = run_cli("run", str(SCENES / "sediment_bed_still_water.yaml"), "--out",
                     str(tmp_path / "run"), "--set", override)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and expected in lines[0] and "Traceback" not in result.stderr
    assert not (tmp_path / "run").exists()


def test_velocity_noise_offsets_a_block_within_its_amplitude_and_repeats_by_seed():
    from scoursph.scene.initial import initial_columns
    settings = ["fluid.1.velocity_noise.amplitude=0.01", "fluid.1.velocity_noise.seed=3"]
    plain = initial_columns(load_scene(SCENES / "channel_sand_bed.yaml"))
    noisy = initial_columns(load_scene(SCENES / "channel_sand_bed.yaml", settings))
    again = initial_columns(load_scene(SCENES / "channel_sand_bed.yaml", settings))
    offset = noisy["u"] - plain["u"]
    water = (plain["phase"] == 0) & (plain["kind"] == 0)
    # the water block only, within the amplitude; the sand block and walls untouched
    assert np.all(np.abs(offset[water]) <= 0.01) and np.all(offset[~water] == 0.0)
    # uniform on [-a, a]: standard deviation a / sqrt(3) = 5.77e-3 m/s, within 10 % for the
    # block's particles (hundreds), and the mean within 4 standard errors of zero
    assert abs(offset[water].std() / (0.01 / np.sqrt(3)) - 1.0) < 0.10
    assert abs(offset[water].mean()) < 4 * 0.01 / np.sqrt(3) / np.sqrt(water.sum())
    np.testing.assert_array_equal(noisy["w"], again["w"])


def test_a_negative_velocity_noise_is_refused(tmp_path):
    result = run_cli("run", str(SCENES / "channel_sand_bed.yaml"), "--out", str(tmp_path / "run"),
                     "--set", "fluid.1.velocity_noise.amplitude=-1")
    assert result.returncode == 2
    assert "'fluid.1.velocity_noise.amplitude' = -1 is out of range (must be >= 0)" in result.stderr
    assert not (tmp_path / "run").exists()


def test_settings_of_a_scene_give_another_scene_its_entries():
    from scoursph.scene import settings_of
    settings = settings_of(SCENES / "t21_scour.yaml", ["materials.sand", "numerics"])
    t21 = load_scene(SCENES / "t21_scour.yaml")
    # applied to its own scene they change nothing; applied to a bank they carry every entry
    assert load_scene(SCENES / "t21_scour.yaml", settings).config == t21.config
    bank = load_scene(SCENES / "sediment_slope_mild.yaml", settings)
    for key, value in t21.config["materials"]["sand"].items():
        assert bank.config["materials"]["sand"][key] == value
    assert all(bank.config["numerics"][key] == value
               for key, value in t21.config["numerics"].items())
