# Reference profile: the default profile plus T21 at dx = 5 mm (2.8 d50, 10 particles over
# h_c, 13 900 particles) over 0-70 s, the paper's phase I and its transition at 63-65 s, which
# Figs. 3-13 then show. dx = 5 mm was chosen as the finest dx whose 0-70 s projected to about
# 2 hours on 2 threads; measured since: 0-70 s in 2.53 h with the code of git 1508bde and
# 1.77 h with that of git 94283af (docs/t21_scour.md, "dx = 5 mm with the present scene"). Merged over
# config/config.yaml:
#   snakemake --cores all --configfile config/reference.yaml
profile: reference
profile_label: "reference profile: T21 at dx = 5 mm, 0-70 s"
simulations:
  t21_scour:
    threads: 2                 # the 5 mm run takes both cores; the others run beside it
    variants:
      dx5mm_70s:
        - resolution.dx=0.005
        - output.end_time=70.0
        - output.probes.from_time=40.0            # Figs. 5-6 over 40-70 s
        - output.snapshot_windows.1.from=68.5     # Figs. 7-10 at the end of the run
        - output.snapshot_windows.1.to=69.5
t21:
  main: dx5mm_70s
  table2: {model: dx12mm, reference: dx5mm_70s}
  sensitivity: [dx5mm_70s, dx12mm, dx8mm_60s, phi35, phi45, etamax0.1, cohesion0, cohesion20]
  equilibrium_time_s: 69.0     # the run ends at 70 s, before the paper's equilibrium (165 s)
  snapshot_times_s: [0.0, 2.0, 10.0, 30.0, 63.0, 65.0, 70.0]
  profile_times_s: [2.0, 10.0, 30.0, 63.0, 65.0, 69.0]
