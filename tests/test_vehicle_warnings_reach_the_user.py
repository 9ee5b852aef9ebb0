"""A vehicle file's unusual values (the loader's warnings) reach the user: the pipeline's log (the
plan, logged when Snakemake parses) and the report's vehicle table; the CLI's stderr is tested
in tests/test_vehicle_keys.py."""

import copy
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from workflow.lib.plan import build_plan
from workflow.scripts.lib.report.inputs import unit, vehicle_tables

ROOT = Path(__file__).resolve().parents[1]


def _odd_fleet(tmp_path):
    folder = tmp_path / "vehicles"
    folder.mkdir(parents=True)
    shutil.copy(ROOT / "config/vehicles/grand_king.yaml", folder / "grand_king.yaml")
    gtr = yaml.safe_load((ROOT / "config/vehicles/gtr.yaml").read_text(encoding="utf-8"))
    gtr.update(name="GTR odd", rho_f=0.05)      # a spec sheet's crown radius written as rho_f
    (folder / "gtr.yaml").write_text(yaml.safe_dump(gtr, sort_keys=False), encoding="utf-8")
    return folder


def test_the_plan_carries_every_vehicle_warning(tmp_path):
    config = yaml.safe_load((ROOT / "config/test/tiny.yaml").read_text(encoding="utf-8"))
    plan = build_plan(copy.deepcopy(config), _odd_fleet(tmp_path))
    assert len(plan.warnings) == 1
    assert "vehicles/gtr.yaml" in plan.warnings[0] and "'rho_f'" in plan.warnings[0]
    assert "t_f" in plan.warnings[0]


@pytest.mark.slow
def test_snakemake_prints_the_warning_when_it_parses(tmp_path):
    work = tmp_path / "run"
    shutil.copytree(ROOT, work, ignore=shutil.ignore_patterns(
        ".git", ".venv", "results", ".snakemake", "reports", "__pycache__"))
    odd = _odd_fleet(tmp_path / "fleet")
    config = yaml.safe_load((ROOT / "config/test/tiny.yaml").read_text(encoding="utf-8"))
    config["vehicles_dir"] = str(odd)
    (work / "odd.yaml").write_text(yaml.safe_dump(config), encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "1",
                           "--replace-workflow-config", "--configfile", "odd.yaml"], cwd=work,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    lines = [ln for ln in (proc.stdout + proc.stderr).splitlines() if ln.startswith("Warning:")]
    assert len(lines) == 1 and "gtr.yaml: key 'rho_f'" in lines[0], lines


def test_the_report_vehicle_table_lists_the_warnings_and_takes_units_from_the_schema(tmp_path):
    folder = _odd_fleet(tmp_path)
    vt = vehicle_tables([("grand_king", folder / "grand_king.yaml"),
                         ("gtr", folder / "gtr.yaml")])
    assert [w["vehicle"] for w in vt["warnings"]] == ["GTR odd"]
    assert "'rho_f'" in vt["warnings"][0]["text"]
    rows = {r["symbol"]: r for r in vt["body"]}
    assert rows["I_xf"]["unit"] == "kg m²" and rows["m_f"]["meaning"] == "front assembly mass"
    tyre = {r["symbol"]: r for r in vt["tyre"]}
    assert tyre["d_1"]["unit"] == unit("d1_f") == "1/rad"
