# The study plan (workflow/lib/plan.py) and the input functions every rule shares.
#
# The plan is built when Snakemake parses the workflow, so bad input stops the run before any
# job starts, with one line naming the file, the key, the value and what was expected.
#
# Every planner is in workflow/lib/ and imported as `workflow.lib.<module>`: Snakemake puts the
# Snakefile's folder first on the import path while it parses, so the solver/ next to this
# Snakefile (the one tracked below) is the one imported. The jobs' code is workflow/scripts/lib/.

from pathlib import Path

from solver.studies.calibration import CALIBRATION_VEHICLE_IDS
from snakemake.logging import logger as _logger

from solver.base.errors import InputError
from workflow.lib import plan as _plan
from workflow.lib import validation_plan as _validation
from workflow.lib.config import config_file_of, follow_the_main_process_config
from workflow.lib.main_process import cancel_pending_timers

ROOT = Path(workflow.basedir)

follow_the_main_process_config(workflow, config)  # cluster jobs: see workflow/lib/config.py


class PipelineInputError(SystemExit):
    """Stops Snakemake with exactly one line (SystemExit: no traceback is printed)."""

    def __init__(self, message):
        super().__init__("Error: " + " ".join(str(message).split()))


_plan.jobs_import_solver_from(ROOT)
CONFIG_FILE = config_file_of(workflow)
try:
    PLAN = _plan.build_plan(config, config_file=CONFIG_FILE)  # validates, fills the defaults
except InputError as _exc:
    raise PipelineInputError(_exc) from None
for _warning in PLAN.warnings:  # the vehicle files' unusual values, in the run's log too
    _logger.warning(f"Warning: {_warning}")

VARIANT_RE = _plan.VARIANT_RE
GEOMETRY, EQUATIONS = config["maps"]["geometry"], config["maps"]["equations"]
VARIANTS = {vid: v.manifest_record() for vid, v in PLAN.variants.items()}
VEHICLE_FILES = PLAN.vehicle_files
MANIFEST = PLAN.manifest()
STUDIES = PLAN.studies
STUDY_TABLES = PLAN.study_tables()
REPRODUCTION = PLAN.reproduction
REPRODUCTION_ACTIVE = PLAN.reproduction_active
SOLVER_SOURCES = _plan.solver_sources(ROOT)
JOB_CODE = "workflow/scripts/lib"  # the jobs' modules: a job lists those it runs as input
MAPLIB = f"{JOB_CODE}/maplib.py"  # used by the solve job
LIB = [MAPLIB, f"{JOB_CODE}/studylib.py"]  # used by the table jobs
ENV = "../envs/cornering.yaml"  # relative to workflow/rules/


def solve_job(wildcards):
    return PLAN.variants[wildcards.variant].solve_job()


def variant_outputs(ids, kinds=("map", "lines", "regions")):
    pattern = {
        "map": "results/maps/{}.csv",
        "lines": "results/lines/{}.json",
        "regions": "results/tables/regions_{}.csv",
    }
    return [pattern[k].format(v) for v in ids for k in kinds]


def study_ids(name):
    return PLAN.study_ids(name)


def study_inputs(name, kind):
    return variant_outputs(PLAN.study_ids(name), [kind])


# what validation.csv reads, cut to the vehicles the thesis names (workflow/lib/plan.py)
VALIDATION = _validation.validation_sources(PLAN, _validation.thesis_values(ROOT))


onsuccess:
    cancel_pending_timers()  # the scheduler's wake-up timers: see workflow/lib/main_process.py


onerror:
    cancel_pending_timers()  # also after a failed job or Ctrl-C
