"""The Whipple benchmark bicycle of Meijaard, Papadopoulos, Ruina & Schwab (2007), Table 1,
lumped into the two assemblies of the thesis model, and its linearised steady turn.

Benchmark axes: x forward, y right, z down, origin at the rear contact; tensors as listed
(off-diagonal = tensor entries). K0, K2 are the paper's published matrices (its eq. and
Table 2 values) for the linearised equations M q'' + v C1 q' + (g K0 + v^2 K2) q = f.
"""

import numpy as np

from ..base.rotations import rot_y
from ..kernel.equilibrium import G  # the benchmark's g = 9.81 m/s^2 is the model's own
from ..vehicle.bodies import Body, combine

W, C, LAM = 1.02, 0.08, np.pi / 10
R_R, M_R, I_RXX, I_RYY = 0.3, 2.0, 0.0603, 0.12
X_B, Z_B, M_B = 0.3, -0.9, 85.0
I_B = [[9.2, 0, 2.4], [0, 11, 0], [2.4, 0, 2.8]]
X_H, Z_H, M_H = 0.9, -0.7, 4.0
I_H = [[0.05892, 0, -0.00756], [0, 0.06, 0], [-0.00756, 0, 0.00708]]
R_F, M_F, I_FXX, I_FYY = 0.35, 3.0, 0.1405, 0.28
K0 = np.array([[-80.95, -2.59951685249872], [-2.59951685249872, -0.80329488458618]])
K2 = np.array([[0.0, 76.59734589573222], [0.0, 2.65431523794604]])
H_Q = 0.7     # any point of the steering axis serves as Q


def _body(m, x, z, tensor):
    return Body(m, (x, 0.0, z), tuple(map(tuple, np.asarray(tensor, float))))


def whipple_vehicle_mapping():
    """Thesis-model keys of the benchmark bicycle, knife-edge wheels, no tyre moments."""
    rear = combine([_body(M_B, X_B, Z_B, I_B),
                    _body(M_R, 0.0, -R_R, np.diag([I_RXX, I_RYY, I_RXX]))])
    front = combine([_body(M_H, X_H, Z_H, I_H),
                     _body(M_F, W, -R_F, np.diag([I_FXX, I_FYY, I_FXX]))])
    R = rot_y(np.float64(LAM))              # front axes: z along the steering axis
    J_front = R.T @ front.inertia_array @ R
    J_rear = rear.inertia_array
    x_q = W + C - H_Q * np.tan(LAM)
    d = np.array([front.com[0] - x_q, -front.com[2] - H_Q])          # (forward, up) from Q
    return {
        "name": "Whipple benchmark bicycle (Meijaard et al. 2007)",
        "m_f": front.mass, "m_r": rear.mass,
        "I_xf": J_front[0, 0], "I_yf": J_front[1, 1], "I_zf": J_front[2, 2],
        "I_xzf": -J_front[0, 2],
        "I_xr": J_rear[0, 0], "I_yr": J_rear[1, 1], "I_zr": J_rear[2, 2], "I_xzr": -J_rear[0, 2],
        "I_wf": I_FYY, "I_wr": I_RYY,
        "p": W, "a_n": C * np.cos(LAM), "epsilon_deg": np.degrees(LAM),
        "r_f": R_F, "r_r": R_R, "rho_f": R_F, "rho_r": R_R,
        "b_r": rear.com[0], "h_r": -rear.com[2],
        "e_f": d @ [np.cos(LAM), np.sin(LAM)], "l_z": d @ [np.sin(LAM), -np.cos(LAM)],
        "b_q": x_q, "h_q": H_Q,
        "t0_f": 0.0, "t0_r": 0.0, "M1_f": 0.0, "M1_r": 0.0, "mu_f": 0.0, "f_w_f": 0.0,
        "f_w_r": 0.0,
    }


def linear_steady_turn(speed, roll):
    """Steer angle and steer torque of the linearised benchmark in a steady turn."""
    K = G * K0 + speed**2 * K2
    steer = -K[0, 0] * roll / K[0, 1]
    torque = K[1, 0] * roll + K[1, 1] * steer
    return steer, torque
