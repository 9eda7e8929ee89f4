rule run_sph:
    """Run one scene variant (scoursph.steps.run_sph), resuming from its newest checkpoint.

    Checkpoints live in results/checkpoints/{simulation}/{variant}, outside the declared outputs,
    because Snakemake deletes the outputs of a failed job: a killed rebuild resumes there.
    """
    input:
        scene=lambda wc: config["simulations"][wc.simulation]["scene"],
        step=step_module("run_sph"),
    output:
        particles="results/sims/{simulation}/{variant}/particles.h5",
        log_jsonl="results/sims/{simulation}/{variant}/log.jsonl",
        records="results/sims/{simulation}/{variant}/records.h5",
    params:
        overrides=lambda wc: " ".join(f"--set {shlex.quote(o)}" for o in variant_overrides(wc)),
        out_dir=lambda wc: sim_dir(wc.simulation, wc.variant),
        checkpoints=lambda wc: f"results/checkpoints/{wc.simulation}/{wc.variant}",
    log:
        "logs/run_sph/{simulation}_{variant}.log",
    benchmark:
        "logs/run_sph/{simulation}_{variant}.benchmark.tsv"
    threads: run_threads
    priority: run_priority
    resources:
        runtime=lambda wc: 30 if wc.simulation == SWEEP else 240,
        mem_mb=4000,
    shell:
        "NUMBA_NUM_THREADS={threads} python -m scoursph.steps.run_sph {input.scene} "
        "{params.out_dir} {params.overrides} --checkpoint-dir {params.checkpoints} --resume "
        "> {log} 2>&1"


rule interpolate_grid:
    """Every snapshot of a run to a regular (x, z) grid, one NetCDF file (scoursph.post.grid)."""
    input:
        particles="results/sims/{simulation}/{variant}/particles.h5",
        step=step_module("interpolate_grid"),
    output:
        grids="results/grids/{simulation}/{variant}.nc",
    params:
        io=step_io,
        cfg=params_json(config["grid"]),
    log:
        "logs/interpolate_grid/{simulation}_{variant}.log",
    benchmark:
        "logs/interpolate_grid/{simulation}_{variant}.benchmark.tsv"
    threads: 1
    resources:
        runtime=30,
        mem_mb=4000,
    shell:
        step_shell("interpolate_grid")
