# Used automatically by `snakemake` run from the repository root.
cores: 2
scheduler: greedy
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
printshellcmds: false
show-failed-logs: true
keep-going: false
latency-wait: 5
