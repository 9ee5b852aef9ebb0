"""What the report says about the inputs: vehicle parameter tables (with the solver's tyre
defaults filled in), the stated assumptions of config/config.yaml with their rationale (the
inline comments), the config digest and the package versions."""

from __future__ import annotations

import hashlib
import importlib.metadata as md
import platform
import re
from pathlib import Path

import yaml

VEHICLE_ROWS = [
    ("m_f", "m_f", "kg", "front assembly mass"),
    ("m_r", "m_r", "kg", "rear assembly mass (rider included)"),
    ("I_xf", "I_xf", "kg m²", "front inertia, x"), ("I_yf", "I_yf", "kg m²", "front inertia, y"),
    ("I_zf", "I_zf", "kg m²", "front inertia, z (steering axis)"),
    ("I_xr", "I_xr", "kg m²", "rear inertia, x"), ("I_yr", "I_yr", "kg m²", "rear inertia, y"),
    ("I_zr", "I_zr", "kg m²", "rear inertia, z"),
    ("I_xzr", "I_xzr", "kg m²", "rear product of inertia"),
    ("I_wf", "I_wf", "kg m²", "front wheel spin inertia"),
    ("I_wr", "I_wr", "kg m²", "rear wheel spin inertia"),
    ("p", "p", "m", "wheelbase"), ("a_n", "a_n", "m", "normal trail"),
    ("epsilon_deg", "ε", "deg", "caster angle"),
    ("r_f", "r_f", "m", "front wheel radius"), ("r_r", "r_r", "m", "rear wheel radius"),
    ("rho_f", "ρ_f", "m", "front torus centre-line radius"),
    ("rho_r", "ρ_r", "m", "rear torus centre-line radius"),
    ("b_r", "b_r", "m", "rear CoM ahead of the rear contact"),
    ("h_r", "h_r", "m", "rear CoM height"),
    ("e_f", "e_f", "m", "front CoM offset from the steering axis"),
    ("l_z", "l_z", "m", "front CoM below Q along the axis"),
    ("b_q", "b_q", "m", "point Q ahead of the rear contact"), ("h_q", "h_q", "m", "Q height"),
]
RIDER_ROWS = [("m_b", "m_b", "kg"), ("I_xb", "I_xb", "kg m²"), ("I_yb", "I_yb", "kg m²"),
              ("I_zb", "I_zb", "kg m²"), ("b_b", "b_b", "m"), ("h_b", "h_b", "m"),
              ("l_b", "l_b", "m")]
TYRE_ROWS = [("d1", "d_1", "–"), ("d2", "d_2", "–"), ("d4", "d_4", "–"), ("d5", "d_5", "–"),
             ("d6", "d_6", "–"), ("d7", "d_7", "–"), ("C", "C", "–"),
             ("C_phi", "C_φ / C_λ", "–"), ("N0", "N0 (nominal load)", "N"),
             ("t0", "t0 (pneumatic trail at zero slip)", "m"),
             ("M1", "M1 / N (twisting torque per unit load)", "m"),
             ("lambda_max", "λ_max (slip limit)", "rad"),
             ("f_w", "f_w (rolling resistance)", "–"), ("C_lambda_scale", "C_λ scale", "–")]
PACKAGES = ["numpy", "scipy", "pandas", "matplotlib", "contourpy", "pillow", "jinja2",
            "markupsafe", "pyyaml", "jsonschema", "snakemake"]
CODE = ["solver/**/*.py", "solver/**/*.yaml", "workflow/**/*.smk", "workflow/**/*.py",
        "workflow/resources/*", "Snakefile", "matplotlibrc", "reports/templates/**/*",
        "reports/validation_notes.yaml"]


def code_files(root: Path) -> list[Path]:
    """The code and data files that, besides the config, decide the report's content."""
    out = set()
    for pattern in CODE:
        out.update(p for p in Path(root).glob(pattern)
                   if p.is_file() and "__pycache__" not in p.parts)
    return sorted(out)


def vehicle_params(path: Path) -> dict:
    """The vehicle's parameters with the solver's defaults filled in, by the one vehicle loader
    (the plan has loaded every vehicle file already, so a bad one stopped the run before this;
    any problem is its one-line InputError)."""
    from solver import load_vehicle

    vehicle = load_vehicle(str(path))
    # keys filled by solver.vehicle.estimates (not in the file) are marked in the vehicle table
    return {**vehicle.params, "_estimated": tuple(r["key"] for r in vehicle.estimated)}


def vehicle_tables(vehicles: list[tuple[str, Path]]) -> dict:
    """Columns = vehicles (manifest order); rows = parameters, rider block, tyre (front/rear)."""
    params = {vid: vehicle_params(p) for vid, p in vehicles}
    cols = [{"id": vid, "name": str(params[vid].get("name", vid)), "file": str(p)}
            for vid, p in vehicles]
    body = [{"symbol": sym, "unit": unit, "meaning": what,
             "values": [params[v].get(key) for v, _ in vehicles],
             "estimated": [key in params[v].get("_estimated", ()) for v, _ in vehicles]}
            for key, sym, unit, what in VEHICLE_ROWS]
    rider = [{"symbol": sym, "unit": unit, "values": [params[v].get(key) for v, _ in vehicles]}
             for key, sym, unit in RIDER_ROWS]
    tyre = []
    for key, sym, unit in TYRE_ROWS:
        vals = [[params[v].get(f"{key}_f"), params[v].get(f"{key}_r")] for v, _ in vehicles]
        if any(x != [None, None] for x in vals):
            tyre.append({"symbol": sym, "unit": unit, "values": vals, "pair": True})
    extra = [{"symbol": "μ_f (front longitudinal force / N_f)", "unit": "–",
              "values": [params[v].get("mu_f") for v, _ in vehicles]}]
    return {"columns": cols, "body": body, "rider": rider, "tyre": tyre + extra,
            "params": params}


_KEY = re.compile(r"^(?P<indent>\s*)(?:- )?(?P<key>[A-Za-z0-9_]+):\s*(?P<value>[^#]*?)\s*"
                  r"(?:#\s*(?P<comment>.*))?$")


def _subtree(data, dotted: str):
    for part in dotted.split("."):
        if not isinstance(data, dict) or part not in data:
            return None
        data = data[part]
    return data


def block_table(value) -> dict | None:
    """A block value as a small table: a list of mappings (battery positions) gives one row
    per item; a mapping of scalars gives one row. None for anything else."""
    items = value if isinstance(value, list) else [value]
    if not items or not all(isinstance(i, dict) for i in items):
        return None
    if any(isinstance(x, (dict, list)) for i in items for x in i.values()):
        return None
    cols = list(dict.fromkeys(k for i in items for k in i))
    return {"columns": cols, "rows": [[i.get(c) for c in cols] for i in items]}


def config_assumptions(text: str) -> list[dict]:
    """Every `key: value  # comment` of config.yaml with its dotted key path: the stated
    assumptions and rationales of the studies (comment-only lines are section notes). A key
    whose value is a block (e.g. a list of battery positions) carries it as a small table
    (`table`); a comment block right above a key counts as its rationale when it says
    'assumption'."""
    data = yaml.safe_load(text) or {}
    stack: list[tuple[int, str]] = []
    out = []
    above: list[str] = []
    for line in text.splitlines():
        if line.lstrip().startswith("#"):
            above.append(line.strip().lstrip("#").strip())
            continue
        pending, above = " ".join(above), []
        if not line.strip():
            continue
        m = _KEY.match(line)
        if not m:
            continue
        indent = len(m["indent"])
        while stack and stack[-1][0] >= indent:
            stack.pop()
        stack.append((indent, m["key"]))
        key = ".".join(k for _, k in stack)
        comment = m["comment"] or ""
        if not comment and "assumption" in pending.lower() and \
                not isinstance(_subtree(data, key), dict):  # not a section's header comment
            comment = pending
        if comment:
            value, table = m["value"].strip(), None
            if not value and _subtree(data, key) is not None:
                table = block_table(_subtree(data, key))
                if table is None:
                    value = yaml.safe_dump(_subtree(data, key), default_flow_style=True,
                                           sort_keys=False, width=80).strip()
            out.append({"key": key, "value": value, "table": table,
                        "comment": comment.strip()})
    return out


def display_path(path: Path, root: Path) -> str:
    """The path relative to the working directory or repository root (no machine paths)."""
    p = Path(path).resolve()
    for base in (Path.cwd().resolve(), Path(root).resolve()):
        if p.is_relative_to(base):
            return str(p.relative_to(base))
    return p.name


def digest(paths: list[Path], root: Path) -> str:
    """SHA-256 over (display path, bytes) of every input file, sorted by path."""
    h = hashlib.sha256()
    for rel, p in sorted((display_path(p, root), Path(p)) for p in paths):
        h.update(rel.encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()


def versions() -> list[tuple[str, str]]:
    out = [("python", platform.python_version())]
    for name in PACKAGES:
        try:
            out.append((name, md.version(name)))
        except md.PackageNotFoundError:
            out.append((name, "not installed"))
    return out
