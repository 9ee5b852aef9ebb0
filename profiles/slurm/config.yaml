# Every job of the workflow becomes one Slurm batch job, submitted by the official Slurm
# executor plugin (snakemake-executor-plugin-slurm, pinned in pyproject.toml):
#   .venv/bin/snakemake --profile profiles/slurm
# Copy this directory, fill in the two placeholders under default-resources, and keep the rest.
# tests/test_slurm.py runs this profile on a real one-node Slurm cluster.
executor: slurm
jobs: 100              # jobs queued or running at once (raise it for studies of 10^4+ variants)
latency-wait: 60       # seconds a finished job's outputs may take to appear on a shared file system
retries: 1             # one resubmission of a job lost to a node failure or preemption
keep-going: true       # a failed variant does not stop the others; rerun to redo only it
rerun-incomplete: true # a job cut off (scancel, time limit, node crash) is redone on the next run
rerun-triggers: [mtime, params, input, code]
show-failed-logs: true # a failed job's Slurm log (time limit, memory, cancel reason) is printed
scheduler: greedy
default-resources:
  mem_mb: 1000         # every rule declares its own mem_mb, runtime (minutes) and threads;
  runtime: 15          # these defaults only cover rules that do not
  # slurm_partition: "<partition>"  # your site's partition (sinfo -s); unset: the default one
  # slurm_account: "<account>"      # your project/allocation (sacctmgr show assoc user=$USER);
  #                                 # unset: the plugin guesses it from your past jobs
# Slurm's own job logs (one per job, kept only for failed jobs) next to the workflow's logs.
slurm-logdir: results/logs/slurm
