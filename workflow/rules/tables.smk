TABLE2 = T21["table2"]
# With laboratory data in measurements_dir the main run is compared with them; without, the
# model run with the finest-resolution run (labelled so in the table).
TABLE2_MEASURED = {**measured("bed_profile.csv", "measured_bed"),
                   **measured("velocity.csv", "measured_velocity"),
                   **measured("turbulence.csv", "measured_turbulence")}
TABLE2_MODEL = T21["main"] if TABLE2_MEASURED else TABLE2["model"]


rule make_table2_willmott:
    """Table 2: the Willmott index of bed, velocity and turbulence, and Table 1's z_s, h_s."""
    input:
        model_grids=grids(T21_SIM, TABLE2_MODEL),
        model_bed=t21_diag("bed.nc", TABLE2_MODEL),
        summary=t21_diag("summary.json"),
        **(TABLE2_MEASURED or {"reference_grids": grids(T21_SIM, TABLE2["reference"]),
                               "reference_bed": t21_diag("bed.nc", TABLE2["reference"])}),
        step=step_module("make_table2_willmott"),
    output:
        csv=report("results/tables/table2_willmott.csv", caption="../report/table2_willmott.rst",
                   category="paper"),
        md="results/tables/table2_willmott.md",
    params:
        io=step_io,
        cfg=params_json({k: T21[k] for k in ("equilibrium_time_s", "mean_window_s", "u_c_m_s")},
                        window=T21["hole"], model_label=TABLE2_MODEL,
                        reference_label=TABLE2["reference"]),
    log:
        "logs/make_table2_willmott.log",
    benchmark:
        "logs/make_table2_willmott.benchmark.tsv"
    threads: 1
    resources:
        runtime=10,
        mem_mb=4000,
    shell:
        step_shell("make_table2_willmott")
