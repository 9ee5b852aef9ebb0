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


# The exact limits of the validation chapter: the cases and the vehicle whose tyres are thinned.
LIMITS = {
    "whipple_roll_deg": 0.2,
    "whipple_speeds_mps": [2.0, 3.0, 4.5, 6.0, 8.0, 10.0],
    "thin_radius_m": 50.0,
    "thin_roll_deg": [5.0, 10.0, 15.0, 20.0, 25.0],
}
LIMITS_VEHICLE = VEHICLE_FILES.get("grand_king", sorted(VEHICLE_FILES.values())[0])


rule limits_table:
    input:
        vehicle=LIMITS_VEHICLE,
        solver=SOLVER_SOURCES,
        lib=MAPLIB,
    output:
        table="results/tables/limits.csv",
    params:
        limits=LIMITS,
    conda:
        ENV
    log:
        "results/logs/limits_table.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/limits_table.py"
