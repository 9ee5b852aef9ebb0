# Whipple benchmark bicycle of Meijaard, Papadopoulos, Ruina & Schwab (2007), Table 1,
# lumped into the thesis model's two assemblies (rear frame + rear wheel, fork + front
# wheel) by solver/studies/whipple.py; knife-edge wheels (rho = r), no tyre moments, no rolling
# resistance. Used by the tests with rigid (no-slip) tyres; not a study vehicle.
name: Whipple benchmark bicycle (Meijaard et al. 2007)
m_f: 7.0
m_r: 87.0
I_xf: 0.43353797553110074
I_yf: 0.5746857142857142
I_zf: 0.1481477387546135
I_xzf: -0.0053325037579355
I_xr: 9.963748275862068
I_yr: 11.999310344827586
I_zr: 3.0361620689655173
I_xzr: -2.7517241379310344
I_wf: 0.28
I_wr: 0.12
p: 1.02
a_n: 0.07608452130361229
epsilon_deg: 18.0
r_f: 0.35
r_r: 0.3
rho_f: 0.35
rho_r: 0.3
b_r: 0.29310344827586204
h_r: 0.886206896551724
e_f: 0.02865952162808382
l_z: 0.1670313766973175
b_q: 0.8725562126369657
h_q: 0.7
t0_f: 0.0
t0_r: 0.0
M1_f: 0.0
M1_r: 0.0
mu_f: 0.0
f_w_f: 0.0
f_w_r: 0.0
