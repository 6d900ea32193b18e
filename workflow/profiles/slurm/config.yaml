# Snakemake 7 profile: submit every model's `hexsweep run` as one Slurm job
# (docs/batch.md). Use with
#   snakemake -s workflow/Snakefile --profile workflow/profiles/slurm --config manifest=M.csv outdir=DIR
# Memory (--mem), time (-t) and CPUs (--cpus-per-task) come from the
# workflow's resources (mem_mb, runtime, threads); add your account and
# partition with --default-resources slurm_account=ACC slurm_partition=PART
# (without them Slurm's default partition and your default account are used).
slurm: true
# Jobs in the queue at once.
jobs: 100
# Seconds to wait for outputs written on a compute node to show up on a
# shared file system.
latency-wait: 60
# Status checks: scontrol/sacct calls per second for all jobs together.
max-status-checks-per-second: 1
# A job that failed (retries used up) does not stop the other models.
keep-going: true
# After an interrupted run, redo jobs whose outputs may be incomplete.
rerun-incomplete: true
