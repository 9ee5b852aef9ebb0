# Kymco Grand King 125, thesis Table 4-5 (rider of 65 kg merged into the rear frame).
name: Kymco Grand King 125
m_f: 18.4
m_r: 155.885
I_xf: 1.5043
I_yf: 1.947
I_zf: 0.3675
I_xr: 26.0001
I_yr: 31.9944
I_zr: 12.1463
I_xzr: 1.692
I_wf: 0.7152
I_wr: 0.8372
p: 1.314
a_n: 0.075
epsilon_deg: 26.935
r_f: 0.299
r_r: 0.305
rho_f: 0.264
rho_r: 0.260
b_r: 0.4764
h_r: 0.712
e_f: 0.0644
l_z: 0.3672
b_q: 0.988
h_q: 0.807
# The published front inertias violate the triangle inequality: I_xf + I_zf = 1.8718 <
# I_yf = 1.947 kg m^2 (no rigid body has these moments). Kept as published, flagged here.
accept_triangle_violation: true
# Rider body (thesis Table 5-6), already merged into m_r and the rear inertias above.
m_b: 65.0
I_xb: 12.1787
I_yb: 12.4443
I_zb: 3.4681
b_b: 0.4493
h_b: 1.0038
l_b: 0.0
