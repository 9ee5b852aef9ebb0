"""A reference for the steady turn and its modes: the Whipple benchmark bicycle derived with
sympy.physics.mechanics (Kane's method with the rolling constraints), independent of the
solver. Used by tests/test_stability_knife_edge.py; not part of the solver.

The machine is that of Meijaard, Papadopoulos, Ruina & Schwab (2007), Proc. R. Soc. A 463,
Table 1: four rigid bodies (rear wheel R, rear frame B, front frame H, front wheel F), the
parameters written here from the paper (not read from the solver or from the vehicle file, so
that the file's lumping into two assemblies is part of what a comparison checks; the paper's
Table 2 eigenvalues at zero roll check these numbers). Knife-edge wheels roll without slip on
flat ground with point contacts.

Axes as the paper's: N inertial, z down; the rear contact is the origin of each body's
position at the reference (upright, straight) configuration. Coordinates q3 yaw, q4 roll,
q5 pitch (dependent: the front contact touches the ground), q6 rear wheel angle, q7 steer, q8
front wheel angle; speeds u_i = q_i'. The rear wheel's rolling constraint is built in (every
velocity is formed from its material contact point at rest); the front contact's velocity
gives three constraints (two of rolling, one the rate of the contact constraint), so yaw rate,
pitch rate and front wheel rate depend on the roll rate, rear wheel rate and steer rate. A steer
torque T acts between the frames about the steering axis (T > 0 steers right).

Numerically (numpy functions from sympy.lambdify): the state x = (roll, steer, roll rate,
rear wheel rate, steer rate), each evaluation solving the contact constraint for the pitch
(Newton) and the velocity constraints for the dependent speeds; the steady turn at a roll and
speed by Newton on the roll and steer accelerations in (steer, T); its state matrix by central
differences of x' = f(x, T) with T held (free rolling: the speed is a state), 5 eigenvalues,
one of them zero (the family of steady turns at that torque).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
import scipy.optimize
import sympy as sm
import sympy.physics.mechanics as me

# Meijaard et al. (2007), Table 1
G = 9.81
W, C, LAM = 1.02, 0.08, np.pi / 10
R_R, M_R, I_RXX, I_RYY = 0.3, 2.0, 0.0603, 0.12
X_B, Z_B, M_B = 0.3, -0.9, 85.0
I_B = ((9.2, 0.0, 2.4), (0.0, 11.0, 0.0), (2.4, 0.0, 2.8))
X_H, Z_H, M_H = 0.9, -0.7, 4.0
I_H = ((0.05892, 0.0, -0.00756), (0.0, 0.06, 0.0), (-0.00756, 0.0, 0.00708))
R_F, M_F, I_FXX, I_FYY = 0.35, 3.0, 0.1405, 0.28
# positions in the speeds u3..u8: independent roll, rear wheel and steer rates; dependent yaw,
# pitch and front wheel rates
IND, DEP = [1, 3, 4], [0, 2, 5]


def _dyadic(frame, tensor):
    """The tensor (components in frame's axes) as a dyadic."""
    axes = (frame.x, frame.y, frame.z)
    return sum((float(tensor[i][j]) * (axes[i] | axes[j]) for i in range(3) for j in range(3)),
               me.Dyadic(0))


def derive():
    """Kane's equations: a dict of numpy functions of (roll, pitch, steer) and the speeds."""
    q3, q4, q5, q6, q7, q8 = me.dynamicsymbols("q3:9")
    u3, u4, u5, u6, u7, u8 = me.dynamicsymbols("u3:9")
    T = sm.Symbol("T")
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [q3, N.z])                  # yaw
    B = A.orientnew("B", "Axis", [q4, A.x])                  # roll
    Cf = B.orientnew("Cf", "Axis", [q5, B.y])                # pitch: the rear frame
    D = Cf.orientnew("D", "Axis", [q6, Cf.y])                # rear wheel
    S = Cf.orientnew("S", "Axis", [LAM, Cf.y])               # S.z: the steering axis, down
    E = S.orientnew("E", "Axis", [q7, S.z])                  # front frame
    F = E.orientnew("F", "Axis", [q8, E.y])                  # front wheel
    A.set_ang_vel(N, u3 * N.z)
    B.set_ang_vel(A, u4 * A.x)
    Cf.set_ang_vel(B, u5 * B.y)
    D.set_ang_vel(Cf, u6 * Cf.y)
    E.set_ang_vel(S, u7 * S.z)
    F.set_ang_vel(E, u8 * E.y)

    # the reference configuration in the rear frame's axes, and the front frame's in S axes
    s_x = np.array([np.cos(LAM), 0.0, -np.sin(LAM)])         # S.x in Cf axes
    s_z = np.array([np.sin(LAM), 0.0, np.cos(LAM)])          # S.z in Cf axes
    rot = np.array([s_x, [0.0, 1.0, 0.0], s_z])              # Cf components -> S components

    def in_front(x, z):
        """A point of the front frame, (x, z) from the rear contact at the reference, as an
        offset from Q (the steering axis at the ground) in E's axes."""
        d = rot @ np.array([x - (W + C), 0.0, z])
        return float(d[0]) * E.x + float(d[2]) * E.z

    P = me.Point("P")                                         # rear contact, material point
    P.set_vel(N, 0)
    Do = P.locatenew("Do", -R_R * B.z)
    Do.v2pt_theory(P, N, D)
    Bo = Do.locatenew("Bo", X_B * Cf.x + (Z_B + R_R) * Cf.z)
    Bo.v2pt_theory(Do, N, Cf)
    Q = Do.locatenew("Q", (W + C) * Cf.x + R_R * Cf.z)
    Q.v2pt_theory(Do, N, Cf)
    Ho = Q.locatenew("Ho", in_front(X_H, Z_H))
    Ho.v2pt_theory(Q, N, E)
    Fo = Q.locatenew("Fo", in_front(W, -R_F))
    Fo.v2pt_theory(Q, N, E)
    tilt = N.z.dot(E.y)
    down = (N.z - tilt * E.y) / sm.sqrt(1 - tilt**2)          # in the wheel plane, to the road
    Fn = Fo.locatenew("Fn", R_F * down)
    Fn.v2pt_theory(Fo, N, F)
    holonomic = Fn.pos_from(P).dot(N.z)
    nonholonomic = [Fn.vel(N).dot(A.x), Fn.vel(N).dot(A.y), Fn.vel(N).dot(A.z)]

    I_H_S = rot @ np.array(I_H) @ rot.T                       # the head's tensor in S (= E) axes
    bodies = [
        # a wheel's tensor is the same in its frame's axes (axisymmetric): its angle drops out
        me.RigidBody("R", Do, D, M_R, (me.inertia(Cf, I_RXX, I_RYY, I_RXX), Do)),
        me.RigidBody("B", Bo, Cf, M_B, (_dyadic(Cf, I_B), Bo)),
        me.RigidBody("H", Ho, E, M_H, (_dyadic(E, I_H_S), Ho)),
        me.RigidBody("F", Fo, F, M_F, (me.inertia(E, I_FXX, I_FYY, I_FXX), Fo)),
    ]
    loads = [(b.masscenter, b.mass * G * N.z) for b in bodies]
    loads += [(E, T * S.z), (Cf, -T * S.z)]
    qs, us = [q3, q4, q5, q6, q7, q8], [u3, u4, u5, u6, u7, u8]
    # Kane's equations in all six speeds (the generalised forces for each speed as if it were
    # free); the constraints are applied numerically in Whipple.rates(), as Kane's method does:
    # the independent equations are F_ind + A^T F_dep = 0 with u_dep = A u_ind. (KanesMethod's
    # own symbolic elimination divides by a pivot that vanishes upright.)
    kane = me.KanesMethod(N, q_ind=qs, u_ind=us,
                          kd_eqs=[q.diff() - u for q, u in zip(qs, us, strict=True)])
    kane.kanes_equations(bodies, loads)
    t = me.dynamicsymbols._t
    con = sm.Matrix(nonholonomic)
    con_dot = me.msubs(con.diff(t), {q.diff(): u for q, u in zip(qs, us, strict=True)})

    # numpy functions of plain symbols: (roll, pitch, steer), the six speeds, T and the yaw
    # (which the equations hold only through sin^2 + cos^2; the tests check it drops out)
    plain_q = sm.symbols("phi theta delta")
    plain_u = sm.symbols("u3:9")
    psi = sm.Symbol("psi")
    swap = dict(zip([q4, q5, q7, *us, q3], [*plain_q, *plain_u, psi], strict=True))
    M = me.msubs(kane.mass_matrix, swap)
    f = me.msubs(kane.forcing, swap)
    con, con_dot = me.msubs(con, swap), me.msubs(con_dot, swap)
    accel = {u.diff(t): 0 for u in us}
    con_dot_u = me.msubs(con_dot, {u.diff(t): sm.Symbol(f"a{i}") for i, u in enumerate(us)})
    K_acc = con_dot_u.jacobian(sm.symbols("a0:6"))
    rest_acc = me.msubs(con_dot, accel)
    for expr in (M, f, K_acc, rest_acc, con):
        assert not set(me.find_dynamicsymbols(expr)), me.find_dynamicsymbols(expr)
    hol = me.msubs(sm.Matrix([holonomic]), swap)[0]
    assert not set(me.find_dynamicsymbols(hol))
    args = (*plain_q, *plain_u, T, psi)
    geo = (*plain_q, psi)
    return {
        "mass": sm.lambdify(args, M, cse=True),
        "forcing": sm.lambdify(args, f, cse=True),
        "contact": sm.lambdify(plain_q, hol, cse=True),
        "contact_pitch": sm.lambdify(plain_q, hol.diff(plain_q[1]), cse=True),
        "constraint": sm.lambdify(geo, con.jacobian(plain_u), cse=True),
        "constraint_rest": sm.lambdify(geo, con.subs({u: 0 for u in plain_u}), cse=True),
        "constraint_acc": sm.lambdify(geo, K_acc, cse=True),
        "constraint_acc_rest": sm.lambdify((*geo, *plain_u), rest_acc, cse=True),
    }


class Whipple:
    """The benchmark bicycle's nonlinear equations, numerically, from derive()."""

    def __init__(self):
        self.eq = derive()

    def pitch(self, phi, delta):
        """The pitch that keeps the front wheel on the ground (Newton from zero)."""
        theta = 0.0
        for _ in range(50):
            step = self.eq["contact"](phi, theta, delta) / self.eq["contact_pitch"](
                phi, theta, delta)
            theta -= step
            if abs(step) < 1e-15:
                return theta
        raise RuntimeError("the front contact did not converge")

    def speeds(self, phi, theta, delta, u_ind, yaw=0.0):
        """All six speeds (u3..u8) from the independent (roll rate u4, rear wheel rate u6,
        steer rate u7), and the matrix A of u_dep = A u_ind: the velocity constraints are
        linear in the speeds."""
        K = np.asarray(self.eq["constraint"](phi, theta, delta, yaw), float)
        rest = np.asarray(self.eq["constraint_rest"](phi, theta, delta, yaw), float).ravel()
        assert np.abs(rest).max() < 1e-12
        A = -np.linalg.solve(K[:, DEP], K[:, IND])
        u = np.zeros(6)
        u[IND] = u_ind
        u[DEP] = A @ np.asarray(u_ind, float)
        return u, A

    def rates(self, x, torque, yaw=0.0):
        """x' for x = (roll, steer, roll rate, rear wheel rate, steer rate) and the steer
        torque (the yaw is ignorable on flat ground). The six accelerations solve Kane's three
        independent equations (F_ind + A^T F_dep = 0, F = forcing - M u') and the three
        constraints' time derivatives."""
        phi, delta, u4, u6, u7 = x
        theta = self.pitch(phi, delta)
        u, A = self.speeds(phi, theta, delta, (u4, u6, u7), yaw)
        args = (phi, theta, delta, *u, torque, yaw)
        M = np.asarray(self.eq["mass"](*args), float)
        f = np.asarray(self.eq["forcing"](*args), float).ravel()
        P = np.zeros((3, 6))
        P[:, IND] = np.eye(3)
        P[:, DEP] = A.T
        Ka = np.asarray(self.eq["constraint_acc"](phi, theta, delta, yaw), float)
        ga = np.asarray(self.eq["constraint_acc_rest"](phi, theta, delta, yaw, *u),
                        float).ravel()
        ud = np.linalg.solve(np.vstack([P @ M, Ka]), np.concatenate([P @ f, -ga]))
        return np.array([u4, u7, ud[1], ud[3], ud[4]])

    def steady_turn(self, roll_rad, speed_mps, steer_guess):
        """(steer, steer torque, state x, yaw rate) of the steady turn at a roll and speed: the
        rear contact moves at V = -r_R (pitch rate + rear wheel rate), the pitch rate being zero
        here; steer and T make the roll and steer accelerations vanish."""
        u6 = -speed_mps / R_R

        def acc(z):
            d = self.rates(np.array([roll_rad, z[0], 0.0, u6, 0.0]), z[1])
            return d[[2, 4]]

        sol = scipy.optimize.root(acc, [steer_guess, 0.0], method="hybr", tol=1e-13)
        # (hybr may stop at its tolerance's limit; the accelerations say whether it is there)
        assert np.abs(acc(sol.x)).max() < 1e-10, (sol.message, acc(sol.x))
        delta, torque = sol.x
        x = np.array([roll_rad, delta, 0.0, u6, 0.0])
        theta = self.pitch(roll_rad, delta)
        u = self.speeds(roll_rad, theta, delta, (0.0, u6, 0.0))[0]
        return delta, torque, x, u[0]

    def state_matrix(self, x, torque, h=1e-6):
        """d x' / d x by central differences, the torque held."""
        scale = np.array([1.0, 1.0, 1.0, max(1.0, abs(x[3])), 1.0])
        cols = []
        for i in range(5):
            dx = np.zeros(5)
            dx[i] = h * scale[i]
            cols.append((self.rates(x + dx, torque) - self.rates(x - dx, torque)) / (2 * dx[i]))
        return np.stack(cols, axis=1)

    def eigenvalues(self, x, torque):
        return scipy.linalg.eigvals(self.state_matrix(x, torque))
