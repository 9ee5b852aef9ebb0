# Diagnostics of the thesis itself: its own program's choices re-run on every flat-road variant.


def _reproduction_scope():
    """Flat-road variants of the vehicles the thesis publishes phi10 for (config)."""
    block = config.get("reproduction") or {}
    vehicles = set(block.get("vehicles", []))
    keep = {}
    for vid, rec in sorted(VARIANTS.items()):
        if (rec["vehicle"] in vehicles and rec["bank_deg"] == 0
                and (rec["geometry"], rec["equations"]) == (GEOMETRY, EQUATIONS)):
            keep[vid] = {k: rec[k] for k in ("id", "vehicle", "spec", "vehicle_file")}
    return keep


REPRODUCTION = _reproduction_scope()


rule reproduction_table:
    input:
        vehicles=sorted({rec["vehicle_file"] for rec in REPRODUCTION.values()}),
        solver=SOLVER_SOURCES,
        lib=MAPLIB,
    output:
        table="results/tables/reproduction.csv",
        meta="results/tables/reproduction.meta.json",
    params:
        reproduction=lookup(dpath="reproduction", within=config, default={}),
        variants=REPRODUCTION,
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
