# The three studies (issue 16): speed against accuracy, where methods fail, model cost.
# Each case of a study is one run_study_case job (a run the solver stops is a result here);
# one rule per study gathers its cases into a CSV and a figure. The cases are made from
# config["studies"] by the helpers in common.smk.

rule run_study_case:
    """One case of a study (scoursph.steps.run_study_case): run, measure, classify."""
    input:
        scene=lambda wc: STUDIES[wc.study]["scene"],
        step=step_module("run_study_case"),
    output:
        json="results/studies/{study}/{case}.json",
    wildcard_constraints:
        # the studies with cases only: PySPH's JSONs (run_pysph_case) share the path pattern
        study="|".join(STUDY_CASES),
    params:
        overrides=lambda wc: " ".join(f"--set {shlex.quote(o)}"
                                      for o in STUDY_CASES[wc.study][wc.case][0]),
        run_dir="results/studies/{study}/runs/{case}",
        cfg=lambda wc: case_params(wc.study),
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


rule build_pysph_env:
    """PySPH in its own environment, benchmarks/.venv-pysph (builds from source: needs a C++
    compiler; studies.speed_accuracy.pysph.enabled: false leaves PySPH off the chart)."""
    input:
        script="benchmarks/peer_pysph.py",
    output:
        marker="benchmarks/.venv-pysph/built",
    log:
        "logs/studies/build_pysph_env.log",
    threads: 1
    resources:
        runtime=30,
        mem_mb=4000,
    shell:
        "cd benchmarks && python -c 'import peer_pysph; peer_pysph.ensure_pysph()' > ../{log} 2>&1 "
        "&& touch ../{output.marker}"


rule run_pysph_case:
    """PySPH's WCSPH on the dam break at one a/dx, its front against the references."""
    input:
        env="benchmarks/.venv-pysph/built",
        script="benchmarks/pysph_front.py",
        child="benchmarks/_pysph_dam_break.py",
    output:
        json="results/studies/speed_accuracy_pysph/pysph_a{across}.json",
    log:
        "logs/studies/pysph_a{across}.log",
    threads: 1
    resources:
        runtime=60,
        mem_mb=4000,
    shell:
        "cd benchmarks && python pysph_front.py --across {wildcards.across} --threads {threads} "
        "--out ../{output.json} > ../{log} 2>&1"


rule make_study_speed_accuracy:
    """Error against wall time: dam-break variants and T21 resolutions, with the Pareto front."""
    input:
        cases=study_case_files("speed_accuracy"),
        pysph=pysph_case_files(),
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
    """The stability map (Courant x c0/U_max) and the pressure noise of the dam break; the
    T21 bed's pressure scatter over the same settings and eta_max."""
    input:
        cases=study_case_files("stability"),
        t21_cases=study_case_files("stability_t21"),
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
                        t21_cases={c: meta for c, (_, meta)
                                   in STUDY_CASES["stability_t21"].items()},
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


