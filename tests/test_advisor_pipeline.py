"""The design advisor in the pipeline (issue 23): the planner's one-line errors (in-process), what
each job is given, one run's job code in-process (its proposed vehicle reloads and meets the
targets by the plain solver), and a small end-to-end run of the advisor rules on a tiny config
(slow): outputs, byte-identical rerun, and a target edit that reruns no Pareto front."""

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import TINY, job_counts, make_workdir, plan_error, snakemake
from lib import advisor_front, advisor_report, advisor_run

from solver.io import read_json, read_table
from solver.studies.advisor import DEFAULT_FREE, FEASIBLE_TOL
from solver.studies.advisor_targets import target_from_mapping
from solver.studies.design_metrics import BY_NAME, design_metrics
from solver.vehicle import load_vehicle
from workflow.lib.config import CONFIG_SCHEMA
from workflow.lib.plan import build_plan

ROOT = Path(__file__).resolve().parents[1]
RUN = {"vehicle": "grand_king",
       "targets": {"torque_gradient_Nm_per_g_V50": {"change": "-20%"},
                   "max_lateral_accel_g_R10": {"not_worse": True}}}


@pytest.fixture(scope="module")
def config(default_config):
    return default_config


def with_run(config, **edits):
    cfg = copy.deepcopy(config)
    cfg["advisor"] = {"enabled": True, "runs": {"lighter": {**copy.deepcopy(RUN), **edits}}}
    return cfg


# --------------------------------------------------------------------------- the planner
def test_the_default_config_carries_one_run_on_grand_king(config):
    runs = build_plan(copy.deepcopy(config)).advisor["runs"]
    assert list(runs) == ["lighter_steering"]
    run = runs["lighter_steering"]
    assert run["vehicle"] == "grand_king"
    assert run["advise"]["targets"] == RUN["targets"]
    assert run["pareto"]["metrics"] == ["max_lateral_accel_g_R10", "torque_gradient_Nm_per_g_V50"]


def test_the_schema_default_free_is_the_advisors():
    schema = yaml.safe_load(CONFIG_SCHEMA.read_text(encoding="utf-8"))
    free = schema["definitions"]["advisor_run"]["properties"]["free"]["default"]
    assert tuple(free) == DEFAULT_FREE


def test_a_bad_metric_name(config):
    cfg = with_run(config, targets={"torque_gradient_Nm_per_g_V55": {"change": "-20%"}})
    msg = plan_error(cfg)
    assert "key 'advisor.runs.lighter.targets.torque_gradient_Nm_per_g_V55' = " \
           "\"torque_gradient_Nm_per_g_V55\": expected a designer metric name (did you mean " \
           "'torque_gradient_Nm_per_g_V50'?)" in msg


def test_a_bad_target_form(config):
    cfg = with_run(config, targets={"torque_gradient_Nm_per_g_V50": {"reduce": "20%"}})
    msg = plan_error(cfg)
    assert "key 'advisor.runs.lighter.targets.torque_gradient_Nm_per_g_V50' = " \
           "{\"reduce\": \"20%\"}: expected one of {change: -20%}" in msg
    cfg = with_run(config, targets={"torque_gradient_Nm_per_g_V50": {"change": -0.2}})
    assert "expected a non-zero percentage such as '-20%'" in plan_error(cfg)


def test_not_worse_on_a_metric_without_a_better_direction(config):
    cfg = with_run(config, targets={"steer_gradient_deg_per_g_V50": {"not_worse": True}})
    msg = plan_error(cfg)
    assert "'advisor.runs.lighter.targets.steer_gradient_deg_per_g_V50'" in msg
    assert "expected a change, at_least or at_most target" in msg


def test_an_unknown_vehicle(config):
    msg = plan_error(with_run(config, vehicle="grand_kong"))
    assert "key 'advisor.runs.lighter.vehicle' = \"grand_kong\": expected a vehicle file in " \
           "config/vehicles/" in msg


def test_a_magic_formula_coefficient_is_no_free_parameter(config):
    msg = plan_error(with_run(config, free=["p", "epsilon_deg", "C_phi_f"]))
    assert "key 'advisor.runs.lighter.free[2]' = \"C_phi_f\": expected a design parameter" in msg
    assert "Magic Formula" in msg


def test_a_range_outside_the_usual_range_or_without_the_base(config):
    msg = plan_error(with_run(config, ranges={"p": [1.2, 9.0]}))
    assert "key 'advisor.runs.lighter.ranges.p' = [1.2, 9.0]: expected [lower, upper] around " \
           "the base value 1.314 inside the usual range" in msg
    msg = plan_error(with_run(config, ranges={"p": [1.35, 1.4]}))
    assert "'advisor.runs.lighter.ranges.p' = [1.35, 1.4]" in msg


def test_every_parameter_fixed(config):
    msg = plan_error(with_run(config, free=["p"], fixed=["p"]))
    assert "key 'advisor.runs.lighter.fixed' = [\"p\"]: expected at least one free parameter" in msg


def test_a_front_metric_without_a_better_direction(config):
    msg = plan_error(with_run(config, front={"metrics": ["phi10_deg", "steer_gradient_deg_per_"
                                                         "g_V50"]}))
    assert "key 'advisor.runs.lighter.front.metrics[1]' = \"steer_gradient_deg_per_g_V50\"" in msg


def test_a_schema_error_is_one_line(config):
    msg = plan_error(with_run(config, spread=1.5))
    assert "'advisor.runs.lighter.spread' = 1.5: expected a relative spread in (0, 1)" in msg


def test_a_target_the_base_has_no_value_of(config, monkeypatch):
    # no default vehicle lacks a metric, so the solve is made to find none for one of them
    import solver.studies.design_metrics as dm

    real = dm.design_metrics

    def without_gradient(vehicle, **kw):
        values, reasons = real(vehicle, **kw)
        values["torque_gradient_Nm_per_g_V50"] = np.array([np.nan])
        reasons["torque_gradient_Nm_per_g_V50"] = np.array(["slip_limit"], dtype=object)
        return values, reasons

    monkeypatch.setattr(dm, "design_metrics", without_gradient)
    msg = plan_error(with_run(config))
    assert "key 'advisor.runs.lighter.targets.torque_gradient_Nm_per_g_V50' = {\"change\": " \
           "\"-20%\"}: expected a metric the base vehicle grand_king has a value of " \
           "(torque_gradient_Nm_per_g_V50: slip_limit)" in msg


def test_run_names_whose_outputs_would_collide(config):
    cfg = with_run(config)
    cfg["advisor"]["runs"]["lighter_front"] = copy.deepcopy(RUN)
    assert "key 'advisor.runs.lighter_front' = \"lighter_front\"" in plan_error(cfg)


def test_each_job_gets_only_what_changes_its_result(config):
    a = build_plan(with_run(config)).advisor["runs"]["lighter"]
    b = build_plan(with_run(config, targets={"torque_gradient_Nm_per_g_V50": {"change": "-10%"}})
                   ).advisor["runs"]["lighter"]
    assert a["pareto"] == b["pareto"]            # a target edit reruns no front
    assert a["advise"] != b["advise"]
    c = build_plan(with_run(config, fixed=["p"])).advisor["runs"]["lighter"]
    assert "p" not in c["advise"]["free"] and "p" not in c["pareto"]["free"]
    off = copy.deepcopy(config)
    off["advisor"]["enabled"] = False
    assert build_plan(off).advisor == {}


# --------------------------------------------------------------------------- job code
SMALL = {"free": ["a_n", "epsilon_deg", "t_f"], "ranges": {}, "spread": 0.15,
         "targets": {"torque_gradient_Nm_per_g_V50": {"change": "-10%"},
                     "max_lateral_accel_g_R10": {"not_worse": True}},
         "method": "slsqp", "seed": 2009, "metrics": {}, "uncertainty_draws": 0,
         "front_metrics": ["max_lateral_accel_g_R10", "torque_gradient_Nm_per_g_V50"]}


def outputs(folder, run):
    return {"changes": folder / f"{run}.csv", "vehicle": folder / f"{run}.yaml",
            "metrics": folder / f"{run}_metrics.csv", "summary": folder / f"{run}.json"}


def meets_by_the_plain_solver(path, targets, summary):
    """Each target, on the reloaded vehicle file's metrics solved by design_metrics."""
    vehicle = load_vehicle(path)
    before = {r["metric"]: float(r["before"]) for r in summary}
    resolution = 1e-5       # the advisor's phi10 search resolution (its metrics' noise)
    values, _ = design_metrics(vehicle, table=[BY_NAME[m] for m in targets],
                               phi10_resolution_deg=resolution)
    for metric, spec in targets.items():
        sign, bound = target_from_mapping(metric, spec).bound(before[metric])
        value = float(values[metric][0])
        assert sign * (value - bound) / abs(before[metric]) >= -FEASIBLE_TOL, (metric, value)


def test_one_run_in_process_reloads_and_meets_its_targets(tmp_path):
    out = outputs(tmp_path, "small")
    advisor_run.main({"vehicle": str(ROOT / "config/vehicles/grand_king.yaml")}, out,
                     {"run": "small", "vehicle": "grand_king", "job": SMALL})
    summary = read_json(out["summary"])
    assert summary["reachable"] and summary["finding"].startswith("reachable")
    changes = read_table(out["changes"])
    assert [r["parameter"] for r in changes] == SMALL["free"]
    metrics = read_table(out["metrics"])
    meets_by_the_plain_solver(out["vehicle"], SMALL["targets"], metrics)
    # the change actually moves the target's metric: the base does not meet -10 %
    gradient = next(r for r in metrics if r["metric"] == "torque_gradient_Nm_per_g_V50")
    assert float(gradient["after"]) <= 0.9 * float(gradient["before"]) + 1e-9
    # the carriers are the largest shares of the gain, first one first
    shares = summary["gain"]["shares"]
    top = [t["parameter"] for t in summary["gain"]["top"]]
    assert top and top[0] == max(shares, key=lambda k: shares[k])
    assert summary["gain"]["sentence"].startswith(top[0])


def test_the_front_marks_count_the_designs_that_dominate(tmp_path):
    # two metrics: a_y,max (more is better) and the torque gradient (less is better)
    front = [{"design": "front 0", "max_lateral_accel_g_R10": "0.50",
              "torque_gradient_Nm_per_g_V50": "3", "p": "1.3", "dominated_by": "0"},
             {"design": "front 1", "max_lateral_accel_g_R10": "0.45",
              "torque_gradient_Nm_per_g_V50": "1", "p": "1.4", "dominated_by": "0"},
             {"design": "base", "max_lateral_accel_g_R10": "0.44",
              "torque_gradient_Nm_per_g_V50": "4", "p": "1.31", "dominated_by": "2"}]
    changes = [{"parameter": "p", "proposed": "1.35"}]
    metrics = [{"metric": "max_lateral_accel_g_R10", "after": "0.47"},
               {"metric": "torque_gradient_Nm_per_g_V50", "after": "2"}]
    _, rows = advisor_front.marked_rows(front, changes, metrics)
    marks = {r["design"]: r["dominated_by"] for r in rows}
    assert marks == {"front 0": 0, "front 1": 0, "base": 2, "proposal": 0}
    assert rows[-1]["p"] == 1.35


# --------------------------------------------------------------------------- end to end
TINY_RUN = {"vehicle": "grand_king", "free": ["a_n", "epsilon_deg", "t_f"],
            "targets": {"torque_gradient_Nm_per_g_V50": {"change": "-10%"},
                        "max_lateral_accel_g_R10": {"not_worse": True}},
            "uncertainty_draws": 16, "front": {"population": 8, "generations": 3}}
RUN_FILES = ["results/advisor/tiny.csv", "results/advisor/tiny.yaml",
             "results/advisor/tiny_metrics.csv", "results/advisor/tiny_front.csv",
             "results/advisor/tiny.json", "results/figures/advisor/tiny_front.png"]



@pytest.mark.slow
def test_the_advisor_rules_end_to_end(tmp_path):
    wd = make_workdir(tmp_path / "wd")
    config = wd / TINY
    tiny = yaml.safe_load(config.read_text())
    tiny["advisor"] = {"enabled": True, "runs": {"tiny": copy.deepcopy(TINY_RUN)}}
    config.write_text(yaml.safe_dump(tiny, sort_keys=False))
    proc = snakemake(wd, targets=RUN_FILES)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    first = {f: (wd / f).read_bytes() for f in RUN_FILES}
    summary = read_json(wd / "results/advisor/tiny.json")
    assert summary["reachable"]
    assert [r["target"] for r in summary["uncertainty"]["rows"]] == summary["targets"]
    meets_by_the_plain_solver(wd / "results/advisor/tiny.yaml", TINY_RUN["targets"],
                              read_table(wd / "results/advisor/tiny_metrics.csv"))
    front = read_table(wd / "results/advisor/tiny_front.csv")
    assert [r["design"] for r in front][-2:] == ["base", "proposal"]
    assert len(front) >= 3 and all(np.isfinite(float(r["max_lateral_accel_g_R10"]))
                                   for r in front)
    # the report chapter's data and the page-one summary
    chapter = advisor_report.chapter(wd / "results", lambda rel: rel,
                                     ["results/advisor/tiny.json"])
    proposal = chapter["proposal"]
    assert proposal["run"] == "tiny" and proposal["parameters"]
    assert proposal["parameters"][0]["parameter"] == summary["gain"]["top"][0]["parameter"]
    assert chapter["runs"][0]["changes"][0]["unit"] == "mm"        # a_n, written in m
    # a rerun from scratch gives the same bytes
    proc = snakemake(wd, "--forcerun", "advisor_run", "advisor_pareto", targets=RUN_FILES)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert {f: (wd / f).read_bytes() for f in RUN_FILES} == first
    # editing a target reruns the advisor, the marks and the figure, not the front
    tiny["advisor"]["runs"]["tiny"]["targets"]["torque_gradient_Nm_per_g_V50"] = {
        "change": "-5%"}
    config.write_text(yaml.safe_dump(tiny, sort_keys=False))
    proc = snakemake(wd, "-n", targets=RUN_FILES)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert job_counts(proc) == {"advisor_run": "1", "advisor_front": "1",
                             "advisor_front_figure": "1"}


def test_the_front_figure_is_legible_on_a4():
    from lib import advisor_figures
    from lib.report import legibility

    rows = [{"design": f"front {k}", "max_lateral_accel_g_R10": str(0.46 + 0.001 * k),
             "torque_gradient_Nm_per_g_V50": str(0.1 * k)} for k in range(12)]
    rows += [{"design": "base", "max_lateral_accel_g_R10": "0.4255",
              "torque_gradient_Nm_per_g_V50": "7.3"},
             {"design": "proposal", "max_lateral_accel_g_R10": "0.4259",
              "torque_gradient_Nm_per_g_V50": "5.85"}]
    fig = advisor_figures.front_figure(rows, "Kymco Grand King 125")
    fig.canvas.draw()
    layout = legibility.layout_of(advisor_figures.FIGURE_ID)
    assert layout == "half"
    assert legibility.check_figure(fig, legibility.figure_printed_width(fig, layout)) == []
