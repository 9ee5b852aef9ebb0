"""The sensitivity study in the pipeline: config checks (in-process), chunking changes no
result, and editing the sample size reruns only the Sobol' jobs, the outputs no design (dry
run)."""

import copy
from pathlib import Path

import pytest
import yaml
from conftest import TINY, job_counts, make_workdir, snakemake
from lib import sensitivity_chunk, sensitivity_design, sensitivity_estimate

from solver.base.errors import InputError
from workflow.lib.plan import build_plan

ROOT = Path(__file__).resolve().parents[1]

SMALL = {"enabled": True, "base": "grand_king", "parameters": ["p", "m_r", "C_lambda_scale_r"],
         "outputs": ["phi10_deg", "torque_Nm_R30_phi15"], "sample_size": 8, "chunks": 2,
         "bootstrap_resamples": 20, "morris_trajectories": 2, "phi10_resolution_deg": 0.05}


@pytest.fixture(scope="module")
def config():
    with open(ROOT / "config/config.yaml", encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def plan_error(config, **edits):
    cfg = copy.deepcopy(config)
    for path, value in edits.items():
        block, key = path.split("__")
        cfg[block][key] = value
    with pytest.raises(InputError) as err:
        build_plan(cfg, config_file="config/config.yaml")
    message = str(err.value)
    assert "\n" not in message and message.startswith("config/config.yaml: key ")
    return message


def test_the_default_blocks_pass_and_vary_every_listed_parameter(config):
    plan = build_plan(copy.deepcopy(config))
    design = plan.sensitivity["design"]
    assert len(design["names"]) >= 25
    assert all(lo < hi for lo, hi in design["bounds"])
    # hybrids A and B are one vehicle with the pack in two places: one design space, swept once
    assert set(plan.placement["variants"]) == {"ev", "hybrid_a"}
    assert plan.placement["variants"]["hybrid_a"]["same_as"] == ["hybrid_b"]
    assert plan.placement["variants"]["ev"]["same_as"] == []


def test_lower_above_upper(config):
    msg = plan_error(config, sensitivity__ranges={"r_f": [0.35, 0.27]})
    assert "'sensitivity.ranges.r_f' = [0.35, 0.27]: expected [lower, upper] with lower < upper" \
        in msg


def test_unknown_parameter(config):
    msg = plan_error(config, sensitivity__parameters=["p", "wheelbase_mm"])
    assert "'sensitivity.parameters[1]' = \"wheelbase_mm\": expected a numeric parameter" in msg


def test_a_tensor_scale_and_one_of_its_moments(config):
    msg = plan_error(config, sensitivity__parameters=["p", "I_f_scale", "I_yf"])
    assert ("'sensitivity.parameters[2]' = \"I_yf\": expected a parameter not also varied by "
            "I_f_scale") in msg


def test_range_for_a_parameter_not_sampled(config):
    msg = plan_error(config, sensitivity__parameters=["p", "a_n"],
                     sensitivity__ranges={"m_r": [100, 200]})
    assert "'sensitivity.ranges.m_r'" in msg and "also listed" in msg


def test_chunks_below_one(config):
    msg = plan_error(config, sensitivity__chunks=0)
    assert "'sensitivity.chunks' = 0: expected an integer >= 1" in msg


def test_sample_size_not_a_power_of_two(config):
    msg = plan_error(config, sensitivity__sample_size=1000)
    assert "'sensitivity.sample_size' = 1000: expected a power of two" in msg


def test_envelope_outside_the_vehicle(config):
    msg = plan_error(config, placement__envelope={"x": [0.15, 1.5], "z": [0.2, 0.65]})
    assert "'placement.envelope.x' = [0.15, 1.5]: expected [lower, upper] with 0 <= lower" in msg
    msg = plan_error(config, placement__envelope={"x": [0.15, 0.8], "z": [-0.1, 0.65]})
    assert "'placement.envelope.z' = [-0.1, 0.65]" in msg


def test_placement_variant_without_batteries(config):
    msg = plan_error(config, placement__variants=["ev", "nope"])
    assert "'placement.variants[1]' = \"nope\": expected a powertrain variant with batteries" \
        in msg


def small_plan(config, chunks):
    cfg = copy.deepcopy(config)
    cfg["sensitivity"] = {**SMALL, "chunks": chunks}
    return build_plan(cfg).sensitivity


def test_adding_chunks_changes_no_result(config, tmp_path):
    outputs = {}
    for chunks in (1, 3):
        plan = small_plan(config, chunks)
        design = tmp_path / f"{chunks}_design.npy"
        sensitivity_design.main({}, {"rows": design}, plan)
        paths = []
        for i in range(chunks):
            path = tmp_path / f"{chunks}_{i}.csv"
            sensitivity_chunk.main({"design": design}, {"table": path},
                                   {"design": plan["design"], "chunks": chunks, "chunk": i})
            paths.append(path)
        out = {k: tmp_path / f"{chunks}_{k}" for k in ("indices", "convergence", "summary")}
        sensitivity_estimate.main({"chunks": paths}, out, plan)
        outputs[chunks] = {k: p.read_bytes() for k, p in out.items()}
    assert outputs[1] == outputs[3]
    assert outputs[1]["indices"].count(b"\n") == 1 + 2 * 3     # both outputs estimated


SENS_TARGETS = ["results/sensitivity/indices.csv", "results/sensitivity/morris.csv",
                "results/sensitivity/tornado.csv", "results/placement/placement.csv"]


def dry_run_jobs(wd):
    proc = snakemake(wd, "-n", targets=SENS_TARGETS)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return job_counts(proc)


@pytest.mark.slow
def test_editing_sample_size_or_envelope_reruns_only_those_jobs(tmp_path):
    wd = make_workdir(tmp_path / "wd")
    config = wd / TINY
    tiny = yaml.safe_load(config.read_text())
    tiny["sensitivity"] = dict(SMALL)
    tiny["placement"] = {"enabled": True, "variants": ["ev"], "grid_points": 2,
                         "envelope": {"x": [0.2, 0.8], "z": [0.2, 0.6]}}
    config.write_text(yaml.safe_dump(tiny, sort_keys=False))
    proc = snakemake(wd, targets=SENS_TARGETS)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert dry_run_jobs(wd) == {}
    tiny["sensitivity"]["sample_size"] = 16
    config.write_text(yaml.safe_dump(tiny, sort_keys=False))
    assert dry_run_jobs(wd) == {"sensitivity_design": "1", "sensitivity_chunk": "2",
                                "sensitivity_estimate": "1"}
    tiny["sensitivity"]["sample_size"] = 8
    tiny["sensitivity"]["outputs"] = ["phi10_deg"]     # the same design rows, fewer outputs
    config.write_text(yaml.safe_dump(tiny, sort_keys=False))
    assert dry_run_jobs(wd) == {"sensitivity_chunk": "2", "sensitivity_estimate": "1",
                                "sensitivity_morris": "1", "sensitivity_tornado": "1"}
    tiny["sensitivity"]["outputs"] = SMALL["outputs"]
    tiny["placement"]["envelope"]["z"] = [0.25, 0.6]
    config.write_text(yaml.safe_dump(tiny, sort_keys=False))
    assert dry_run_jobs(wd) == {"placement_sweep": "1", "placement_figures": "1"}
