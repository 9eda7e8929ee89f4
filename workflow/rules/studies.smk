# The three studies (issue 16): speed against accuracy, where methods fail, model cost.
# Each case of a study is one run_study_case job (a run the solver stops is a result here);
# one rule per study gathers its cases into a CSV and a figure.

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


def stability_cases():
    """{case: (overrides, meta)}: the grid of Courant number x c0/U_max, then one setting at a
    time (density diffusion, h/dx) at the point ``at`` of the grid."""
    spec = STUDIES["stability"]
    base = [*spec["common"], dam_break_dx(spec["a_over_dx"])]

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
    for key, override in (("density_diffusion", "numerics.density_diffusion"),
                          ("h_over_dx", "resolution.h_over_dx")):
        for value in spec.get(key, []):
            cases[f"{key}{value}"] = (
                [*base, *setting(at["courant"], at["sound_speed_ratio"]), f"{override}={value}"],
                {"study_axis": key, "courant": at["courant"],
                 "sound_speed_ratio": at["sound_speed_ratio"], "value": value})
    return cases


STUDY_CASES = {"speed_accuracy": speed_accuracy_cases(), "stability": stability_cases()}
CASE_PARAMS = {"column_width_m": STUDIES["column_width_m"], "reference_dir": config["reference_dir"],
               "rho_ref_kg_m3": 1000.0, "sensor": STUDIES["far_wall_sensor"]}


def study_case_files(study):
    return [f"results/studies/{study}/{case}.json" for case in STUDY_CASES[study]]


rule run_study_case:
    """One case of a study (scoursph.steps.run_study_case): run, measure, classify."""
    input:
        scene=lambda wc: STUDIES[wc.study]["scene"],
        step=step_module("run_study_case"),
    output:
        json="results/studies/{study}/{case}.json",
    params:
        overrides=lambda wc: " ".join(f"--set {shlex.quote(o)}"
                                      for o in STUDY_CASES[wc.study][wc.case][0]),
        run_dir="results/studies/{study}/runs/{case}",
        cfg=params_json(CASE_PARAMS),
    log:
        "logs/studies/{study}_{case}.log",
    benchmark:
        "logs/studies/{study}_{case}.benchmark.tsv"
    threads: 1
    resources:
        runtime=30,
        mem_mb=3000,
    shell:
        "rm -rf {params.run_dir} && NUMBA_NUM_THREADS={threads} python -m "
        "scoursph.steps.run_study_case {input.scene} {params.run_dir} {output.json} "
        "{params.overrides} --params {params.cfg:q} > {log} 2>&1"


T21_STUDY = STUDIES["speed_accuracy"]


rule make_study_speed_accuracy:
    """Error against wall time: dam-break variants and T21 resolutions, with the Pareto front."""
    input:
        cases=study_case_files("speed_accuracy"),
        t21_runs=[f"{sim_dir(T21_SIM, v)}/particles.h5" for v in T21_STUDY["t21_variants"]],
        step=step_module("make_study_speed_accuracy"),
    output:
        csv=report("results/tables/study_speed_accuracy.csv",
                   caption="../report/study_speed_accuracy.rst", category="studies"),
        png=report("results/figures/study_speed_accuracy.png",
                   caption="../report/study_speed_accuracy.rst", category="studies"),
    params:
        io=step_io,
        cfg=params_json(config["figures"]["style"], figure="study_speed_accuracy",
                        cases={c: meta for c, (_, meta) in STUDY_CASES["speed_accuracy"].items()},
                        t21_reference=T21_STUDY["t21_reference"]),
    log:
        "logs/make_study_speed_accuracy.log",
    threads: 1
    resources:
        runtime=10,
        mem_mb=3000,
    shell:
        step_shell("make_study_speed_accuracy")


rule make_study_stability:
    """The stability map (Courant x c0/U_max) and the pressure noise of the dam break."""
    input:
        cases=study_case_files("stability"),
        step=step_module("make_study_stability"),
    output:
        csv=report("results/tables/study_stability.csv",
                   caption="../report/study_stability.rst", category="studies"),
        png=report("results/figures/study_stability.png",
                   caption="../report/study_stability.rst", category="studies"),
    params:
        io=step_io,
        cfg=params_json(config["figures"]["style"], figure="study_stability",
                        cases={c: meta for c, (_, meta) in STUDY_CASES["stability"].items()},
                        noise_courant=STUDIES["stability"]["at"]["courant"],
                        noise_sound_speed_ratio=STUDIES["stability"]["at"]["sound_speed_ratio"],
                        grid_density_diffusion=STUDIES["stability"]["grid_density_diffusion"]),
    log:
        "logs/make_study_stability.log",
    threads: 1
    resources:
        runtime=10,
        mem_mb=3000,
    shell:
        step_shell("make_study_stability")


rule make_model_cost:
    """Which sweeps and terms each scene runs, their cost, and what dropping a term changes."""
    input:
        speed_accuracy="results/tables/study_speed_accuracy.csv",
        step=step_module("make_model_cost"),
    output:
        csv=report("results/tables/model_cost.csv", caption="../report/model_cost.rst",
                   category="studies"),
        png=report("results/figures/model_cost.png", caption="../report/model_cost.rst",
                   category="studies"),
    params:
        io=step_io,
        cfg=params_json(config["figures"]["style"], STUDIES["model_cost"], figure="model_cost"),
    log:
        "logs/make_model_cost.log",
    threads: 1
    resources:
        runtime=10,
        mem_mb=4000,
    shell:
        step_shell("make_model_cost")


STUDY_OUTPUTS = ["results/figures/study_speed_accuracy.png",
                 "results/figures/study_stability.png", "results/figures/model_cost.png"]
