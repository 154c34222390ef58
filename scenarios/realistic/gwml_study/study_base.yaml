# yaml-language-server: $schema=../../../schemas/scenario.schema.json
# The base of the GWML study's sweeps (study.yaml, sensitivity.yaml): scenario S2 of source 003
# (shared/seeds/003_3637278f5abeeea4.txt) at 100 % speed - two straight sections with an
# overlap, two HSX pantographs 100 m apart; it runs alone in about a minute. study.yaml swaps
# the line (S2, S4, S5, S6) and the speed (100 %, 110 %); sensitivity.yaml one assumption at a
# time. The assumptions are listed in docs/realistic_lines.md, "The GWML study".
name: gwml_s2_225
description: S2-two-straight-sections
catenary: {include: catenary_s2.yaml}
track: {include: track_straight.yaml}
pantographs:
  HSX: {include: ocl:pantographs/gwml_hsx}   # source 003 Figure 3.1
operation:
  speed_kmh: 225                             # Table 5.2, 100 %
  start_chainage_m: 218.25                   # Table 5.2: the trailing one at 118.25 m
  train:
    # Table 5.2's f_up is eq. (3.1), the EN 50367 f_c,max for v >= 200 km/h: 70 + 0.00097 v^2
    # (119.1063 N at 225 km/h, 129.4186 N at 247.5 km/h). The HSX has no roof spring (Figure
    # 3.1: stage 1 spring 0), so the uplift that gives this mean is the mean itself.
    - pantograph: HSX
      distance_m: 0
      force: {kind: aerodynamic, static_force_N: 70, coefficient_N_h2_km2: 0.00097}
    - pantograph: HSX
      distance_m: 100
      force: {kind: aerodynamic, static_force_N: 70, coefficient_N_h2_km2: 0.00097}
solver: {include: ocl:solver/default}
analysis:
  # ASSUMPTION: the source's "all sections" is not bounded; here from the seventh support of
  # section 1 (330 m; the trailing pantograph runs 212 m before it) to support 20 of the last
  # section (S2: 2145 m, the last that leaves the leading pantograph the 55 m the solver needs
  # after the section; S4-S6: support 21, 7700 m, the end of the gradient zone).
  section: {kind: supports, start: {tension_length: SC1, support: 7}, end: {tension_length: SC2, support: 20}}
  filter: {kind: butterworth, order: 6, cutoff_Hz: 20, zero_phase: true}
  dropper_histories: false                   # the clause-9 results do not depend on them
validation:
  dynamic: {kind: acceptance, system: AC}
