rule compute_scour_metrics:
    """Bed and scour records of a run, and its state at equilibrium vs Table 1."""
    input:
        records="results/sims/{simulation}/{variant}/records.h5",
        grids="results/grids/{simulation}/{variant}.nc",
        step=step_module("compute_scour_metrics"),
    output:
        scour="results/diagnostics/{simulation}/{variant}/scour.csv",
        bed="results/diagnostics/{simulation}/{variant}/bed.nc",
        summary="results/diagnostics/{simulation}/{variant}/summary.json",
    params:
        io=step_io,
        cfg=params_json({k: T21[k] for k in ("equilibrium_time_s", "z_s_m", "h_s_m")}),
    log:
        "logs/compute_scour_metrics/{simulation}_{variant}.log",
    benchmark:
        "logs/compute_scour_metrics/{simulation}_{variant}.benchmark.tsv"
    threads: 1
    resources:
        runtime=10,
        mem_mb=2000,
    shell:
        step_shell("compute_scour_metrics")


rule compute_flow_diagnostics:
    """Vorticity, Okubo-Weiss, stream function, Eq. 10 at two instants; the mean velocity."""
    input:
        grids="results/grids/{simulation}/{variant}.nc",
        step=step_module("compute_flow_diagnostics"),
    output:
        flow="results/diagnostics/{simulation}/{variant}/flow.nc",
    params:
        io=step_io,
        cfg=params_json({k: T21[k] for k in ("early_time_s", "equilibrium_time_s",
                                             "mean_window_s")}),
    log:
        "logs/compute_flow_diagnostics/{simulation}_{variant}.log",
    benchmark:
        "logs/compute_flow_diagnostics/{simulation}_{variant}.benchmark.tsv"
    threads: 1
    resources:
        runtime=10,
        mem_mb=4000,
    shell:
        step_shell("compute_flow_diagnostics")


rule compute_turbulence_statistics:
    """U', W' and K / U_c^2 at the probes, placed at x / x_s and Z / z_s."""
    input:
        records="results/sims/{simulation}/{variant}/records.h5",
        summary="results/diagnostics/{simulation}/{variant}/summary.json",
        step=step_module("compute_turbulence_statistics"),
    output:
        turbulence="results/diagnostics/{simulation}/{variant}/turbulence.nc",
    params:
        io=step_io,
        cfg=params_json({k: T21[k] for k in ("u_c_m_s", "z_s_m")}),
    log:
        "logs/compute_turbulence_statistics/{simulation}_{variant}.log",
    benchmark:
        "logs/compute_turbulence_statistics/{simulation}_{variant}.benchmark.tsv"
    threads: 1
    resources:
        runtime=10,
        mem_mb=2000,
    shell:
        step_shell("compute_turbulence_statistics")


rule classify_jumps:
    """Jump type, Fr1 and h2/h1 at every grid time (T21 run or a sweep point)."""
    input:
        grids="results/grids/{simulation}/{variant}.nc",
        step=step_module("classify_jumps"),
    output:
        jumps="results/diagnostics/{simulation}/{variant}/jumps.csv",
    params:
        io=step_io,
        cfg=lambda wc: params_json(config["regime_sweep"]["jump"]) if wc.simulation == SWEEP
        else params_json(T21["jump"], follow_deepest=True),
    log:
        "logs/classify_jumps/{simulation}_{variant}.log",
    benchmark:
        "logs/classify_jumps/{simulation}_{variant}.benchmark.tsv"
    threads: 1
    resources:
        runtime=10,
        mem_mb=2000,
    shell:
        step_shell("classify_jumps")


rule fit_regime_boundary:
    """The sweep's points in the (Fr1, h2/h1) plane and the logarithmic boundary between them."""
    input:
        jumps=expand("results/diagnostics/{simulation}/{variant}/jumps.csv",
                     simulation=SWEEP, variant=list(SWEEP_POINTS)),
        step=step_module("fit_regime_boundary"),
    output:
        points="results/diagnostics/regime_sweep/regime.csv",
        boundary="results/diagnostics/regime_sweep/boundary.json",
    params:
        io=step_io,
        # a list in the inputs' order: the JSON's sorted keys would reorder a mapping
        cfg=params_json(settle_time_s=config["regime_sweep"]["settle_time_s"],
                        points=[[name, *imposed] for name, imposed in SWEEP_POINTS.items()],
                        axes=config["regime_sweep"].get("axes", "imposed")),
    log:
        "logs/fit_regime_boundary.log",
    benchmark:
        "logs/fit_regime_boundary.benchmark.tsv"
    threads: 1
    resources:
        runtime=5,
        mem_mb=1000,
    shell:
        step_shell("fit_regime_boundary")
