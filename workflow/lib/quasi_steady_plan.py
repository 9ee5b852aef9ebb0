"""The plan of the issue 14 studies (`aero`, `accel`): their blocks checked against the base
vehicle and the solver, expanded into the jobs' parameters. Called by plan._Builder.build;
every problem is one InputError line naming the config file, key, value and what was expected.
"""

from __future__ import annotations

from solver.base.errors import InputError

from .config import fail, parse_grid


def _block(builder, name):
    """(block, base id, its file, its Vehicle), or None when the block is off or absent."""
    c = builder.block(name)
    if c is None:
        return None
    base = builder.ref(f"{name}.base", c["base"])
    return (c, base, *builder.vehicles[base])


def _maps(builder):
    return {"geometry": builder.cfg["maps"]["geometry"],
            "equations": builder.cfg["maps"]["equations"]}


def aero(builder) -> dict:
    """The `aero` block: the vehicle with its air keys is built now (so a bad key stops the run)."""
    found = _block(builder, "aero")
    if found is None:
        return {}
    from solver.vehicle import vehicle_from_mapping

    c, _, path, vehicle = found
    mapping = {k: v for k, v in vehicle.params.items()}
    vehicle_from_mapping({**mapping, **c["air"]}, source=f"{builder.file} (aero.air)")
    speeds = parse_grid(c["speed_kmh"], builder.file, "aero.speed_kmh", low=0, low_open=True,
                        what="every speed (km/h)")
    radii = parse_grid(c["radius_m"], builder.file, "aero.radius_m", low=0, low_open=True,
                       what="every radius (m)")
    return {"vehicle_file": path, "air": dict(c["air"]),
            "air_density_kg_m3": float(c["air_density_kg_m3"]), "speed_kmh": speeds,
            "radius_m": radii, "check": dict(c["check"]), "options": _maps(builder)}


def accel(builder) -> dict:
    """The `accel` block: every a_x within the base vehicle's friction limit at zero roll."""
    found = _block(builder, "accel")
    if found is None:
        return {}
    from solver.states import check_accel

    c, base, path, vehicle = found
    accels = parse_grid(c["accel_mps2"], builder.file, "accel.accel_mps2")
    for key, values in (("accel.accel_mps2", accels),
                        ("accel.report_accel_mps2", c["report_accel_mps2"])):
        try:
            check_accel(vehicle, values)
        except InputError as exc:
            fail(builder.file, key, c[key.split(".")[1]], str(exc).split("; expected ")[-1]
                 + f" (the friction limit of {base} at zero roll)")
    return {"vehicle_file": path, "radius_m": float(c["radius_m"]), "accel_mps2": accels,
            "speeds_kmh": [float(v) for v in c["speeds_kmh"]],
            "report_accel_mps2": [float(a) for a in c["report_accel_mps2"]],
            "options": _maps(builder)}
