# Issue 9: global sensitivity (Sobol' indices over `chunks` jobs, Morris screening, a tornado)
# and battery placement. The plan (workflow/lib/plan.py) has checked both blocks at parse time;
# each job gets only the parameters it depends on, so editing the sample size reruns the
# chunks and the estimate only, and editing the envelope reruns the placement only.

# The chunks, screening and sweeps are the run's longest jobs and need no solve (the Sobol'
# estimate only the chunks): they start before the solves (priority 20, after the diagnostics'
# 30-50), so the run does not end with them and the figures waiting on them while a core
# stands idle.
LONG_JOBS_PRIORITY = 20
SENSITIVITY = PLAN.sensitivity
PLACEMENT = PLAN.placement
SENS_CHUNKS = SENSITIVITY.get("chunks", 0)
# each job's parameters without the vehicle file (an input of the job)
SENS_PARAMS = {
    job: {k: v for k, v in SENSITIVITY.get(job, {}).items() if k != "vehicle_file"}
    for job in ("morris", "tornado")
}
SENSITIVITY_TARGETS = (
    [
        "results/sensitivity/indices.csv",
        "results/sensitivity/convergence.csv",
        "results/sensitivity/summary.json",
        "results/sensitivity/morris.csv",
        "results/sensitivity/tornado.csv",
    ]
    if SENSITIVITY
    else []
) + (
    [
        "results/figures/sensitivity/indices.png",
        "results/figures/sensitivity/convergence.png",
        "results/figures/sensitivity/tornado.png",
    ]
    if SENSITIVITY
    else []
) + (
    ["results/placement/placement.csv"]
    + [f"results/figures/placement/{v}.png" for v in PLACEMENT.get("variants", {})]
    if PLACEMENT
    else []
)


# The design's own parameters only: editing the outputs or the vehicle reruns the chunks, not
# the design.
SENS_DESIGN_KEYS = ("bounds", "sample_size", "seed")


rule sensitivity_design:
    input:
        solver=SOLVER_SOURCES,
        code=f"{JOB_CODE}/sensitivity_design.py",
    output:
        rows="results/sensitivity/design.npy",
    params:
        design={k: SENSITIVITY.get("design", {}).get(k) for k in SENS_DESIGN_KEYS},
    conda:
        ENV
    log:
        "results/logs/sensitivity/design.log",
    priority: LONG_JOBS_PRIORITY + 1  # the chunks wait for it
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/sensitivity_design.py"


rule sensitivity_chunk:
    input:
        design="results/sensitivity/design.npy",
        vehicle=SENSITIVITY.get("design", {}).get("vehicle_file", []),
        solver=SOLVER_SOURCES,
        code=f"{JOB_CODE}/sensitivity_chunk.py",
    output:
        table="results/sensitivity/chunks/{chunk}-of-{chunks}.csv",
    params:
        design=SENSITIVITY.get("design"),
        chunks=SENS_CHUNKS,
        chunk="{chunk}",
    wildcard_constraints:
        chunk=r"\d+",
        chunks=r"\d+",
    conda:
        ENV
    log:
        "results/logs/sensitivity/chunk_{chunk}-of-{chunks}.log",
    priority: LONG_JOBS_PRIORITY
    threads: 1
    resources:
        mem_mb=2000,
        runtime=60,
    script:
        "../scripts/sensitivity_chunk.py"


rule sensitivity_estimate:
    input:
        chunks=[
            f"results/sensitivity/chunks/{i}-of-{SENS_CHUNKS}.csv" for i in range(SENS_CHUNKS)
        ],
        code=f"{JOB_CODE}/sensitivity_estimate.py",
    output:
        indices="results/sensitivity/indices.csv",
        convergence="results/sensitivity/convergence.csv",
        summary="results/sensitivity/summary.json",
    params:
        design=SENSITIVITY.get("design"),
        estimate=SENSITIVITY.get("estimate"),
    conda:
        ENV
    log:
        "results/logs/sensitivity/estimate.log",
    priority: LONG_JOBS_PRIORITY
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/sensitivity_estimate.py"


rule sensitivity_morris:
    input:
        vehicle=SENSITIVITY.get("design", {}).get("vehicle_file", []),
        solver=SOLVER_SOURCES,
        code=f"{JOB_CODE}/sensitivity_screening.py",
    output:
        table="results/sensitivity/morris.csv",
    params:
        method="morris",
        **SENS_PARAMS["morris"],
    conda:
        ENV
    log:
        "results/logs/sensitivity/morris.log",
    priority: LONG_JOBS_PRIORITY
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/sensitivity_screening.py"


rule sensitivity_tornado:
    input:
        vehicle=SENSITIVITY.get("design", {}).get("vehicle_file", []),
        solver=SOLVER_SOURCES,
        code=f"{JOB_CODE}/sensitivity_screening.py",
    output:
        table="results/sensitivity/tornado.csv",
    params:
        method="tornado",
        **SENS_PARAMS["tornado"],
    conda:
        ENV
    log:
        "results/logs/sensitivity/tornado.log",
    priority: LONG_JOBS_PRIORITY
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/sensitivity_screening.py"


rule sensitivity_figures:
    input:
        indices="results/sensitivity/indices.csv",
        convergence="results/sensitivity/convergence.csv",
        summary="results/sensitivity/summary.json",
        tornado="results/sensitivity/tornado.csv",
        code=[
            "matplotlibrc",
            "solver/io/__init__.py",
            f"{JOB_CODE}/__init__.py",
            f"{JOB_CODE}/sensitivity_figures.py",
        ],
    output:
        indices="results/figures/sensitivity/indices.png",
        convergence="results/figures/sensitivity/convergence.png",
        tornado="results/figures/sensitivity/tornado.png",
    conda:
        ENV
    log:
        "results/logs/sensitivity/figures.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/sensitivity_figures.py"


rule placement_sweep:
    input:
        vehicle=PLACEMENT.get("vehicle_file", []),
        solver=SOLVER_SOURCES,
        code=f"{JOB_CODE}/placement_sweep.py",
    output:
        grid="results/placement/{pvariant}.csv",
        summary="results/placement/{pvariant}.json",
    params:
        variant="{pvariant}",
        spec=lambda w: PLACEMENT["variants"][w.pvariant]["spec"],
        label=lambda w: PLACEMENT["variants"][w.pvariant]["label"],
        positions=PLACEMENT.get("positions"),
        envelope=PLACEMENT.get("envelope"),
        grid_points=PLACEMENT.get("grid_points"),
        front_share=PLACEMENT.get("front_share"),
        seed=PLACEMENT.get("seed"),
    wildcard_constraints:
        pvariant="|".join(PLACEMENT.get("variants", {})) or "none",
    conda:
        ENV
    log:
        "results/logs/placement/{pvariant}.log",
    priority: LONG_JOBS_PRIORITY
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    script:
        "../scripts/placement_sweep.py"


rule placement_figures:
    input:
        grids=[f"results/placement/{v}.csv" for v in PLACEMENT.get("variants", {})],
        summaries=[f"results/placement/{v}.json" for v in PLACEMENT.get("variants", {})],
        code=[
            "matplotlibrc",
            "solver/io/__init__.py",
            f"{JOB_CODE}/__init__.py",
            f"{JOB_CODE}/placement_figures.py",
        ],
    output:
        figures=[
            f"results/figures/placement/{v}.png" for v in PLACEMENT.get("variants", {})
        ],
        table="results/placement/placement.csv",
    conda:
        ENV
    log:
        "results/logs/placement/figures.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/placement_figures.py"
