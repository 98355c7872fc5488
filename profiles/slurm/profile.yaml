# Run the pipeline on a SLURM cluster, one cluster job per Snakemake job:
#   snakemake --profile profiles/slurm            (needs snakemake-executor-plugin-slurm:
#                                                  pip install -e '.[slurm]')
# Snakemake 9 reads profile.yaml here (config.yaml in Snakemake 8). Set your account and
# partition below or per run: --default-resources slurm_account=... slurm_partition=...
executor: slurm
jobs: 100                  # cluster jobs in flight at once
latency-wait: 60           # seconds to wait for outputs on a shared file system
retries: 1
printshellcmds: true
default-resources:
  runtime: 10              # minutes
  mem_mb: 2000
  cpus_per_task: 1
  # slurm_account: my_account
  # slurm_partition: my_partition
set-resources:             # per rule; a large sweep in config/config.yaml mostly grows these
  profiles:
    runtime: 10
    mem_mb: 2000
  tau:
    runtime: 20
    mem_mb: 4000
  velocity:
    runtime: 10
    mem_mb: 2000
  height:
    runtime: 10
    mem_mb: 2000
  settling:
    runtime: 10
    mem_mb: 2000
