# Diagnostics of the thesis itself: its own program's choices re-run on every flat-road variant.


rule reproduction_table:
    input:
        vehicles=sorted({rec["vehicle_file"] for rec in REPRODUCTION.values()}),
        solver=SOLVER_SOURCES,
        code=f"{JOB_CODE}/reproduction_table.py",
    output:
        table="results/tables/reproduction.csv",
        meta="results/tables/reproduction.meta.json",
    params:
        reproduction=config.get("reproduction", {}),
        variants=REPRODUCTION,
        line_radii=config["line_radii_m"],
    conda:
        ENV
    log:
        "results/logs/reproduction_table.log",
    # the longest single job, needing no other: start it first so it overlaps the solves
    priority: 50
    threads: 1
    resources:
        mem_mb=1000,
        runtime=15,
    script:
        "../scripts/reproduction_table.py"


rule limits_table:
    input:
        vehicle=PLAN.limits_vehicle,
        solver=SOLVER_SOURCES,
        lib=[MAPLIB, f"{JOB_CODE}/limits_table.py"],
    output:
        table="results/tables/limits.csv",
    params:
        limits=config["limits"],
    conda:
        ENV
    log:
        "results/logs/limits_table.log",
    priority: 40
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/limits_table.py"


# Issue 15: N0 and phi10 under each printed calibration target, over the vehicles that
# calibration.csv lists (the thesis's five machines, solver.studies.calibration.CALIBRATION_VEHICLE_IDS),
# so adding another vehicle leaves it as it is; the Q placement of every vehicle whose tabled
# b_q lies off the steering axis (any vehicle may, so it reads them all, and calibrates the
# program's N0 on Grand King itself, 0.5 s).
CALIBRATION_FILES = {
    vid: VEHICLE_FILES[vid] for vid in CALIBRATION_VEHICLE_IDS if vid in VEHICLE_FILES
}


rule calibration_table:
    input:
        vehicles=sorted(CALIBRATION_FILES.values()),
        solver=SOLVER_SOURCES,
        code=f"{JOB_CODE}/calibration_table.py",
    output:
        calibration="results/tables/calibration.csv",
    params:
        vehicles=CALIBRATION_FILES,
    conda:
        ENV
    log:
        "results/logs/calibration_table.log",
    # needs no solve: start it early so it overlaps the solves
    priority: 30
    threads: 1
    resources:
        mem_mb=1000,
        runtime=15,
    script:
        "../scripts/calibration_table.py"


rule q_placement_table:
    input:
        vehicles=sorted(VEHICLE_FILES.values()),
        solver=SOLVER_SOURCES,
        code=f"{JOB_CODE}/q_placement_table.py",
    output:
        q_placement="results/tables/q_placement.csv",
    params:
        vehicles=VEHICLE_FILES,
    conda:
        ENV
    log:
        "results/logs/q_placement_table.log",
    # after the long independent jobs (20-50), before the solves and figures (0): the report
    # waits for it
    priority: 10
    threads: 1
    resources:
        mem_mb=1000,
        runtime=15,
    script:
        "../scripts/q_placement_table.py"
