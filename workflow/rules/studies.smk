# Study tables (thesis Tables 4-4 ... 5-9), the validation table and the manifest.


rule manifest:
    input:
        code=f"{JOB_CODE}/write_manifest.py",
    output:
        "results/manifest.json",
    params:
        manifest=MANIFEST,
    conda:
        ENV
    log:
        "results/logs/manifest.log",
    localrule: True
    script:
        "../scripts/write_manifest.py"


rule comparison_table:
    input:
        maps=study_inputs("comparison", "map"),
        lines=study_inputs("comparison", "lines"),
        lib=LIB + [f"{JOB_CODE}/study_tables.py"],
    output:
        table="results/tables/comparison.csv",
    params:
        kind="comparison",
        ids=study_ids("comparison"),
        study=STUDIES.get("comparison", {"rows": []}),
        radii=config["comparison_radii_m"],
        line_radii=config["line_radii_m"],
    conda:
        ENV
    log:
        "results/logs/comparison_table.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/study_tables.py"


rule effect_table:
    input:
        maps=lambda w: study_inputs(w.study, "map"),
        lines=lambda w: study_inputs(w.study, "lines"),
        lib=LIB + [f"{JOB_CODE}/study_tables.py"],
    output:
        table="results/tables/{study}.csv",
    params:
        kind="{study}",
        ids=lambda w: study_ids(w.study),
        study=lambda w: STUDIES[w.study],
        line_radii=config["line_radii_m"],
    wildcard_constraints:
        study="perturbation|powertrain|camber|options",
    conda:
        ENV
    log:
        "results/logs/effect_table_{study}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/study_tables.py"


rule posture_table:
    input:
        maps=study_inputs("posture", "map"),
        lines=study_inputs("posture", "lines"),
        vehicle=lambda w: VEHICLE_FILES[config["posture"]["base"]],
        solver=SOLVER_SOURCES,
        lib=LIB + [f"{JOB_CODE}/study_tables.py"],
    output:
        table="results/tables/posture.csv",
    params:
        kind="posture",
        ids=study_ids("posture"),
        study=STUDIES.get("posture", {"rows": []}),
        solve=lambda w: {v: PLAN.variants[v].solve_job() for v in study_ids("posture")},
        line_radii=config["line_radii_m"],
    conda:
        ENV
    log:
        "results/logs/posture_table.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/study_tables.py"


rule validation_table:
    # The comparison rows the thesis names are solved here from their own maps and lines, not
    # read from comparison.csv, so that adding a vehicle reruns neither this nor its figures.
    input:
        tables=[t for k, t in STUDY_TABLES.items() if k != "comparison"],
        regions=variant_outputs(sorted(set(VALIDATION["regions"].values())), ["regions"]),
        comparison_maps=variant_outputs([r["id"] for r in VALIDATION["comparison"]], ["map"]),
        comparison_lines=variant_outputs([r["id"] for r in VALIDATION["comparison"]], ["lines"]),
        thesis=_validation.THESIS_VALUES,
        lib=LIB + [f"{JOB_CODE}/study_tables.py", f"{JOB_CODE}/report/validation.py"],
    output:
        table="results/tables/validation.csv",
    params:
        regions=VALIDATION["regions"],
        tables={k: t for k, t in STUDY_TABLES.items() if k != "comparison"},
        comparison={"rows": VALIDATION["comparison"], "radii": config["comparison_radii_m"],
                    "line_radii": config["line_radii_m"]} if "comparison" in STUDIES else None,
    conda:
        ENV
    log:
        "results/logs/validation_table.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/validation_table.py"
