# Tailing Choinori 50 scooter, thesis Table 5-3 (rider of 65 kg merged into the rear frame).
name: Tailing Choinori 50
m_f: 6.5
m_r: 99.785
I_xf: 0.3862
I_yf: 0.5026
I_zf: 0.0768
I_xr: 22.3116
I_yr: 24.5667
I_zr: 5.8684
I_xzr: 2.4829
I_wf: 0.1782
I_wr: 0.1782
p: 1.055
a_n: 0.086
epsilon_deg: 27.5
r_f: 0.199
r_r: 0.199
rho_f: 0.163
rho_r: 0.163
b_r: 0.3849
h_r: 0.7031
e_f: 0.0
l_z: 0.3812
b_q: 0.818
h_q: 0.642
# The published front inertias violate the triangle inequality: I_xf + I_zf = 0.4630 <
# I_yf = 0.5026 kg m^2 (no rigid body has these moments). Kept as published, flagged here.
accept_triangle_violation: true
# Rider body (thesis Table 5-6), already merged into m_r and the rear inertias above.
m_b: 65.0
I_xb: 12.1787
I_yb: 12.4443
I_zb: 3.4681
b_b: 0.4493
h_b: 1.0038
l_b: 0.0
