"""Solving the steady turn: the square system of SPEC section 2 to a stated tolerance.

Unknowns (delta, lambda_f, lambda_r, psi_n, N_f, N_r, F_f, F_r, S_r) for given (phi, R_c); or
(R_c, ...) for given (phi, delta); or (phi, delta, ...) for given (V, R_c). The six balances are
linear in the forces and psi_n^2 for a given configuration and are solved exactly; the outer
unknowns (steer or radius or roll, and the two slips) are found by a vectorised Newton iteration
with a forward-difference Jacobian and backtracking on the kinematic relation (3.13) and the two
Magic-Formula relations. The reported residual is the largest scaled residual of all nine
equations at the returned state.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from .equilibrium import G, balance_system, place, solve_balance
from .geometry import GEOMETRIES, Geometry, steer_from_kinematic, vehicle_geometry
from .tyre import cornering_stiffness, magic_formula, peak_force, tyre_parameters

EQUATIONS = ("printed", "appendix")
TOLERANCE = 1e-9
MAX_ITERATIONS = 60
TORQUE_PARTS = ("gravity", "centripetal", "normal", "lateral", "longitudinal", "tyre_moment",
                "gyroscopic")


@dataclass(frozen=True)
class Options:
    """Model options of one solve (SPEC section 5) and the road bank angle."""

    bank: float = 0.0          # rad, positive = banked toward the turn centre
    geometry: str = "exact"        # validated on the Whipple benchmark (issue 8)
    equations: str = "printed"
    tyres: str = "magic_formula"   # or "rigid": no slip, lateral forces are constraint forces
    rear_d0_typo: bool = False     # diagnostic only: the appendix's `Dyr/D0f` (SPEC section 7)

    def __post_init__(self):
        if self.geometry not in GEOMETRIES:
            raise ValueError(f"geometry {self.geometry!r}: expected one of {GEOMETRIES}")
        if self.equations not in EQUATIONS:
            raise ValueError(f"equations {self.equations!r}: expected one of {EQUATIONS}")
        if self.tyres not in ("magic_formula", "rigid"):
            raise ValueError(f"tyres {self.tyres!r}: expected 'magic_formula' or 'rigid'")


class _Problem:
    """Residuals of one input mode for the rows still iterating."""

    def __init__(self, vehicle, options, mode, fixed):
        self.vehicle, self.options, self.mode, self.fixed = vehicle, options, mode, fixed
        self.tf, self.tr = tyre_parameters(vehicle, "f"), tyre_parameters(vehicle, "r")
        self.p = vehicle.params["p"]
        # leading unknowns that move the configuration (the rest leave the geometry as is)
        self.n_geometric = {"roll_radius": 1, "roll_steer": 0, "speed_radius": 2}[mode]

    def unpack(self, x, idx):
        f = {k: v[idx] for k, v in self.fixed.items()}
        if self.mode == "roll_radius":
            phi, delta, radius = f["phi"], x[:, 0], f["radius"]
        elif self.mode == "roll_steer":
            phi, delta, radius = f["phi"], f["delta"], self.p / x[:, 0]
        else:
            phi, delta, radius = x[:, 0], x[:, 1], f["radius"]
        return phi, delta, radius, x[:, -2], x[:, -1]

    def predict(self, x):
        """One pass of the thesis's fixed-point scheme (linear tyres) as the starting point:
        the forces at the first guess give the slips, and the slips a new steer or radius."""
        idx = np.arange(x.shape[0])
        _, st = self.evaluate(x, idx)
        slips = []
        for F, N, gamma, tyre in ((st["F_f"], st["N_f"], st["camber_f"], self.tf),
                                  (st["F_r"], st["N_r"], st["phi"], self.tr)):
            stiffness = cornering_stiffness(-N, tyre) / (1 + tyre["d5"] * gamma**2)
            camber_thrust = tyre["C_phi"] / tyre["scale"] * stiffness * gamma
            slips.append(-(F - camber_thrust) / stiffness)
        lam_f, lam_r = (np.clip(np.nan_to_num(s), -0.08, 0.08) for s in slips)
        out = x.copy()
        out[:, -2], out[:, -1] = lam_f, lam_r
        geom = st["geom"]
        if self.mode == "roll_radius":      # (2.22): the kinematic steer for the new slips
            R = st["radius"]
            Delta = np.arctan2(geom.dX + R * np.sin(lam_r), R * np.cos(lam_r) - geom.dY) - lam_f
            eps = np.radians(self.vehicle.params["epsilon_deg"])
            out[:, 0] = steer_from_kinematic(st["phi"], Delta, eps)
        return out

    def evaluate(self, x, idx, geom=None):
        """Residual vector (n, m) and the state it implies (reusing `geom` when given)."""
        phi, delta, radius, lam_f, lam_r = self.unpack(x, idx)
        if geom is None:
            geom = vehicle_geometry(self.vehicle, phi, delta, self.options.geometry)
        pl = place(geom, radius, lam_f, lam_r, self.options.bank)
        A, b = balance_system(self.vehicle, geom, pl, phi, lam_f, lam_r, self.tf, self.tr)
        y = solve_balance(A, b)
        N_f, N_r, F_f, F_r, S_r, s = y.T
        S_f = self.vehicle.params["mu_f"] * N_f
        num = geom.dX * np.cos(geom.Delta + lam_f) + geom.dY * np.sin(geom.Delta + lam_f)
        kin = num / radius - np.sin(geom.Delta + lam_f - lam_r)                   # (3.13)
        camber_f = phi if self.options.equations == "appendix" else geom.beta
        with np.errstate(invalid="ignore", divide="ignore"):
            Ff_mf, arg_f, D_f = magic_formula(-lam_f, camber_f, -N_f, S_f, self.tf)
            typo = (peak_force(-N_f, camber_f, self.tf) if self.options.rear_d0_typo else None)
            Fr_mf, arg_r, D_r = magic_formula(-lam_r, phi, -N_r, S_r, self.tr, typo)
            if self.options.tyres == "rigid":
                res = [kin, lam_f, lam_r]
            else:
                res = [kin, (F_f - Ff_mf) / -N_f, (F_r - Fr_mf) / -N_r]
            if self.mode == "speed_radius":
                # relative (V as asked), down to a lateral acceleration of 1e-6 g
                target = self.fixed["s_target"][idx]
                res.append((s - target) / (target + 1e-6 * G / radius))
        state = dict(phi=phi, delta=delta, radius=radius, lam_f=lam_f, lam_r=lam_r, geom=geom,
                     pl=pl, A=A, b=b, y=y, N_f=N_f, N_r=N_r, F_f=F_f, F_r=F_r, S_r=S_r, S_f=S_f,
                     s=s, camber_f=camber_f, arg_f=arg_f, arg_r=arg_r, D_f=D_f, D_r=D_r)
        return np.stack(res, axis=-1), state


def _newton(problem, x0, tol, max_iter):
    """Vectorised damped quasi-Newton (Broyden updates of a forward-difference Jacobian).

    Returns x, converged flags and iteration counts. A row whose line search fails with an
    updated Jacobian gets a fresh finite-difference one; failing with a fresh one, it stops
    unconverged (reported as no solution).
    """
    n, m = x0.shape
    x = x0.copy()
    converged = np.zeros(n, bool)
    iterations = np.zeros(n, int)
    active = np.arange(n)
    step_limit = np.array([0.2] * (m - 2) + [0.05, 0.05])
    r, state = problem.evaluate(x, active)
    geom = state["geom"]
    norm = np.max(np.abs(r), axis=1)
    J = np.zeros((n, m, m))
    fresh = np.ones(n, bool)          # needs a finite-difference Jacobian
    for _ in range(max_iter):
        done = np.isfinite(norm) & (norm <= tol)
        converged[active[done]] = True
        keep = ~done & np.isfinite(norm)
        active, r, norm, J, fresh = active[keep], r[keep], norm[keep], J[keep], fresh[keep]
        geom = _subset(geom, keep)
        if active.size == 0:
            break
        iterations[active] += 1
        xa = x[active]
        if fresh.any():
            J[fresh] = _fd_jacobian(problem, xa[fresh], active[fresh], r[fresh],
                                    _subset(geom, fresh))
        was_fresh = fresh.copy()
        singular = ~np.isfinite(J).all(axis=(1, 2)) | (np.abs(np.linalg.det(J)) < 1e-300)
        J[singular] = np.eye(m)
        dx = -np.linalg.solve(J, np.nan_to_num(r)[..., None])[..., 0]
        dx /= np.maximum(np.max(np.abs(dx) / step_limit, axis=1), 1.0)[:, None]
        t = np.ones(active.size)
        pending = np.arange(active.size)
        new_x, new_r, new_norm, new_geom = xa.copy(), r.copy(), norm.copy(), geom
        for _ in range(6):
            trial = xa[pending] + t[pending, None] * dx[pending]
            rt, st = problem.evaluate(trial, active[pending])
            nt = np.max(np.abs(rt), axis=1)
            ok = np.isfinite(nt) & (nt < norm[pending])
            accepted = pending[ok]
            new_x[accepted], new_r[accepted], new_norm[accepted] = trial[ok], rt[ok], nt[ok]
            new_geom = _assign(new_geom, accepted, _subset(st["geom"], ok))
            pending = pending[~ok]
            if pending.size == 0:
                break
            t[pending] *= 0.5
        # Broyden's update where a step was taken; a fresh Jacobian where the search failed
        step = new_x - xa
        moved = np.setdiff1d(np.arange(active.size), pending)
        ds, dr = step[moved], new_r[moved] - r[moved]
        denom = np.einsum("ij,ij->i", ds, ds)
        J[moved] += ((dr - (J[moved] @ ds[..., None])[..., 0]) / denom[:, None])[..., None] \
            * ds[:, None, :]
        fresh[:] = False
        fresh[pending] = True
        new_norm[pending[was_fresh[pending]]] = np.nan   # failed with a fresh Jacobian: stop
        x[active] = new_x
        r, norm, geom = new_r, new_norm, new_geom
    return x, converged, iterations


def _fd_jacobian(problem, xa, rows, r, geom, h=1e-7):
    m = xa.shape[1]
    J = np.empty((xa.shape[0], m, m))
    for j in range(m):
        xp = xa.copy()
        xp[:, j] += h
        reuse = geom if j >= problem.n_geometric else None
        J[:, :, j] = (problem.evaluate(xp, rows, reuse)[0] - r) / h
    return J


def _subset(geom, mask):
    return Geometry(**{f.name: getattr(geom, f.name)[mask] for f in fields(Geometry)})


def _assign(geom, rows, part):
    """A copy of geom with `rows` replaced by the rows of `part`."""
    out = {}
    for f in fields(Geometry):
        values = getattr(geom, f.name).copy()
        values[rows] = getattr(part, f.name)
        out[f.name] = values
    return Geometry(**out)


def _broadcast(**inputs):
    arrays = {k: np.asarray(v, dtype=float) for k, v in inputs.items() if v is not None}
    shape = np.broadcast_shapes(*(a.shape for a in arrays.values()))
    return shape, {k: np.broadcast_to(a, shape).ravel() for k, a in arrays.items()}


def solve_states(vehicle, *, roll_deg=None, radius_m=None, steer_deg=None, speed_kmh=None,
                 options=Options(), tol=TOLERANCE, max_iter=MAX_ITERATIONS):
    """Solve every input combination at once; returns (shape, dict of flat arrays)."""
    mode = _mode(roll_deg, radius_m, steer_deg, speed_kmh)
    shape, flat = _broadcast(roll=roll_deg, radius=radius_m, steer=steer_deg, speed=speed_kmh)
    v = vehicle.params
    eps = np.radians(v["epsilon_deg"])
    fixed = {}
    if mode == "roll_radius":
        fixed = {"phi": np.radians(flat["roll"]), "radius": flat["radius"]}
        delta0 = steer_from_kinematic(fixed["phi"], np.arctan(v["p"] / fixed["radius"]), eps)
        x0 = np.stack([delta0, np.zeros_like(delta0), np.zeros_like(delta0)], axis=-1)
    elif mode == "roll_steer":
        fixed = {"phi": np.radians(flat["roll"]), "delta": np.radians(flat["steer"])}
        geom = vehicle_geometry(vehicle, fixed["phi"], fixed["delta"], options.geometry)
        curvature0 = v["p"] * np.sin(geom.Delta) / (geom.dX * np.cos(geom.Delta)
                                                    + geom.dY * np.sin(geom.Delta))
        x0 = np.stack([curvature0, np.zeros_like(curvature0), np.zeros_like(curvature0)], -1)
    else:
        speed = flat["speed"] / 3.6
        fixed = {"radius": flat["radius"], "s_target": (speed / flat["radius"]) ** 2}
        phi0 = np.arctan(speed**2 / (G * flat["radius"]))
        delta0 = steer_from_kinematic(phi0, np.arctan(v["p"] / fixed["radius"]), eps)
        x0 = np.stack([phi0, delta0, np.zeros_like(phi0), np.zeros_like(phi0)], axis=-1)
    problem = _Problem(vehicle, options, mode, fixed)
    if options.tyres == "magic_formula":
        x0 = problem.predict(x0)
    x, converged, iterations = _newton(problem, x0, tol, max_iter)
    everything = np.arange(x.shape[0])
    r, state = problem.evaluate(x, everything)
    state.update(residual_vector=r, converged=converged, iterations=iterations, mode=mode,
                 inputs=flat)
    return shape, state, problem


def _mode(roll, radius, steer, speed):
    given = tuple(name for name, value in (("roll", roll), ("radius", radius), ("steer", steer),
                                           ("speed", speed)) if value is not None)
    modes = {("roll", "radius"): "roll_radius", ("roll", "steer"): "roll_steer",
             ("radius", "speed"): "speed_radius"}
    if given not in modes:
        raise ValueError("give (roll, radius), (roll, steer) or (speed, radius); got "
                         f"{', '.join(given) or 'nothing'}")
    return modes[given]
