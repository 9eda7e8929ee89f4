# Snakemake profile for a SLURM cluster (pip install -e '.[slurm]'):
#     snakemake --profile profiles/slurm
# Each rule is one SLURM job; its threads become --cpus-per-task and its resources (runtime in
# minutes, mem_mb) the job's limits. Set slurm_account / slurm_partition for your site here or
# on the command line: --default-resources slurm_account=ACCOUNT slurm_partition=PARTITION
executor: slurm
jobs: 50
latency-wait: 60
printshellcmds: true
rerun-triggers: [mtime, params, input, code]
retries: 1                     # a run_sph job that hits its time limit resumes from its checkpoint
config:
  - run_threads=8              # threads of each T21 run (the sweep's points take 1)
default-resources:
  runtime: 30
  mem_mb: 4000
set-resources:
  run_sph:
    runtime: 720               # minutes: the paper profile's 2 mm T21 run, resumed if cut off
    mem_mb: 16000
  interpolate_grid:
    runtime: 60
    mem_mb: 16000
  make_table2_willmott:
    mem_mb: 16000
