# Helpers only.
import json
import shlex
from pathlib import Path

import yaml



def step_shell(name="{params.module}"):
    """`python -m scoursph.steps.NAME` with the files as --in/--out NAME=PATH and the config
    slice as one JSON --params (see src/scoursph/steps/common.py). Rules made in a loop pass
    the module as params.module (a loop variable in shell: would be read after the loop)."""
    return (f"NUMBA_NUM_THREADS={{threads}} python -m scoursph.steps.{name} {{params.io}} "
            "--params {params.cfg:q} > {log} 2>&1")


PAPER_FIGURES = {
    "fig02_setup": 2, "fig03_snapshots": 3, "fig04_velocity_hole": 4,
    "fig05_turbulence_intensity": 5, "fig06_tke": 6, "fig07_vorticity_streamlines": 7,
    "fig08_okubo_weiss_early": 8, "fig09_okubo_weiss_equilibrium": 9,
    "fig10_convective_acceleration": 10, "fig11_regime_diagram": 11,
    "fig12_scour_profiles": 12, "fig13_scour_evolution": 13, "sensitivity_scour": None,
}
T21 = config["t21"]
T21_SIM = T21["simulation"]
SWEEP = "regime_sweep"


def sim_dir(simulation, variant):
    return f"results/sims/{simulation}/{variant}"


def step_module(name):
    """The step module's file, declared as an input so that editing it reruns the rule."""
    return f"src/scoursph/steps/{name}.py"


def variant_overrides(wildcards):
    return config["simulations"][wildcards.simulation]["variants"][wildcards.variant]


def figure_particles(figure):
    """particles.h5 of the simulation variant that a figure reads."""
    fig = config["figures"][figure]
    return f"{sim_dir(fig['simulation'], fig['variant'])}/particles.h5"


def sweep_overrides(sweep, point):
    """--set overrides of the rigid-bed drop scene for one (Fr1, h2/h1) point of the sweep
    (scoursph.scene.jump_variants): inflow h1 at Fr1, outlet h2 = (h2/h1) h1."""
    from scoursph.scene.jump_variants import drop_point_overrides

    froude, ratio = SWEEP_POINTS[point]
    scene = yaml.safe_load(open(sweep["scene"]))
    return [*sweep["common"],
            *drop_point_overrides(scene, sweep["h1_m"], sweep["drop_m"], froude, ratio)]


SWEEP_POINTS = {p["name"]: (p["Fr1"], p["depth_ratio"]) for p in config["regime_sweep"]["points"]}
# The sweep's points are variants of one more simulation, so that run_sph runs them as any other.
config["simulations"][SWEEP] = {
    "scene": config["regime_sweep"]["scene"],
    "variants": {p: sweep_overrides(config["regime_sweep"], p)
                 for p in SWEEP_POINTS}}


def cli_args(flag, files):
    return " ".join(f"{flag} {shlex.quote(f'{name}={path}')}" for name, path in files.items()
                    if name not in ("step", "code"))


def step_io(wildcards, input, output):
    """--in NAME=PATH ... --out NAME=PATH ... for a step module (its code files left out)."""
    named_in = {name: " ".join(value) if isinstance(value, list) else value
                for name, value in input.items()}
    return f'{cli_args("--in", named_in)} {cli_args("--out", dict(output.items()))}'


def params_json(*slices, **extra):
    """The config slice that one step sees, as JSON (the profile, then the slices merged)."""
    merged = {"profile": config["profile"], "profile_label": config["profile_label"]}
    for part in slices:
        merged.update(part)
    merged.update(extra)
    return json.dumps(merged, sort_keys=True)


def figure_params(name, extra=None):
    """Shared style, the figure's own style and the data slice ``extra`` it draws."""
    return params_json(config["figures"]["style"], extra or {}, config["figures"].get(name, {}),
                       figure=name)


def measured(filename, key):
    """{key: path} of a laboratory data file in measurements_dir if a user supplied it."""
    path = Path(config["measurements_dir"]) / filename
    return {key: str(path)} if path.is_file() else {}


def diag(simulation, variant, name):
    return f"results/diagnostics/{simulation}/{variant}/{name}"


def t21_diag(name, variant=None):
    return diag(T21_SIM, variant or T21["main"], name)


def grids(simulation, variant):
    return f"results/grids/{simulation}/{variant}.nc"


def figure_code(name):
    """The figure module(s) and the shared style a figure step draws with (editing reruns it)."""
    source = {"fig05_turbulence_intensity": "fig05_06_turbulence", "fig06_tke": "fig05_06_turbulence",
              "fig08_okubo_weiss_early": "fig08_09_okubo_weiss",
              "fig09_okubo_weiss_equilibrium": "fig08_09_okubo_weiss"}.get(name, name)
    files = [f"src/scoursph/figures/{source}.py", "src/scoursph/figures/style.py"]
    if name in ("fig04_velocity_hole", "fig07_vorticity_streamlines", "fig08_okubo_weiss_early",
                "fig09_okubo_weiss_equilibrium", "fig10_convective_acceleration"):
        files.append("src/scoursph/figures/field_maps.py")
    return files


def figure_outputs(name):
    caption = f"../report/{name}.rst"
    return {"png": report(f"results/figures/{name}.png", caption=caption, category="paper"),
            "pdf": f"results/figures/{name}.pdf"}


def all_paper_outputs():
    return ([f"results/figures/{name}.{ext}" for name in PAPER_FIGURES for ext in ("png", "pdf")]
            + ["results/tables/table2_willmott.csv", "results/tables/table2_willmott.md"])


def run_threads(wildcards):
    """numba threads of a run_sph job: 1 for a sweep point, else the simulation's threads,
    else run_threads, else every core."""
    if wildcards.simulation == SWEEP:
        return 1
    return (config["simulations"][wildcards.simulation].get("threads")
            or config.get("run_threads") or workflow.cores)


def run_priority(wildcards):
    """Scheduling priority of a run_sph job: the T21 runs, each far longer than any other job,
    start first, the costliest first, so that the pipeline's other jobs fill the cores around
    them. A run's cost goes as end_time / dx^3 (particles as 1 / dx^2, steps as 1 / dx): 10
    plus the seconds of flow it simulates counted at dx = 12.5 mm."""
    if wildcards.simulation != T21["simulation"]:
        return 0
    with open(config["simulations"][wildcards.simulation]["scene"]) as f:
        scene = yaml.safe_load(f)
    settings = dict(o.split("=", 1) for o in variant_overrides(wildcards))
    dx = float(settings.get("resolution.dx", scene["resolution"]["dx"]))
    end_time = float(settings.get("output.end_time", scene["output"]["end_time"]))
    return 10 + round(end_time * (0.0125 / dx) ** 3)


# ---- the studies (workflow/rules/studies.smk) ----
STUDIES = config["studies"]


def dam_break_dx(a_over_dx):
    return f"resolution.dx={STUDIES['column_width_m'] / a_over_dx:.6g}"


def speed_accuracy_cases():
    """{case: (overrides, meta)}: the paper's method at each a/dx, each variant at one a/dx."""
    spec = STUDIES["speed_accuracy"]
    cases = {f"paper_a{n}": ([*spec["common"], dam_break_dx(n)],
                             {"variant": "paper", "a_over_dx": n})
             for n in spec["resolutions"]}
    n = spec["variants_at"]
    for variant in spec["variants"]:
        cases[f"{variant['name']}_a{n}"] = ([*spec["common"], dam_break_dx(n),
                                             *variant["overrides"]],
                                            {"variant": variant["name"], "a_over_dx": n})
    return cases


# the one-setting variations of a stability study: config key -> scene override
STABILITY_SETTINGS = {"density_diffusion": "numerics.density_diffusion",
                      "h_over_dx": "resolution.h_over_dx",
                      "eta_max": "materials.sand.eta_max"}


def stability_cases(name):
    """{case: (overrides, meta)}: the grid of Courant number x c0/U_max, then one setting at a
    time (STABILITY_SETTINGS) at the point ``at`` of the grid. The dam-break study sets dx by
    a_over_dx, the T21 study in its common overrides."""
    spec = STUDIES[name]
    base = [*spec["common"]]
    if "a_over_dx" in spec:
        base.append(dam_break_dx(spec["a_over_dx"]))

    def setting(courant, ratio):
        return [f"numerics.courant={courant}", f"sound_speed.mach={1.0 / ratio:.6g}"]

    cases = {}
    for courant in spec["courant"]:
        for ratio in spec["sound_speed_ratio"]:
            cases[f"cfl{courant}_c{ratio}"] = (
                [*base, *setting(courant, ratio)],
                {"study_axis": "grid", "courant": courant, "sound_speed_ratio": ratio,
                 "value": float("nan")})
    at = spec["at"]
    for key, override in STABILITY_SETTINGS.items():
        for value in spec.get(key, []):
            cases[f"{key}{value}"] = (
                [*base, *setting(at["courant"], at["sound_speed_ratio"]), f"{override}={value}"],
                {"study_axis": key, "courant": at["courant"],
                 "sound_speed_ratio": at["sound_speed_ratio"], "value": value})
    return cases


STUDY_CASES = {"speed_accuracy": speed_accuracy_cases(), "stability": stability_cases("stability"),
               "stability_t21": stability_cases("stability_t21")}
CASE_PARAMS = {"column_width_m": STUDIES["column_width_m"], "reference_dir": config["reference_dir"],
               "rho_ref_kg_m3": 1000.0, "sensor": STUDIES["far_wall_sensor"]}


def case_params(study):
    """What run_study_case measures in a case of this study (dam break or T21 bed)."""
    spec = STUDIES[study]
    return params_json(CASE_PARAMS, measure=spec.get("measure", "dam_break"),
                       from_time_s=spec.get("from_time_s", 0.0))


def pysph_case_files():
    """The PySPH runs of the speed-accuracy study, if switched on."""
    spec = STUDIES["speed_accuracy"].get("pysph", {})
    if not spec.get("enabled", False):
        return []
    return [f"results/studies/speed_accuracy_pysph/pysph_a{n}.json" for n in spec["resolutions"]]


def study_case_files(study):
    return [f"results/studies/{study}/{case}.json" for case in STUDY_CASES[study]]
T21_STUDY = STUDIES["speed_accuracy"]
STUDY_OUTPUTS = ["results/figures/study_speed_accuracy.png",
                 "results/figures/study_stability.png", "results/figures/model_cost.png"]
