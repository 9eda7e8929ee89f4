# scoursph pipeline: `snakemake --cores all` rebuilds every output of the default profile;
# `--configfile config/test.yaml` is the quick look, `config/paper.yaml` the paper's resolution.
from snakemake.utils import min_version, validate

min_version("9.0")


configfile: "config/config.yaml"


validate(config, "workflow/schemas/config.schema.yaml")


wildcard_constraints:
    simulation="[^/]+",
    variant="[^/]+",
    study="[^/]+",
    case="[^/]+",


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/diagnostics.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/tables.smk"
include: "workflow/rules/studies.smk"


rule all:
    input:
        "results/figures/dam_break_validation.png",
        "results/figures/sill_flow_field.png",
        all_paper_outputs(),
        STUDY_OUTPUTS,
