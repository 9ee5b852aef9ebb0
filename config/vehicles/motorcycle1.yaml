# Motorcycle 1, thesis Table 4-3 (after Cossalter, Doria & Lot 1999). SI units, angles in degrees.
name: Motorcycle 1
m_f: 18.0
m_r: 153.4
I_xf: 1.80
I_yf: 1.77
I_zf: 0.35
I_xr: 22.46
I_yr: 36.24
I_zr: 17.36
I_xzr: -4.40
I_wf: 0.49
I_wr: 0.71
p: 1.400
a_n: 0.100
epsilon_deg: 24.0
r_f: 0.296
r_r: 0.310
rho_f: 0.246
rho_r: 0.230
b_r: 0.555
h_r: 0.650
e_f: 0.010
l_z: 0.30
b_q: 1.1445
h_q: 0.820
# Table 4-3 prints m_r = 153.4 with no "+65" and no statement that a rider is included, unlike
# the four other tables: that the rider is in m_r and the rear inertias is an assumption.
rider_in_rear: assumed
# No rider block, so no empty variant: removing the Table 5-6 rider by the parallel-axis theorem
# leaves a non-positive-definite rear tensor, and on an assumed rider with a scaled inertia the
# empty machine would mislead more than it informs (issue 15 item 4).
