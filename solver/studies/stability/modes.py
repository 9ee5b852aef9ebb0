"""Eigenvalues of straight running against speed, followed along speed and named
(docs/MODEL.md §14.4): weave, wobble, capsize, castering, other.

Naming: the eigenvalues are computed on a fine speed grid (every requested speed plus steps of
at most FINE_STEP_MPS) and followed from one speed to the next by the assignment of least total
distance to each branch's linear extrapolation (scipy.optimize.linear_sum_assignment), so a
branch keeps its name where two real roots merge into a complex pair or modes cross. The
names are given once, at REFERENCE_SPEED_MPS (or a faster speed asked for), where the modes
are well apart. There, of the oscillatory modes with a damping ratio below OSCILLATING_ZETA (a
tyre-lag pair of real roots that has just merged, with a tiny imaginary part, is not an
oscillation), the one of lowest frequency is the weave; of the others below WOBBLE_MAX_HZ the
one whose eigenvector has the largest steer share |delta| / (|phi| + |delta|) is the wobble
(the front assembly oscillating about the steering axis); the real mode of smallest magnitude
is the capsize; with rigid tyres the other real mode is the castering (Meijaard et al. 2007's
name). Everything else, the tyre-lag modes, is `other`.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from scipy.optimize import brentq, linear_sum_assignment

from ...base.errors import InputError
from ...kernel.tyre import magic_formula, tyre_parameters
from ...vehicle.keys import defaults
from .linear_tyres import Tyres, tyre_state_matrix
from .linear_whipple import rigid_state_matrix, two_bodies, whipple_matrices

TYRES = ("elastic", "rigid")
MODES_COLUMNS = ("speed_kmh", "roll_deg", "mode", "real", "imag", "frequency_hz",
                 "damping_ratio")
FINE_STEP_MPS = 0.05
# the speed at which the branches are named (and up to which every grid is followed), so a
# speed's names do not depend on the grid asked for: the top of the motorcycle range, 140 km/h
REFERENCE_SPEED_MPS = 140 / 3.6
WOBBLE_MAX_HZ = 30.0
OSCILLATING_ZETA = 0.7
MODE_ORDER = ("weave", "wobble", "capsize", "castering", "other")
_SLIP_STEP = 1e-6      # rad: central difference of the Magic Formula at zero slip and camber


def steer_damping(vehicle, override=None) -> float:
    """The steer damping c_delta (N m s/rad): `override`, the vehicle's key, or its default."""
    if override is not None:
        return float(override)
    return float(vehicle.params.get("c_delta", defaults("stability")["c_delta"]))


def vehicle_tyres(vehicle, bodies=None) -> Tyres:
    """Each tyre's linear law at the static load: the linear-tyre keys when the vehicle gives
    them (C_alpha_<w> with C_gamma_<w>), else the slopes of the Magic Formula at zero slip and
    camber (solver/kernel/tyre.py); relaxation lengths sigma_<w> (default the wheel radius,
    Pacejka's rule of thumb), pneumatic trails t0_<w>."""
    p = vehicle.params
    bodies = bodies or two_bodies(vehicle)
    values = {}
    for wheel, load in zip("fr", bodies.static_loads_N, strict=True):
        a_key, g_key = f"C_alpha_{wheel}", f"C_gamma_{wheel}"
        if (a_key in p) != (g_key in p):
            given, missing = (a_key, g_key) if a_key in p else (g_key, a_key)
            raise InputError(f"{vehicle.source}: key {given!r} given without {missing!r}; "
                             f"expected both (a linear tyre of wheel '{wheel}') or neither "
                             "(the Magic Formula's stiffness)", code="missing_key",
                             keys=(missing,))
        if a_key in p:
            C_alpha, C_gamma = float(p[a_key]), float(p[g_key])
        else:
            tyre = tyre_parameters(vehicle, wheel)
            h = _SLIP_STEP

            def force(alpha, gamma, tyre=tyre, load=load):
                return float(magic_formula(alpha, gamma, load, 0.0, tyre)[0])
            C_alpha = (force(h, 0.0) - force(-h, 0.0)) / (2 * h)
            C_gamma = (force(0.0, h) - force(0.0, -h)) / (2 * h)
        values[wheel] = (C_alpha, C_gamma, float(p.get(f"sigma_{wheel}", p[f"r_{wheel}"])),
                         float(p[f"t0_{wheel}"]))
    (af, gf, sf, tf), (ar, gr, sr, tr) = values["f"], values["r"]
    return Tyres(C_alpha_f=af, C_alpha_r=ar, C_gamma_f=gf, C_gamma_r=gr, sigma_f=sf,
                 sigma_r=sr, trail_f=tf, trail_r=tr)


def state_matrices(vehicle, speeds_mps, tyres="elastic", steer_damping_Nms=None,
                   tyre_law=None):
    """State matrices (n, k, k) along speed: rigid tyres, x = (phi, delta, phi', delta');
    elastic, x = (v, r, phi, delta, phi', delta', F_f, F_r). `tyre_law` (a Tyres) replaces
    the vehicle's own (e.g. the very stiff tyres of the rigid limit). Returns (A, angle
    indices of phi and delta in x)."""
    if tyres not in TYRES:
        raise InputError(f"tyres {tyres!r}: expected one of {', '.join(TYRES)}")
    speeds = np.atleast_1d(np.asarray(speeds_mps, dtype=float))
    bodies = two_bodies(vehicle)
    damping = steer_damping(vehicle, steer_damping_Nms)
    if tyres == "rigid":
        matrices = whipple_matrices(bodies)
        return np.array([rigid_state_matrix(matrices, V, damping) for V in speeds]), (0, 1)
    if not (speeds > 0).all():
        raise InputError(f"speed {speeds.min():g} m/s: expected a speed > 0 with elastic tyres "
                         "(a side force builds up over a rolled distance)")
    law = tyre_law or vehicle_tyres(vehicle, bodies)
    return np.array([tyre_state_matrix(bodies, law, V, damping) for V in speeds]), (2, 3)


def _fine_grid(speeds):
    speeds = np.unique(np.asarray(speeds, dtype=float))
    if speeds.size == 1:
        return speeds
    pieces = [speeds[:1]]
    for low, high in zip(speeds[:-1], speeds[1:], strict=True):
        count = int(np.ceil((high - low) / FINE_STEP_MPS))
        pieces.append(np.linspace(low, high, count + 1)[1:])
    return np.concatenate(pieces)


def track(matrices):
    """Eigenvalues (n, k) and eigenvectors (n, k, k) along a grid of state matrices, each
    column one branch followed by least-distance assignment to its extrapolation."""
    return follow(scipy.linalg.eig(A) for A in matrices)


def follow(pairs):
    """(eigenvalues (n, k), eigenvectors (n, m, k)) from (values (k,), vectors (m, k)) per grid
    point, the columns reordered so each is one branch (least-distance assignment to its
    linear extrapolation)."""
    values, vectors = [], []
    for k, (lam, vec) in enumerate(pairs):
        if k:
            prev = values[-1]
            guess = 2 * prev - values[-2] if k > 1 else prev
            cost = np.abs(guess[:, None] - lam[None, :])
            _, order = linear_sum_assignment(cost)
            lam, vec = lam[order], vec[:, order]
        values.append(lam)
        vectors.append(vec)
    return np.array(values), np.array(vectors)


def name_branches(values_ref, vectors_ref, angles, rigid):
    """Mode name of each branch from its eigenvalue and eigenvector at the reference speed."""
    names = np.array(["other"] * values_ref.size, dtype=object)
    scale = np.maximum(1.0, np.abs(values_ref))
    oscillating = np.abs(values_ref.imag) > 1e-9 * scale
    phi, delta = np.abs(vectors_ref[angles[0]]), np.abs(vectors_ref[angles[1]])
    steer_share = delta / np.maximum(phi + delta, 1e-300)
    freq = np.abs(values_ref.imag) / (2 * np.pi)

    def pair(index):          # a complex branch and its conjugate share the name
        return np.flatnonzero(np.isclose(values_ref, np.conj(values_ref[index]), rtol=1e-9,
                                         atol=1e-12) | (np.arange(values_ref.size) == index))

    zeta = -values_ref.real / np.maximum(np.abs(values_ref), 1e-300)
    upper = np.flatnonzero(oscillating & (values_ref.imag > 0) & (zeta < OSCILLATING_ZETA))
    if upper.size:
        weave = upper[np.argmin(freq[upper])]
        names[pair(weave)] = "weave"
        rest = [i for i in upper if i != weave and freq[i] < WOBBLE_MAX_HZ]
        if rest and not rigid:
            names[pair(max(rest, key=lambda i: steer_share[i]))] = "wobble"
    real = np.flatnonzero(~oscillating)
    if real.size:
        ordered = real[np.argsort(np.abs(values_ref[real]))]
        names[ordered[0]] = "capsize"
        if rigid and ordered.size > 1:
            names[ordered[1]] = "castering"
    return names


def mode_branches(vehicle, speeds_mps, tyres="elastic", steer_damping_Nms=None,
                  tyre_law=None):
    """(fine speed grid, eigenvalues (n, k) by branch, branch names (k,))."""
    asked = np.atleast_1d(np.asarray(speeds_mps, dtype=float))
    grid = _fine_grid(np.append(asked, max(REFERENCE_SPEED_MPS, asked.max())))
    A, angles = state_matrices(vehicle, grid, tyres, steer_damping_Nms, tyre_law)
    values, vectors = track(A)
    names = name_branches(values[-1], vectors[-1], angles, tyres == "rigid")
    return grid, values, names


def modes_at(vehicle, speeds_mps, tyres="elastic", steer_damping_Nms=None, tyre_law=None):
    """{speed (m/s): [(name, eigenvalue), ...]} at the requested speeds, named by branch."""
    grid, values, names = mode_branches(vehicle, speeds_mps, tyres, steer_damping_Nms,
                                        tyre_law)
    out = {}
    for V in np.unique(np.asarray(speeds_mps, dtype=float)):
        k = int(np.argmin(np.abs(grid - V)))
        rows = sorted(zip(names, values[k], strict=True),
                      key=lambda nv: (MODE_ORDER.index(nv[0]), -abs(nv[1].imag),
                                     nv[1].real, -nv[1].imag))
        out[float(V)] = rows
    return out


def frequency_and_damping(eigenvalue):
    """(damped frequency |Im| / 2 pi in Hz, damping ratio -Re / |s|) of one eigenvalue."""
    s = complex(eigenvalue)
    size = abs(s)
    return abs(s.imag) / (2 * np.pi), (-s.real / size if size > 0 else float("nan"))


def critical_speeds(vehicle, mode, speeds_mps, tyres="elastic", steer_damping_Nms=None,
                    tyre_law=None, xtol=1e-12):
    """Speeds (m/s) where the real part of a named mode crosses zero, each as (speed, +1 if it
    turns unstable with rising speed, -1 if stable), found by brentq between grid points."""
    grid, values, names = mode_branches(vehicle, speeds_mps, tyres, steer_damping_Nms,
                                        tyre_law)
    columns = [j for j, n in enumerate(names) if n == mode]
    if not columns:
        return []
    # one member of a complex pair: the real parts agree
    column = max(columns, key=lambda j: values[-1, j].imag)
    real = values[:, column].real
    found = []
    for k in np.flatnonzero(np.sign(real[:-1]) * np.sign(real[1:]) < 0):
        low, high = grid[k], grid[k + 1]
        a, b = values[k, column], values[k + 1, column]

        def real_part(V, low=low, high=high, a=a, b=b):
            guess = a + (b - a) * (V - low) / (high - low)
            lam = scipy.linalg.eigvals(state_matrices(vehicle, [V], tyres, steer_damping_Nms,
                                                      tyre_law)[0][0])
            return lam[np.argmin(np.abs(lam - guess))].real
        found.append((brentq(real_part, low, high, xtol=xtol),
                      1 if real[k + 1] > real[k] else -1))
    return found
