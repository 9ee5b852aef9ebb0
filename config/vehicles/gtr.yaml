# Yamaha GTR FI 125 scooter, thesis Table 5-2 (rider of 65 kg merged into the rear frame).
name: Yamaha GTR FI 125
m_f: 11.0
m_r: 160.285
I_xf: 1.452
I_yf: 1.6006
I_zf: 0.1754
I_xr: 37.5468
I_yr: 50.1053
I_zr: 18.2503
I_xzr: -1.1776
I_wf: 0.2354
I_wr: 0.2825
p: 1.26
a_n: 0.131
epsilon_deg: 29.0
r_f: 0.217
r_r: 0.217
rho_f: 0.172
rho_r: 0.172
b_r: 0.4008
h_r: 0.6147
e_f: -0.0066
l_z: 0.4325
b_q: 0.896
h_q: 0.860
# Rider body (thesis Table 5-6), already merged into m_r and the rear inertias above.
m_b: 65.0
I_xb: 12.1787
I_yb: 12.4443
I_zb: 3.4681
b_b: 0.4493
h_b: 1.0038
l_b: 0.0
