"""The T21 scour scene on its test resolution (config/scenes/t21_scour.yaml, issue 14):
conservation of sediment and water with the buffers, the regulated inlet's net discharge,
and no particle inside a wall."""
import numpy as np
import pytest

from scoursph.io import read_log, read_snapshot
from scoursph.io.records import read_bed_record, read_scour_record
from scoursph.run import prepare, run_scene
from scoursph.scene import load_scene
from scoursph.sph.model import WALL_PENETRATION_IN_DX
from scoursph.sph.state import KIND_FLUID, KIND_WALL

from ..conftest import SCENES

TEST_PROFILE = ["resolution.dx=0.02", "output.end_time=0.4", "output.interval=0.2",
                "output.log_every=20", "output.bed.interval=0.1"]
REMOVED = ("removed_mass_kg_per_m", "backflow_mass_kg_per_m", "escaped_mass_kg_per_m")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("t21")
    scene = load_scene(SCENES / "t21_scour.yaml", TEST_PROFILE)
    summary = run_scene(scene, out, progress=False)
    assert summary.status == "complete", summary.message
    return out, scene, read_log(out)


def test_sediment_mass_is_conserved_exactly(run):
    """Sand in the domain plus sand carried out = the initial sand, to round-off."""
    out, scene, log = run
    state, _ = prepare(scene)
    initial = state.mass[:state.n][(state.phase[:state.n] == 1)].sum()
    total = log["sediment_mass_kg_per_m"] + log["removed_sediment_mass_kg_per_m"]
    assert np.abs(total / initial - 1.0).max() < 1e-12


def test_water_mass_balance_with_the_buffers_closes_to_round_off(run):
    """stored(t) - stored(0) = created at the inlet - (outlet + backflow + splashes)."""
    out, scene, log = run
    stored = log["stored_mass_kg_per_m"] - log["stored_mass_kg_per_m"].iloc[0]
    created = log["created_mass_kg_per_m"] - log["created_mass_kg_per_m"].iloc[0]
    removed = sum(log[key] - log[key].iloc[0] for key in REMOVED)
    scale = log["stored_mass_kg_per_m"].iloc[0]
    assert np.abs(stored - (created - removed)).max() < 1e-12 * scale
    assert log["entered_mass_kg_per_m"].iloc[-1] > 0.0


def test_the_net_discharge_into_the_domain_is_the_imposed_q(run):
    """Entered minus backflow = rho q t (q = U_c h1 of Table 1, 0.0329 m^2/s) at every log row,
    within the mass of one buffer column, rho h1 dx (the particles enter one at a time as they
    cross x_in: the test's resolution; measured 0.47 kg/m against 0.96). No water flows back
    over the inlet in these 0.4 s, so this checks what the inlet delivers; the regulation law
    itself is tested in tests/unit/test_buffer_laws.py."""
    out, scene, log = run
    inflow = scene.config["inflow"][0]
    q = inflow["velocity"] * inflow["depth"]
    rho = scene.materials["water"].density
    net = log["entered_mass_kg_per_m"] - log["backflow_mass_kg_per_m"]
    owed = rho * q * log["t"] - net
    assert np.abs(owed).max() < rho * inflow["depth"] * scene.dx
    assert log["t"].iloc[-1] > 0.3


def test_no_particle_inside_a_wall(run):
    """Every fluid particle of the last snapshot keeps more than WALL_PENETRATION_IN_DX dx from
    every wall particle (the solver's own check stops a run otherwise)."""
    out, scene, _ = run
    ds = read_snapshot(out, -1)
    x, z, kind = ds.x.values, ds.z.values, ds.kind.values
    fluid, wall = kind == KIND_FLUID, kind == KIND_WALL
    gaps = np.hypot(x[fluid][:, None] - x[wall][None, :], z[fluid][:, None] - z[wall][None, :])
    assert gaps.min() > WALL_PENETRATION_IN_DX * scene.dx


def test_the_bed_record_starts_flat_at_the_original_bed(run):
    """z_b(x, 0) = 0 (the sand surface, z_ref) within half a particle spacing, and the scour
    record has one row per bed interval."""
    out, scene, _ = run
    bed = read_bed_record(out)
    first = bed.isel(time=0).values
    assert np.nanmax(np.abs(first[np.isfinite(first)])) < 0.5 * scene.dx
    assert bed.sizes["time"] == 5 and len(read_scour_record(out)) == 5
