# Published values of LIN Yu-Chu (NTU 2009) that results/tables/validation.csv compares with
# (docs/MODEL.md §12). They are never inputs of any computation.
# `where` selects one row of a study table (results/tables/<table>.csv) by column values;
# `column` is the column compared. Speeds in the thesis tables are km/h (docs/MODEL.md §11.1).

scalars:
  - {source: "Section 4-2", quantity: phi10, case: "phi10 Motorcycle 1", table: comparison, where: {variant: motorcycle1}, column: phi10_deg, thesis: 26, unit: deg}
  - {source: "Section 4-2", quantity: phi10, case: "phi10 Grand King", table: comparison, where: {vehicle: grand_king, rider: "True"}, column: phi10_deg, thesis: 24.4, unit: deg}
  - {source: "Section 5-1", quantity: phi10, case: "phi10 GTR", table: comparison, where: {vehicle: gtr, rider: "True"}, column: phi10_deg, thesis: 19.4, unit: deg}
  - {source: "Table 5-4", quantity: phi10, case: "phi10 EV", table: powertrain, where: {key: ev}, column: phi10_deg, thesis: 20.3, unit: deg}
  - {source: "Table 5-5", quantity: phi10, case: "phi10 hybrid A", table: powertrain, where: {key: hybrid_a}, column: phi10_deg, thesis: 19, unit: deg}
  - {source: "Table 5-5", quantity: phi10, case: "phi10 hybrid B", table: powertrain, where: {key: hybrid_b}, column: phi10_deg, thesis: 18, unit: deg}
  - {source: "Table 4-7", quantity: phi10, case: "phi10 Grand King p x1.2", table: perturbation, where: {parameter: p, factor: "1.2"}, column: phi10_deg, thesis: 21, unit: deg}
  - {source: "Table 4-7", quantity: phi10, case: "phi10 Grand King p x0.8", table: perturbation, where: {parameter: p, factor: "0.8"}, column: phi10_deg, thesis: 29.2, unit: deg}
  - {source: "Table 4-8", quantity: phi10, case: "phi10 Grand King epsilon x1.2", table: perturbation, where: {parameter: epsilon, factor: "1.2"}, column: phi10_deg, thesis: 24, unit: deg}
  - {source: "Table 4-8", quantity: phi10, case: "phi10 Grand King epsilon x0.8", table: perturbation, where: {parameter: epsilon, factor: "0.8"}, column: phi10_deg, thesis: 24.8, unit: deg}
  - {source: "Table 4-9", quantity: phi10, case: "phi10 Grand King a_n x1.5", table: perturbation, where: {parameter: a_n, factor: "1.5"}, column: phi10_deg, thesis: 24.4, unit: deg}
  - {source: "Table 4-9", quantity: phi10, case: "phi10 Grand King a_n x0.5", table: perturbation, where: {parameter: a_n, factor: "0.5"}, column: phi10_deg, thesis: 24.4, unit: deg}
  - {source: "Table 4-10", quantity: phi10, case: "phi10 Grand King r_f x1.2", table: perturbation, where: {parameter: r_f, factor: "1.2"}, column: phi10_deg, thesis: 24.6, unit: deg}
  - {source: "Table 4-10", quantity: phi10, case: "phi10 Grand King r_f x0.8", table: perturbation, where: {parameter: r_f, factor: "0.8"}, column: phi10_deg, thesis: 24.2, unit: deg}
  - {source: "Table 4-11", quantity: phi10, case: "phi10 Grand King r_r x1.2", table: perturbation, where: {parameter: r_r, factor: "1.2"}, column: phi10_deg, thesis: 24.2, unit: deg}
  - {source: "Table 4-11", quantity: phi10, case: "phi10 Grand King r_r x0.8", table: perturbation, where: {parameter: r_r, factor: "0.8"}, column: phi10_deg, thesis: 24.6, unit: deg}
  - {source: "Table 4-12", quantity: phi10, case: "phi10 Grand King m_f x1.2", table: perturbation, where: {parameter: m_f, factor: "1.2"}, column: phi10_deg, thesis: 24.8, unit: deg}
  - {source: "Table 4-12", quantity: phi10, case: "phi10 Grand King m_f x0.8", table: perturbation, where: {parameter: m_f, factor: "0.8"}, column: phi10_deg, thesis: 24, unit: deg}
  - {source: "Table 4-13", quantity: phi10, case: "phi10 Grand King m_r x1.2", table: perturbation, where: {parameter: m_r, factor: "1.2"}, column: phi10_deg, thesis: 24.2, unit: deg}
  - {source: "Table 4-13", quantity: phi10, case: "phi10 Grand King m_r x0.8", table: perturbation, where: {parameter: m_r, factor: "0.8"}, column: phi10_deg, thesis: 24.6, unit: deg}
  - {source: "Table 4-14", quantity: phi10, case: "phi10 Grand King C_lambda_f x1.2", table: perturbation, where: {parameter: C_lambda_f, factor: "1.2"}, column: phi10_deg, thesis: 24.4, unit: deg}
  - {source: "Table 4-14", quantity: phi10, case: "phi10 Grand King C_lambda_f x0.8", table: perturbation, where: {parameter: C_lambda_f, factor: "0.8"}, column: phi10_deg, thesis: 24.4, unit: deg}
  - {source: "Table 4-15", quantity: phi10, case: "phi10 Grand King C_lambda_r x1.2", table: perturbation, where: {parameter: C_lambda_r, factor: "1.2"}, column: phi10_deg, thesis: 27.2, unit: deg}
  - {source: "Table 4-15", quantity: phi10, case: "phi10 Grand King C_lambda_r x0.8", table: perturbation, where: {parameter: C_lambda_r, factor: "0.8"}, column: phi10_deg, thesis: 21.2, unit: deg}
  - {source: "Table 5-7", quantity: phi10, case: "phi10 rider forward 30 deg", table: posture, where: {key: forward_30}, column: phi10_deg, thesis: 26.2, unit: deg}
  - {source: "Table 5-7", quantity: phi10, case: "phi10 rider back 30 deg", table: posture, where: {key: back_30}, column: phi10_deg, thesis: 22.6, unit: deg}
  - {source: "Table 5-8", quantity: phi10, case: "phi10 rider lean in 15 deg", table: posture, where: {key: lean_in_15}, column: phi10_deg, thesis: 18.7, unit: deg}
  - {source: "Table 5-8", quantity: phi10, case: "phi10 rider lean out 15 deg", table: posture, where: {key: lean_out_15}, column: phi10_deg, thesis: 21.3, unit: deg}
  - {source: "Fig 5-15", quantity: speed, case: "Grand King V at R=30 m, roll=15 deg, rider upright", table: posture, where: {key: upright}, column: check_V_kmh, thesis: 31.69, unit: km/h}
  - {source: "Fig 5-15", quantity: speed, case: "Grand King V at R=30 m, roll=15 deg, rider lean in 15 deg", table: posture, where: {key: lean_in_15}, column: check_V_kmh, thesis: 34.55, unit: km/h}
  - {source: "Fig 5-15", quantity: speed, case: "Grand King V at R=30 m, roll=15 deg, rider lean out 15 deg", table: posture, where: {key: lean_out_15}, column: check_V_kmh, thesis: 30.47, unit: km/h}

# Effect directions (thesis arrows): torque, tau0 line, steering ratio, xi-infinity line.
# Table 5-5 ranks GTR / hybrid A / hybrid B (large / medium / small); read here relative to GTR.
effects:
  - {source: "Table 4-7", name: "p x1.2", table: perturbation, where: {parameter: p, factor: "1.2"}, torque: up, tau0_line: down, ratio: up, xi_inf_line: down}
  - {source: "Table 4-7", name: "p x0.8", table: perturbation, where: {parameter: p, factor: "0.8"}, torque: down, tau0_line: up, ratio: down, xi_inf_line: up}
  - {source: "Table 4-8", name: "epsilon x1.2", table: perturbation, where: {parameter: epsilon, factor: "1.2"}, torque: up, tau0_line: down, ratio: up, xi_inf_line: down}
  - {source: "Table 4-8", name: "epsilon x0.8", table: perturbation, where: {parameter: epsilon, factor: "0.8"}, torque: down, tau0_line: up, ratio: down, xi_inf_line: up}
  - {source: "Table 4-9", name: "a_n x1.5", table: perturbation, where: {parameter: a_n, factor: "1.5"}, torque: down, tau0_line: up, ratio: down, xi_inf_line: up}
  - {source: "Table 4-9", name: "a_n x0.5", table: perturbation, where: {parameter: a_n, factor: "0.5"}, torque: up, tau0_line: down, ratio: up, xi_inf_line: down}
  - {source: "Table 4-10", name: "r_f x1.2", table: perturbation, where: {parameter: r_f, factor: "1.2"}, torque: down, tau0_line: up, ratio: down, xi_inf_line: up}
  - {source: "Table 4-10", name: "r_f x0.8", table: perturbation, where: {parameter: r_f, factor: "0.8"}, torque: up, tau0_line: down, ratio: up, xi_inf_line: down}
  - {source: "Table 4-11", name: "r_r x1.2", table: perturbation, where: {parameter: r_r, factor: "1.2"}, torque: up, tau0_line: down, ratio: up, xi_inf_line: down}
  - {source: "Table 4-11", name: "r_r x0.8", table: perturbation, where: {parameter: r_r, factor: "0.8"}, torque: down, tau0_line: up, ratio: down, xi_inf_line: up}
  - {source: "Table 4-12", name: "m_f x1.2", table: perturbation, where: {parameter: m_f, factor: "1.2"}, torque: up, tau0_line: down, ratio: down, xi_inf_line: up}
  - {source: "Table 4-12", name: "m_f x0.8", table: perturbation, where: {parameter: m_f, factor: "0.8"}, torque: down, tau0_line: up, ratio: up, xi_inf_line: down}
  - {source: "Table 4-13", name: "m_r x1.2", table: perturbation, where: {parameter: m_r, factor: "1.2"}, torque: down, tau0_line: up, ratio: up, xi_inf_line: down}
  - {source: "Table 4-13", name: "m_r x0.8", table: perturbation, where: {parameter: m_r, factor: "0.8"}, torque: up, tau0_line: down, ratio: down, xi_inf_line: up}
  - {source: "Table 4-14", name: "C_lambda_f x1.2", table: perturbation, where: {parameter: C_lambda_f, factor: "1.2"}, torque: up, tau0_line: down, ratio: up, xi_inf_line: down}
  - {source: "Table 4-14", name: "C_lambda_f x0.8", table: perturbation, where: {parameter: C_lambda_f, factor: "0.8"}, torque: down, tau0_line: up, ratio: down, xi_inf_line: up}
  - {source: "Table 4-15", name: "C_lambda_r x1.2", table: perturbation, where: {parameter: C_lambda_r, factor: "1.2"}, torque: down, tau0_line: up, ratio: down, xi_inf_line: up}
  - {source: "Table 4-15", name: "C_lambda_r x0.8", table: perturbation, where: {parameter: C_lambda_r, factor: "0.8"}, torque: up, tau0_line: down, ratio: up, xi_inf_line: down}
  - {source: "Table 5-4", name: "EV", table: powertrain, where: {key: ev}, torque: down, tau0_line: up, ratio: down, xi_inf_line: up}
  - {source: "Table 5-5", name: "hybrid A", table: powertrain, where: {key: hybrid_a}, torque: down, tau0_line: up, ratio: up, xi_inf_line: down}
  - {source: "Table 5-5", name: "hybrid B", table: powertrain, where: {key: hybrid_b}, torque: down, tau0_line: up, ratio: up, xi_inf_line: down}
  - {source: "Table 5-7", name: "rider forward 30 deg", table: posture, where: {key: forward_30}, torque: down, tau0_line: up, ratio: down, xi_inf_line: up}
  - {source: "Table 5-7", name: "rider back 30 deg", table: posture, where: {key: back_30}, torque: up, tau0_line: down, ratio: up, xi_inf_line: down}
  - {source: "Table 5-8", name: "rider lean in 15 deg", table: posture, where: {key: lean_in_15}, torque: up, tau0_line: down, ratio: up, xi_inf_line: down}
  - {source: "Table 5-8", name: "rider lean out 15 deg", table: posture, where: {key: lean_out_15}, torque: down, tau0_line: up, ratio: up, xi_inf_line: down}

# Region tables: [min, max] of R (m), V (km/h), roll (deg) for each region / line, and the
# signs of steer, torque and the class of the steering ratio ("mixed": the table gives a range
# of both signs, e.g. Table 5-9's tau0 ratio "-inf ~ inf").
# `variant`: base:<vehicle> = that vehicle with rider on a flat road; camber:bank = the banked run.
regions:
  - source: "Table 4-4"
    name: Motorcycle 1
    variant: "base:motorcycle1"
    rows:
      I: {R: [5, 300], V: [5, 60], roll: [0.1, 24], signs: ["> 0", "< 0", "> 1"]}
      tau0: {R: [10, 300], V: [27, 60], roll: [2, 24], signs: ["> 0", "= 0", "> 1"]}
      II: {R: [10, 300], V: [27, 85], roll: [2, 25], signs: ["> 0", "> 0", "> 1"]}
      delta0: {R: [80, 300], V: [72, 85], roll: [8, 25], signs: ["= 0", "> 0", "inf"]}
      III: {R: [80, 300], V: [72, 120], roll: [8, 25], signs: ["< 0", "> 0", "< 0"]}
  - source: "Table 4-6"
    name: Grand King
    variant: "base:grand_king"
    rows:
      I: {R: [5, 300], V: [5, 25], roll: [0.1, 20], signs: ["> 0", "< 0", "> 1"]}
      tau0: {R: [5, 300], V: [17, 25], roll: [1, 20], signs: ["> 0", "= 0", "> 1"]}
      II: {R: [5, 300], V: [17, 68], roll: [1, 24.4], signs: ["> 0", "> 0", "> 1"]}
      delta0: {R: [60, 300], V: [58, 68], roll: [8, 24.4], signs: ["= 0", "> 0", "inf"]}
      III: {R: [60, 300], V: [58, 120], roll: [8, 24.4], signs: ["< 0", "> 0", "< 0"]}
  - source: "Table 5-9"
    name: Grand King, road bank 10 deg
    variant: "camber:bank"
    rows:
      I: {R: [5, 300], V: [13, 110], roll: [1.5, 16], signs: ["> 0", "< 0", "> 1"]}
      tau0: {R: [20, 300], V: [40, 87], roll: [16, 24], signs: ["> 0", "= 0", "mixed"]}
      II: {R: [20, 125], V: [40, 87], roll: [16, 24], signs: ["> 0", "> 0", "> 1"]}
      delta0: {R: [68, 300], V: [75, 110], roll: [8, 24], signs: ["= 0", "mixed", "inf"]}
      III: {R: [68, 250], V: [75, 120], roll: [16, 24], signs: ["< 0", "> 0", "< 0"]}
      "I''": {R: [125, 300], V: [87, 120], roll: [8, 16], signs: ["< 0", "< 0", "< 0"]}
      xi1: {R: [5, 300], V: [13, 87], roll: [1.5, 2.5], signs: ["> 0", "< 0", "= 1"]}
      "I'": {R: [5, 300], V: [5, 87], roll: [-10, 2.5], signs: ["> 0", "< 0", "0..1"]}
