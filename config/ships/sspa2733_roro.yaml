# SSPA 2733 ro-ro ship, full scale, after Koskinen (2012) Table 1 and Garme (1997).
#
# Table 1 gives displacement 11276 t, draught 5.495 m, trim 0, VCG 12.22 m, LCG 63.82 m, GM 1.54 m, radii of
# gyration 8.07 / 37 / 37 m, twin rudders 3.35 m span x 2.025 m chord and twin propellers of 2 m.
# Neither the breadth nor the lines are in the thesis. The hull is the `parametric` form of
# ship_sim_ros.physics.geometry.hull.parametric_hull (superellipse sections, wide shallow transom, parallel midbody of
# 0.2 L), whose breadth, midship section exponent and midbody position were fitted by
# ship_sim_ros.physics.vessel.hydrostatics.fit_parametric_hull so that, at T = 5.495 m and even keel,
#   displacement 11276.0 t, LCB 63.82 m (= LCG, so trim 0) and GM 1.540 m with KG 12.22 m
# (all to better than 0.01 %; test/test_hydrostatics_ships.py checks them to 1 %). The fitted breadth,
# 25.09 m, gives L/B 5.38 and B/T 4.57, ro-ro-like values. The midship coefficient is lower (about 0.89) than
# a real ro-ro's: the family trades midship fullness for the waterplane fullness that this GM requires.
# The depth, 15 m to the weather deck, is assumed.
name: sspa2733_roro
water_density_kg_m3: 1025.0
principal_particulars:
  length_m: 135.0
  breadth_m: 25.085763863741946
  draught_m: 5.495
  depth_m: 15.0
mass:
  displacement_t: 11276.0
  lcg_m: 63.82
  kg_m: 12.22
  radii_of_gyration_m: {roll: 8.07, pitch: 37.0, yaw: 37.0}
hull:
  generator: parametric
  sections: 41
  run_end: 0.35220733204093124
  entrance_start: 0.5522073320409313
  entrance_exponent: 1.5
  run_exponent: 2.0
  transom_fraction: 0.8
  transom_immersion: 0.1
  midship_exponent: 2.916939486246546
  end_exponent: 1.5
appendages:
  # Twin rudders and propellers (Table 1). Positions estimated from the model photograph in Garme (1997):
  # rudders just aft of the AP behind the propellers, 4.5 m either side of the centreplane.
  rudders:
    - {span_m: 3.35, chord_m: 2.025, x_m: -0.5, y_m: 4.5, z_m: 2.9}
    - {span_m: 3.35, chord_m: 2.025, x_m: -0.5, y_m: -4.5, z_m: 2.9}
  propellers:
    - {diameter_m: 2.0, x_m: 3.0, y_m: 4.5, z_m: 2.2}
    - {diameter_m: 2.0, x_m: 3.0, y_m: -4.5, z_m: 2.2}
  bilge_keels:
    - {length_m: 40.0, breadth_m: 0.4, x_start_m: 45.0}
roll_damping:
  # Viscous roll damping by Ikeda's method (Koskinen 2012, section 5.1), equivalent-linear and
  # amplitude-dependent, evaluated at the roll natural frequency and the run's speed.
  mode: ikeda_equivalent
manoeuvring:
  # No captive-test data exist for this ship, as for the thesis (which took Lee et al. 2003 regressions).
  # Hull: Kijima et al. (1990) regression from L, B, d and Cb = 11001 m^3 / (135 x 25.09 x 5.495) = 0.591.
  # Resistance: ITTC-1957 friction at Re = 7.64 x 135 / 1.19e-6 = 8.7e8, C_F = 0.00156, with (1 + k) = 1.2,
  # C_W = 0.0006 and C_A = 0.0004: C_T = 0.0029; wetted area by Mumford, S = 1.7 L d + V/d = 3263 m^2;
  # R'_0 = C_T S / (L d) = 0.0128. An estimate: the tank resistance of SSPA 2733 is not published in the thesis.
  # Propeller: Wageningen B4-70 at P/D 1.0 fitted through K_T = 0.45, 0.32, 0.21, 0.13 at J = 0, 0.5, 0.8, 1.0;
  # twin-screw wake and thrust deduction by Taylor's formulas, w = 0.55 Cb - 0.20 and t = 0.50 Cb - 0.12.
  # Rudder interaction: typical MMG values for twin-screw twin-rudder ships (assumed, of the order of those
  # of Yasukawa & Yoshimura 2015 and Kijima et al. 1990); f_alpha by Fujii for the aspect ratio 3.35/2.025.
  # Revolutions: the self-propulsion point of the run's speed.
  source: "Kijima et al. (1990) hull regression; assumed propeller and rudder interaction data"
  hull:
    kijima: {resistance_R0: 0.0128}
  propeller:
    k0: 0.45
    k1: -0.21
    k2: -0.11
    thrust_deduction: 0.175
    wake_fraction: 0.125
    wake_model: mmg
    C2_plus: 1.35          # one value either side: twin screws see mirror-image inflow (single-screw
    C2_minus: 1.35         # KVLCC2: 1.6 and 1.1)
  rudder:
    epsilon: 1.0
    kappa: 0.5
    gamma_plus: 0.5
    gamma_minus: 0.5
    l_R: -0.9
    t_R: 0.3
    a_H: 0.25
    x_H: -0.45
    max_angle_deg: 35.0
    max_rate_deg_s: 2.32   # SOLAS II-1/29: 35 deg to 30 deg the other side in 28 s
reference:
  source: "Koskinen (2012) Table 1"
  displacement_t: 11276.0
  draught_m: 5.495
  lcb_m: 63.82
  gm_m: 1.54
  kg_m: 12.22
