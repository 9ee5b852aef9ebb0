# Kymco Venox 250, thesis Table 5-1 (rider of 65 kg merged into the rear frame).
name: Kymco Venox 250
m_f: 26.8
m_r: 227.485
I_xf: 2.7899
I_yf: 3.2967
I_zf: 0.4267
I_xr: 33.1
I_yr: 50.3253
I_zr: 22.7243
I_xzr: 1.7799
I_wf: 0.7788
I_wr: 1.2767
p: 1.62
a_n: 0.149
epsilon_deg: 34.0
r_f: 0.312
r_r: 0.311
rho_f: 0.264
rho_r: 0.251
b_r: 0.5872
h_r: 0.6247
e_f: 0.0474
l_z: 0.4113
b_q: 1.215
h_q: 0.893
# The published front inertias violate the triangle inequality: I_xf + I_zf = 3.2166 <
# I_yf = 3.2967 kg m^2 (no rigid body has these moments). Kept as published, flagged here.
accept_triangle_violation: true
# Rider body (thesis Table 5-6), already merged into m_r and the rear inertias above.
m_b: 65.0
I_xb: 12.1787
I_yb: 12.4443
I_zb: 3.4681
b_b: 0.4493
h_b: 1.0038
l_b: 0.0
