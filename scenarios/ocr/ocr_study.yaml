# yaml-language-server: $schema=../../schemas/scenario.schema.json
# The rigid overhead conductor rail of the study shared/seeds/004_9c547ff346c76387.txt (section 2,
# Table 1): an initial section of 120.65 m and a test section of 390.5 m joined by an expansion
# joint, 507.61 m in all (so the two rails overlap by 120.65 + 390.5 - 507.61 = 3.54 m), spans of
# 8, 10 or 12 m; the base case of scenarios/sweeps/ocr_144.yaml (P1, 100 km/h, 90 N, 10 m spans).
# ASSUMPTIONS (values the text does not give; each one's measured effect is in docs/ocr.md):
# * flanges d_f = 1.0 m after each support (004 Figure 3 gives d_f, its values are not in our text);
# * the joint: each rail end inside the overlap is bent up 10 mm over its last 1.0 m (parabola);
# * supports 0.5 m inside each rail end, then every span from the end in the joint (the test
#   section from its start, the initial section from its end); the source's numbers of supports
#   (17/14/12 initial, 51/42/36 test) do not fit its section lengths at these spans exactly,
#   docs/ocr.md says how ours compare;
# * the preload is set at standstill and the train accelerates to the test speed over the first
#   80 m (operation.speed_profile), inside the initial section, as the source describes.
name: ocr_P1_100_90_10
description: Rigid overhead conductor rail of source 004 (10 m spans), pantograph P1 at 100 km/h, 90 N preload.
rigid_rail:
  name: OCR PAC 110 (004)
  description: Aluminium profile PAC 110 with a 150 mm2 contact wire, as one beam (004 Table 1).
  profile:                       # 004 Table 1, equivalent properties of the aluminium-copper beam
    cross_section_mm2: 2365      # 2365e-6 m2
    second_moment_of_area_mm4: 4246780   # 4.24678e-6 m4
    density_kg_m3: 3012.7
    youngs_modulus_kN_mm2: 69    # 6.9e10 N/m2
  support: {stiffness_N_m: 400000}         # 004 Table 1
  flanges: {mass_kg: 2.98, rotary_inertia_kg_m2: 2.35e-3, distance_m: 1.0}   # mass, inertia: Table 1; d_f assumed
  contact_height_m: 0.0
  span_length_m: 10
  end_support_distance_m: 0.5    # assumed
  joint: {ramp_length_m: 1.0, ramp_rise_mm: 10}   # assumed
  sections:
    - {name: initial, start_m: 0.0, end_m: 120.65}
    - {name: test, start_m: 117.11, end_m: 507.61}
pantographs:
  P1: {include: ocl:pantographs/ocr_p1}
  P2: {include: ocl:pantographs/ocr_p2}
  P3: {include: ocl:pantographs/ocr_p3}
operation:
  speed_kmh: 100
  speed_profile: {kind: ramp, distance_m: 80}   # preload at standstill, accelerated in the initial section
  start_chainage_m: 5.0
  train:
    - pantograph: P1
      force: {kind: aerodynamic, static_force_N: 90, coefficient_N_h2_km2: 0.000845,   # 004 section 4
              mean_force_correction: false}   # the force is applied, the mean is a result
solver:
  element_length_m: 0.2          # 004 section 2 (Timoshenko elements of 0.2 m; ours Euler-Bernoulli)
  time_step_s: 0.0025            # 004 section 4 (400 Hz); its convergence: docs/ocr.md 4
  integrator: hht
  hht_alpha: -0.005              # 004: "transient integration parameter 0.005" (Newmark gamma = 0.505)
  contact_stiffness_N_m: 50000   # 004 section 4; no contact damping
  damping: {alpha_per_s: 0.0, beta_s: 0.0}   # no structural damping in 004 (numerical only)
analysis:
  # 004 section 5: "a stretch of 275 m of the section located 60 m after the expansion joint"
  # (the joint ends at 120.65 m)
  section: {kind: chainage, start_m: 180.65, end_m: 455.65}
  filter: {kind: butterworth, order: 6, cutoff_Hz: 20, zero_phase: true}
validation:
  dynamic: {kind: acceptance, system: DC}
