# Diagnostics of the thesis itself: its own program's choices re-run on every flat-road variant.


rule reproduction_table:
    input:
        manifest="results/manifest.json",
        vehicles=sorted(VEHICLE_FILES.values()),
        solver=SOLVER_SOURCES,
        lib=MAPLIB,
    output:
        table="results/tables/reproduction.csv",
        meta="results/tables/reproduction.meta.json",
    params:
        reproduction=lookup(dpath="reproduction", within=config, default={}),
    conda:
        ENV
    log:
        "results/logs/reproduction_table.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=15,
    script:
        "../scripts/reproduction_table.py"
