# The newcomer's path: `make report` and `make test` do all the set-up themselves.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: report test lint bench clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

report: $(STAMP)
	$(BIN)/snakemake --cores 2

# Two pytest workers, one per core: the Slurm tests' waiting overlaps the CPU-bound tests.
# --dist loadfile keeps each test file in one worker, so a module's fixtures (the Slurm cluster,
# which owns /etc/slurm/slurm.conf) are built once; a session fixture (the tiny run) once per worker.
test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/snakemake --lint
	$(BIN)/python -m pytest -q -n 2 --dist loadfile

# Every figure of issue 10, each with its ratio to the base commit (BASE_REF), and issue 9's
# sensitivity budget, in one run.
bench: $(STAMP)
	$(BIN)/python benchmarks/solver_bench.py
	$(BIN)/python benchmarks/cli_bench.py
	$(BIN)/python benchmarks/sensitivity_bench.py
	bash benchmarks/pipeline_bench.sh
	$(BIN)/python benchmarks/pipeline_jobs.py

clean:
	rm -rf results .snakemake
