# Used automatically by `snakemake` run from the repository root.
cores: 2
scheduler: greedy
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
printshellcmds: false
show-failed-logs: true
keep-going: false
latency-wait: 5
# Snakemake's default rate limit (100/1s) wakes the scheduler once a second per round that left
# jobs waiting, and those wake-ups add up to a core-second or two of scheduling rounds that
# start nothing (workflow/lib/main_process.py). The same ceiling, 100 job starts a second, over
# 10 s windows wakes it a tenth as often; the timers left at the end are cancelled.
max-jobs-per-timespan: "1000/10s"
