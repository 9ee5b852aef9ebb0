# One job per variant: its map, its characteristic lines and its region table.


wildcard_constraints:
    variant=VARIANT_RE,


rule solve_variant:
    input:
        vehicle=lambda w: solve_job(w)["vehicle_file"],
        solver=SOLVER_SOURCES,
        lib=[MAPLIB, f"{JOB_CODE}/solve_variant.py"],
    output:
        map="results/maps/{variant}.csv",
        lines="results/lines/{variant}.json",
        regions="results/tables/regions_{variant}.csv",
    params:
        id="{variant}",
        variant=solve_job,
    conda:
        ENV
    log:
        "results/logs/solve_variant/{variant}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=15,
    script:
        "../scripts/solve_variant.py"
