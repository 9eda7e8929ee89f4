"""The Snakemake DAG: dry runs of every profile, the test profile end-to-end in a temp copy,
idempotence, a style change that reruns one figure only, the report, lint, the SLURM profile."""
import importlib.util
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from ..conftest import REPO

PAPER_FIGURES = ("fig02_setup", "fig03_snapshots", "fig04_velocity_hole",
                 "fig05_turbulence_intensity", "fig06_tke", "fig07_vorticity_streamlines",
                 "fig08_okubo_weiss_early", "fig09_okubo_weiss_equilibrium",
                 "fig10_convective_acceleration", "fig11_regime_diagram",
                 "fig12_scour_profiles", "fig13_scour_evolution", "sensitivity_scour")


def snakemake(cwd, *args, cores=("--cores", "2")):
    bin_dir = Path(sys.executable).parent        # the rules call `python` of this environment
    env = {**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}"}
    return subprocess.run([str(bin_dir / "snakemake"), *cores, *args], cwd=cwd,
                          capture_output=True, text=True, timeout=600, env=env)


def planned_jobs(result) -> dict:
    """{rule: count} from the job-stats table of a dry run."""
    jobs = {}
    for line in result.stdout.splitlines():
        match = re.fullmatch(r"(\w+)\s+(\d+)", line.strip())
        if match and match.group(1) != "total":
            jobs[match.group(1)] = int(match.group(2))
    return jobs


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    work = tmp_path_factory.mktemp("pipeline")
    # benchmarks/: the PySPH rules' scripts, without their results and environment
    skip = shutil.ignore_patterns("results", ".venv-pysph", "__pycache__")
    for item in ("Snakefile", "workflow", "config", "profiles", "data", "src", "benchmarks"):
        source = REPO / item
        if source.is_dir():
            shutil.copytree(source, work / item, ignore=skip)
        else:
            shutil.copy(source, work / item)
    return work


def test_dry_run_of_default_profile_plans_every_output(workdir):
    result = snakemake(workdir, "-n")
    assert result.returncode == 0, result.stderr[-2000:]
    jobs = planned_jobs(result)
    for name in PAPER_FIGURES:
        assert jobs.get(f"plot_{name}") == 1, name
    assert jobs["make_table2_willmott"] == 1
    sweep = yaml.safe_load((workdir / "config/config.yaml").read_text())["regime_sweep"]
    assert len(sweep["points"]) >= 8
    # runs: dam break, sill, the sweep and the T21 runs of the sensitivity figure (the
    # resolution pair among them)
    t21 = yaml.safe_load((workdir / "config/config.yaml").read_text())["t21"]
    assert {t21["main"], t21["table2"]["reference"]} <= set(t21["sensitivity"])
    assert jobs["run_sph"] == 2 + len(sweep["points"]) + len(t21["sensitivity"])
    # the studies: every case of each, PySPH beside the speed-accuracy cases
    studies = yaml.safe_load((workdir / "config/config.yaml").read_text())["studies"]
    speed = studies["speed_accuracy"]
    cases = len(speed["resolutions"]) + len(speed["variants"])
    for name in ("stability", "stability_t21"):
        spec = studies[name]
        cases += len(spec["courant"]) * len(spec["sound_speed_ratio"]) + sum(
            len(spec.get(key, [])) for key in ("density_diffusion", "h_over_dx", "eta_max"))
    assert jobs["run_study_case"] == cases
    assert jobs["run_pysph_case"] == len(speed["pysph"]["resolutions"])
    for name in ("make_study_speed_accuracy", "make_study_stability", "make_model_cost"):
        assert jobs[name] == 1, name


def test_sweep_point_sets_inflow_and_tailwater_by_hand(workdir):
    """F10_Y25 of the test profile: h1 = 0.048 m, U1 = 1.0 sqrt(9.81 * 0.048) = 0.686207 m/s;
    h2 = 2.5 h1 = 0.12 m over the lowered bed (-0.084 m), so the water block reaches 0.036 m
    and moves at q / h2 = 0.274483 m/s; sound-speed scale 1.2 sqrt(2 g (U1^2/2g + h1 + 0.084))
    = 2.1 m/s."""
    result = snakemake(workdir, "-n", "-p", "--configfile", "config/test.yaml")
    assert result.returncode == 0, result.stderr[-2000:]
    command = next(line for line in result.stdout.splitlines()
                   if "results/sims/regime_sweep/F10_Y25 " in line and "run_sph" in line)
    for expected in ("inflow.0.velocity=0.686207", "outflow.0.depth=0.12",
                     "'fluid.1.rectangle=[0.2,-0.084,1.2,0.036]'",
                     "'fluid.1.velocity=[0.274483,0.0]'", "sound_speed.velocity_scale=2.1 ",
                     "--checkpoint-dir results/checkpoints/regime_sweep/F10_Y25 --resume"):
        assert expected in command, (expected, command)


def test_dry_run_of_paper_profile_runs_every_sensitivity_variant(workdir):
    result = snakemake(workdir, "-n", "--configfile", "config/paper.yaml")
    assert result.returncode == 0, result.stderr[-2000:]
    for variant in ("phi35", "phi45", "etamax0.1", "cohesion0", "cohesion20", "dx3mm"):
        assert f"results/sims/t21_scour/{variant}/particles.h5" in result.stdout, variant


def test_dry_run_of_reference_profile_shows_the_fine_t21_run(workdir):
    """config/reference.yaml, merged over the default: the figures come from T21 at 5 mm over
    0-70 s, on both cores, with the probes and the late snapshots inside the run."""
    result = snakemake(workdir, "-n", "-p", "--configfile", "config/reference.yaml")
    assert result.returncode == 0, result.stderr[-2000:]
    command = next(line for line in result.stdout.splitlines()
                   if "run_sph" in line and "results/sims/t21_scour/dx5mm_70s " in line)
    for expected in ("resolution.dx=0.005", "output.end_time=70.0",
                     "output.probes.from_time=40.0", "output.snapshot_windows.1.from=68.5"):
        assert expected in command, (expected, command)
    assert "results/sims/t21_scour/dx12mm/particles.h5" in result.stdout


def test_test_profile_end_to_end_then_nothing_to_do(workdir):
    first = snakemake(workdir, "--configfile", "config/test.yaml")
    assert first.returncode == 0, first.stderr[-3000:]
    figures = workdir / "results/figures"
    assert (figures / "dam_break_validation.png").stat().st_size > 10_000
    for name in PAPER_FIGURES:
        assert (figures / f"{name}.png").stat().st_size > 10_000, name
        assert (figures / f"{name}.pdf").stat().st_size > 5_000, name
    table = pd.read_csv(workdir / "results/tables/table2_willmott.csv", comment="#")
    assert len(table) == 8
    assert table["compared_against"].str.contains("smoke_fine").sum() == 6
    progress = (workdir / "logs/run_sph/t21_scour_smoke.log").read_text()
    assert "z_s =" in progress and "ETA" in progress
    second = snakemake(workdir, "--configfile", "config/test.yaml", "-n")
    assert second.returncode == 0
    assert "Nothing to be done" in second.stdout + second.stderr


def test_changing_one_figure_style_reruns_only_that_figure(workdir):
    if not (workdir / "results/figures/fig12_scour_profiles.png").exists():
        pytest.skip("needs the end-to-end test's outputs")
    config = workdir / "config/test.yaml"
    text = config.read_text()
    config.write_text(text.replace("  fig12_scour_profiles: {}",
                                   "  fig12_scour_profiles: {linewidth: 2.0}"))
    try:
        result = snakemake(workdir, "--configfile", "config/test.yaml", "-n")
    finally:
        config.write_text(text)
    assert result.returncode == 0, result.stderr[-2000:]
    assert planned_jobs(result) == {"plot_fig12_scour_profiles": 1, "all": 1}


def test_report_gathers_the_captions(workdir):
    if not (workdir / "results/tables/table2_willmott.csv").exists():
        pytest.skip("needs the end-to-end test's outputs")
    result = snakemake(workdir, "--configfile", "config/test.yaml", "--report", "report.zip",
                       cores=())
    assert result.returncode == 0, result.stderr[-2000:]
    assert (workdir / "report.zip").stat().st_size > 100_000


def test_lint_finds_nothing_but_the_conda_advice(workdir):
    """snakemake --lint is clean except for "Specify a conda environment or container": the
    project installs through pyproject.toml (no conda on the target machines)."""
    result = snakemake(workdir, "--lint")
    lints = [line.strip() for line in (result.stdout + result.stderr).splitlines()
             if line.strip().startswith("* ")]
    assert lints, "expected snakemake --lint to report at least the conda advice"
    assert all("conda environment or container" in line for line in lints), lints


@pytest.mark.skipif(importlib.util.find_spec("snakemake_executor_plugin_slurm") is None,
                    reason="pip install -e '.[slurm]' for the SLURM executor plugin")
def test_slurm_profile_parses(workdir):
    result = snakemake(workdir, "--profile", "profiles/slurm", "-n", cores=())
    assert result.returncode == 0, result.stderr[-2000:]
    assert planned_jobs(result)["run_sph"] >= 10
