# Model against measurement (issue 13): overlay every test file of config/measurements/ and
# calibrate each vehicle that has tests. No measurement files, no jobs (the default config
# ships none). Every file is checked here, at parse time: a bad one stops the run before any
# job with one line (workflow/lib/measurement_plan.py, solver/studies/measure/files.py).

import sys as _msys

from solver.base.errors import InputError as _InputError
from workflow.lib import measurement_plan as _mp

MEASUREMENTS_DIR = config["measurements_dir"]
CALIBRATION = config["calibration"]
try:
    MEASUREMENTS = _mp.plan(MEASUREMENTS_DIR, VEHICLE_FILES, CALIBRATION, CONFIG_FILE)
except _InputError as _exc:
    raise PipelineInputError(str(_exc))
for _warning in MEASUREMENTS["warnings"]:
    print(f"Warning: {_warning}", file=_msys.stderr)
MEASURE_CODE = [
    f"{JOB_CODE}/measurement_overlay.py",
    f"{JOB_CODE}/measurement_calibrate.py",
]
FIGURE_CODE_MEASURE = [
    "matplotlibrc",
    "solver/io/__init__.py",
    f"{JOB_CODE}/__init__.py",  # the root, where matplotlibrc is read
    f"{JOB_CODE}/measurement_figures.py",
]
MEASURE_OPTIONS = {"geometry": GEOMETRY, "equations": EQUATIONS}
MEASUREMENT_OUTPUTS = {
    "overlays": [f"results/measurements/{t['vehicle']}/{t['test']}.csv"
                 for t in MEASUREMENTS["tests"]],
    "stats": [f"results/measurements/{t['vehicle']}/{t['test']}.stats.json"
              for t in MEASUREMENTS["tests"]]
    + [f"results/measurements/{t['vehicle']}/calibrated/{t['test']}.stats.json"
       for t in MEASUREMENTS["tests"]],
    "calibrated": [f"results/calibrated/{v}.yaml" for v in MEASUREMENTS["vehicles"]],
    "fits": [f"results/calibrated/{v}.fit.json" for v in MEASUREMENTS["vehicles"]],
    "figures": [f"results/figures/measurements/{t['vehicle']}/{t['test']}.png"
                for t in MEASUREMENTS["tests"]],
}
# what the report chapter reads (workflow/scripts/lib/measurement_report.py)
MEASUREMENT_REPORT_INPUTS = (MEASUREMENT_OUTPUTS["stats"] + MEASUREMENT_OUTPUTS["fits"]
                             + MEASUREMENT_OUTPUTS["figures"]
                             + [f"{JOB_CODE}/measurement_report.py"])
MEASUREMENT_TARGETS = [f for files in MEASUREMENT_OUTPUTS.values() for f in files]


wildcard_constraints:
    mvehicle=r"[A-Za-z0-9_][A-Za-z0-9_.-]*",
    mtest=r"[A-Za-z0-9_][A-Za-z0-9_.-]*",


rule measurement_overlay:
    input:
        csv=lambda w: f"{MEASUREMENTS_DIR}/{w.mvehicle}/{w.mtest}.csv",
        vehicle=lambda w: VEHICLE_FILES[w.mvehicle],
        solver=SOLVER_SOURCES,
        code=MEASURE_CODE,
    output:
        table="results/measurements/{mvehicle}/{mtest}.csv",
        stats="results/measurements/{mvehicle}/{mtest}.stats.json",
    params:
        vehicle_id="{mvehicle}",
        **MEASURE_OPTIONS,
    conda:
        ENV
    log:
        "results/logs/measurement_overlay/{mvehicle}/{mtest}.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/measurement_overlay.py"


rule measurement_calibrate:
    input:
        tests=lambda w: _mp.test_files(MEASUREMENTS, w.mvehicle),
        vehicle=lambda w: VEHICLE_FILES[w.mvehicle],
        solver=SOLVER_SOURCES,
        code=MEASURE_CODE,
    output:
        vehicle="results/calibrated/{mvehicle}.yaml",
        fit="results/calibrated/{mvehicle}.fit.json",
    params:
        vehicle_id="{mvehicle}",
        parameters=CALIBRATION["parameters"],
        weights=CALIBRATION["weights"],
        scales=CALIBRATION["scales"],
        **MEASURE_OPTIONS,
    conda:
        ENV
    log:
        "results/logs/measurement_calibrate/{mvehicle}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    script:
        "../scripts/measurement_calibrate.py"


use rule measurement_overlay as measurement_overlay_calibrated with:
    input:
        csv=lambda w: f"{MEASUREMENTS_DIR}/{w.mvehicle}/{w.mtest}.csv",
        vehicle="results/calibrated/{mvehicle}.yaml",
        solver=SOLVER_SOURCES,
        code=MEASURE_CODE,
    output:
        table="results/measurements/{mvehicle}/calibrated/{mtest}.csv",
        stats="results/measurements/{mvehicle}/calibrated/{mtest}.stats.json",
    log:
        "results/logs/measurement_overlay/{mvehicle}/calibrated/{mtest}.log",


rule measurement_figure:
    input:
        default="results/measurements/{mvehicle}/{mtest}.csv",
        calibrated="results/measurements/{mvehicle}/calibrated/{mtest}.csv",
        stats="results/measurements/{mvehicle}/{mtest}.stats.json",
        code=FIGURE_CODE_MEASURE,
    output:
        figure="results/figures/measurements/{mvehicle}/{mtest}.png",
    conda:
        ENV
    log:
        "results/logs/measurement_figure/{mvehicle}/{mtest}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/measurement_figures.py"
