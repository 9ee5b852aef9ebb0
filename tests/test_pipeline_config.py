"""Bad input stops the run before any job: one line naming file, key, value, expectation.

The planner (workflow/lib/plan.py) is called in-process on the tiny config with one edit each;
a few cases also go through Snakemake to show the line it prints, and that nothing is touched.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml
from conftest import REPO, TINY, make_workdir, snakemake

from solver import InputError
from workflow.lib.plan import build_plan


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, (path, old)
    path.write_text(text.replace(old, new, 1))


def cfg(old, new):
    return lambda wd: edit(wd / TINY, old, new)


def vehicle(old, new, name="gtr.yaml"):
    def apply(wd):
        path = wd / "config/test/vehicles" / name
        text = path.read_text()
        assert old in text
        path.unlink()  # the copy may be a symlink's target copy; write a plain file
        path.write_text(text.replace(old, new, 1))
    return apply


def copy_vehicle(name, replace=None):
    def apply(wd):
        text = (wd / "config/test/vehicles/gtr.yaml").read_text()
        if replace:
            text = text.replace(*replace)
        (wd / "config/test/vehicles" / name).write_text(text)
    return apply


CASES = {
    "missing vehicle": (cfg("base: grand_king\n  parameters", "base: nobike\n  parameters"),
                        [TINY, "perturbation.base", '"nobike"', "vehicle file"]),
    "inverted grid": (cfg('roll_deg: "0:25:5"', 'roll_deg: "0:30:-0.5"'),
                      [TINY, "maps.roll_deg", '"0:30:-0.5"', "step > 0"]),
    "empty grid": (cfg('radius_m: "10:150:20"', 'radius_m: "150:10:20"'),
                   [TINY, "maps.radius_m", '"150:10:20"', "stop >= start"]),
    "roll at 90": (cfg('roll_deg: "0:25:5"', 'roll_deg: "0:90:5"'),
                   [TINY, "maps.roll_deg", '"0:90:5"', "< 90"]),
    "radius zero": (cfg('radius_m: "10:150:20"', 'radius_m: "0:150:20"'),
                    [TINY, "maps.radius_m", '"0:150:20"', "> 0"]),
    "not a grid": (cfg('radius_m: "10:150:20"', 'radius_m: "10-150"'),
                   [TINY, "maps.radius_m", '"10-150"', "start:stop:step"]),
    "factor zero": (cfg("factors: [0.8, 1.2]", "factors: [0, 1.2]"),
                    [TINY, "perturbation.factors[0]", "0", "> 0"]),
    "factor negative": (cfg("factors: [0.8, 1.2]", "factors: [0.8, -1.2]"),
                        [TINY, "perturbation.factors[1]", "-1.2", "> 0"]),
    "unknown parameter": (cfg("parameters: [p]", "parameters: [wheelbase]"),
                          [TINY, "perturbation.parameters[0]", '"wheelbase"', "one of"]),
    "unknown config key": (cfg("line_radii_m:", "line_radius_m:"),
                           [TINY, "line_radius_m", "not known", "line_radii_m"]),
    "bank out of range": (cfg("bank_deg: 10", "bank_deg: 60"),
                          [TINY, "camber.bank_deg", "60", "(-45, 45)"]),
    "unknown body": (cfg("remove: [engine, rear_rim]", "remove: [engine, rim]"),
                     [TINY, "powertrain.variants.ev.remove[1]", '"rim"', "powertrain.bodies"]),
    "unphysical body edit": (cfg("engine: {mass: 22.0", "engine: {mass: 500.0"),
                             ["gtr.yaml", "unphysical", "gtr-ev", TINY,
                              "powertrain.variants.ev"]),
    "vehicle YAML syntax": (vehicle("m_f: 11.0", "m_f: [11.0"),
                            ["config/test/vehicles/gtr.yaml", "line", "YAML"]),
    "vehicle missing key": (vehicle("m_f: 11.0\n", ""),
                            ["config/test/vehicles/gtr.yaml", "m_f", "missing"]),
    "vehicle unknown key": (vehicle("m_f: 11.0", "m_f: 11.0\nm_ff: 11.0"),
                            ["config/test/vehicles/gtr.yaml", "m_ff"]),
    "vehicle string number": (vehicle("m_f: 11.0", "m_f: eleven"),
                              ["config/test/vehicles/gtr.yaml", "m_f", "eleven"]),
    "vehicle zero mass": (vehicle("m_f: 11.0", "m_f: 0"),
                          ["config/test/vehicles/gtr.yaml", "m_f", "0", "> 0"]),
    "vehicle NaN": (vehicle("m_f: 11.0", "m_f: .nan"),
                    ["config/test/vehicles/gtr.yaml", "m_f", "nan", "finite"]),
    "vehicle infinite": (vehicle("m_f: 11.0", "m_f: .inf"),
                         ["config/test/vehicles/gtr.yaml", "m_f", "inf"]),
    "vehicle null": (vehicle("m_f: 11.0", "m_f: null"),
                     ["config/test/vehicles/gtr.yaml", "m_f", "> 0"]),
    "vehicle list": (vehicle("m_f: 11.0", "m_f: [11.0]"),
                     ["config/test/vehicles/gtr.yaml", "m_f", "[11.0]", "> 0"]),
    "vehicle negative inertia": (vehicle("I_xf: 1.452", "I_xf: -1.452"),
                                 ["config/test/vehicles/gtr.yaml", "I_xf", "-1.452"]),
    "vehicle triangle inequality": (vehicle("I_xf: 1.452", "I_xf: 0.1"),
                                    ["config/test/vehicles/gtr.yaml", "I_xf", "triangle"]),
    "vehicle negative crown": (vehicle("rho_f: 0.172", "rho_f: 0.3"),
                               ["config/test/vehicles/gtr.yaml", "rho_f", "0.3", "r_f"]),
    "vehicle caster 90": (vehicle("epsilon_deg: 29.0", "epsilon_deg: 90"),
                          ["config/test/vehicles/gtr.yaml", "epsilon_deg", "90", "< 90"]),
    "vehicle rider incomplete": (vehicle("I_xb: 12.1787\n", ""),
                                 ["config/test/vehicles/gtr.yaml", "I_xb", "rider"]),
    "reproduction calibration vehicle": (
        cfg("vehicles_dir: config/test/vehicles\n",
            "vehicles_dir: config/test/vehicles\nreproduction: {calibration_vehicle: gtr, "
            "calibration_phi10_deg: 24.4, vehicles: [grand_king]}\n"),
        [TINY, "reproduction.calibration_vehicle", '"gtr"', "reproduction.vehicles"]),
    "duplicate name": (copy_vehicle("gtr2.yaml"),
                       ["config/test/vehicles/gtr2.yaml", "name", "Yamaha GTR FI 125"]),
    "unsafe file id": (copy_vehicle("bad id.yaml", ("name: Yamaha", "name: Other")),
                       ["bad id.yaml", "unsafe"]),
}


def tiny_tree(root: Path) -> Path:
    """The tiny config and its two vehicle files (plain copies) under `root`."""
    (root / "config/test/vehicles").mkdir(parents=True)
    shutil.copy(REPO / TINY, root / TINY)
    for src in (REPO / "config/test/vehicles").glob("*.yaml"):
        shutil.copy(src, root / "config/test/vehicles" / src.name)
    return root


def plan_of(root: Path):
    config = yaml.safe_load((root / TINY).read_text())
    return build_plan(config, root / config["vehicles_dir"], config_file=TINY)


def test_the_tiny_config_plans_every_study(tmp_path):
    plan = plan_of(tiny_tree(tmp_path))
    assert set(plan.studies) == {"comparison", "perturbation", "powertrain", "posture",
                                 "camber", "options"}
    run = plan.config["options"]["runs"][0]
    assert {"grand_king", "grand_king-empty", "gtr", "gtr-empty", "gtr-ev", "grand_king-bank10",
            f"grand_king-{run['geometry']}-{run['equations']}"} <= set(plan.variants)
    # the flat-road camber row is the base map itself, shared by both studies
    assert plan.variants["grand_king"].studies[:2] == ["comparison", "perturbation"]
    assert plan.studies["posture"]["speed_check"] == {"roll_deg": 15, "radius_m": 30}
    assert plan.variants["grand_king-bank10"].grid["roll_deg"][0] == -10
    assert plan.config["limits"]["vehicle"] == "grand_king"      # a schema default
    assert plan.limits_vehicle.endswith("grand_king.yaml")


def test_defaults_come_from_the_schema_alone(tmp_path):
    root = tiny_tree(tmp_path)
    edit(root / TINY, "comparison:\n  enabled: true\n  empty: true\n", "")
    plan = plan_of(root)
    assert plan.config["comparison"] == {"enabled": True, "empty": True}
    assert "gtr-empty" in plan.variants


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_gives_one_line(case, tmp_path):
    root = tiny_tree(tmp_path)
    change, expected = CASES[case]
    change(root)
    with pytest.raises(InputError) as caught:
        plan_of(root)
    message = str(caught.value)
    assert "\n" not in message
    for part in expected:
        assert part in message, (part, message)


@pytest.mark.slow
@pytest.mark.parametrize("case", ["missing vehicle", "unphysical body edit",
                                  "vehicle YAML syntax"])
def test_snakemake_stops_before_any_job_with_that_line(case, tmp_path):
    wd = make_workdir(tmp_path / "wd")
    sentinel = wd / "results/tables/comparison.csv"
    sentinel.parent.mkdir(parents=True)
    sentinel.write_text("earlier result\n")
    before = sorted(p.relative_to(wd) for p in (wd / "results").rglob("*"))
    change, expected = CASES[case]
    change(wd)
    proc = snakemake(wd, "--forceall")
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out
    errors = [line for line in out.splitlines() if line.startswith("Error: ")]
    assert len(errors) == 1, out
    for part in expected:
        assert part in errors[0], (part, errors[0])
    assert "Traceback" not in out and 'File "' not in out, out
    assert sorted(p.relative_to(wd) for p in (wd / "results").rglob("*")) == before
    assert sentinel.read_text() == "earlier result\n"


def test_validation_reads_only_what_the_thesis_names(tmp_path):
    """workflow/lib/validation_plan.py: the region maps and comparison rows the thesis's rows
    name, so that a vehicle it does not name is no input of validation.csv; a lookup by a
    column the plan cannot match keeps every comparison row."""
    from workflow.lib.validation_plan import thesis_values, validation_sources

    plan = plan_of(tiny_tree(tmp_path))
    got = validation_sources(plan, thesis_values(REPO))
    assert got["regions"] == {"base:grand_king": "grand_king", "camber:bank": "grand_king-bank10"}
    assert [r["id"] for r in got["comparison"]] == ["grand_king", "gtr"]    # rider "True"
    every = [r["id"] for r in plan.studies["comparison"]["rows"]]
    assert "gtr-empty" in every
    odd = {"scalars": [{"table": "comparison", "where": {"phi10_deg": "24"}}], "regions": []}
    assert [r["id"] for r in validation_sources(plan, odd)["comparison"]] == every
    assert validation_sources(plan, {"scalars": [], "regions": []}) == {"regions": {},
                                                                        "comparison": []}
