# Run every job as a SLURM batch job through the cluster-generic executor plugin:
#   snakemake --profile profiles/slurm
# Each rule declares threads, mem_mb and runtime (minutes); they become sbatch options here.
# Jobs share results/ through the common file system (latency-wait covers NFS delays).
executor: cluster-generic
cluster-generic-submit-cmd: >-
  mkdir -p results/logs/slurm &&
  sbatch --parsable
  --job-name=corner-{rule}
  --cpus-per-task={threads}
  --mem={resources.mem_mb}
  --time={resources.runtime}
  --output=results/logs/slurm/{rule}-%j.out
cluster-generic-cancel-cmd: scancel
jobs: 100
latency-wait: 60
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
scheduler: greedy
default-resources:
  mem_mb: 1000
  runtime: 15
