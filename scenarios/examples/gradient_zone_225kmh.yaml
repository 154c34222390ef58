# yaml-language-server: $schema=../../schemas/scenario.schema.json
# A contact-wire gradient zone under a bridge, as source 003 (shared/seeds/003_3637278f5abeeea4.txt,
# section 4.3, Table 4.3 and eq. (4.3)) describes one: the contact wire comes down from 4.700 m to
# 4.315 m over eight gradient spans (-0.5, -1 x 6, -0.5 permille), passes the bridge span level,
# and climbs back symmetrically ("GZ is symmetrical at the bridge span", Figure 4.3). The system
# height is reduced with the contact wire (system_height_change_ratio: 1, eq. (4.3)): each
# dropper of a gradient span is shorter than in a regular span by the contact wire's height
# reduction at its position (docs/realistic_lines.md "Gradient zones"). At 225 km/h the
# gradients (1 permille) and the gradient changes (0.5 permille) are at the limits source 003
# states for that speed (ocl_sim/standards/contact_wire_gradients.yaml), so no advisory.
#
# ASSUMPTIONS (values source 003 does not give, or that this tool's layout cannot take):
# - wires, droppers, steady arm and messenger supports of the Annex A AC simple line (Table A.1)
#   and its 55 m dropper table (Table A.2 positions and pre-sag), not the GWML's own data;
# - the bridge span is 55 m like the others (Table 4.3: 63 m), since a generated tension length
#   takes one dropper table for every span;
# - system height 1.35 m outside the zone, so that the mid-span dropper under the bridge keeps
#   the 500 mm minimum dropper length of section 4.3 (`ocl static`: 0.519 m there, 0.900 m in a
#   regular span; with the Annex A 1.20 m it would be about 0.37 m);
# - one tension length of 21 spans (2 regular, 8 down, bridge, 8 up, 2 regular), 1155 m.
name: gradient_zone_225kmh
description: One tension length of 55 m spans with the gradient zone of source 003 Table 4.3 on both sides of a bridge span, 225 km/h.
catenary:
  include: ocl:catenaries/annexA_ac_simple   # Table A.1 wires and components
  name: Gradient zone (example)
  description: Annex A AC simple wires and components, 55 m spans, a gradient zone under a bridge.
  uniform: null
  dropper:
    # ASSUMPTION: one stiffness for all droppers, 200 kN/m, the lower end of Table A.2's 197-269 kN/m.
    stiffness_tension_N_m: 200000
  dropper_tables:
    span55:
      source: Table A.2 (positions and pre-sag of the AC simple 55 m span)
      positions_m: [4.50, 10.25, 16.0, 21.75, 27.50, 33.25, 39.00, 44.75, 50.50]
      presag_mm:   [0, 24, 41, 52, 55, 52, 41, 24, 0]
  tension_lengths:
    - name: TL1
      layout:
        spans: {length_m: 55.0, count: 21}
        start_x_m: 0.0
        contact_wire_height_m: 4.700     # regular contact-wire height, source 003 section 4.3 [m]
        encumbrance_m: 1.35              # ASSUMPTION, see above
        cw_stagger_m: 0.20               # +-0.20 m alternating (Table A.1)
        droppers: span55
        gradient_zones:
          - label: GZ down to the bridge (Table 4.3, spans 1TF to 2TF)
            first_span: 3
            span_gradients_permille: [-0.5, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -0.5]
          - label: GZ up from the bridge (Table 4.3 mirrored)
            first_span: 12
            span_gradients_permille: [0.5, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.5]
pantographs:
  AC: {include: ocl:pantographs/annexA_ac}   # Table A.5 "AC"
operation:
  speed_kmh: 225
  train:
    # 110 N: below f_c,max(225 km/h) = 0.00097*225^2 + 70 = 119.1 N (ocl_sim/standards/en50367.yaml)
    - {pantograph: AC, distance_m: 0, force: {kind: mean, mean_contact_force_N: 110}}
solver: {include: ocl:solver/default}
analysis:
  # The whole zone: supports 3 (start of the first gradient span) to 20 (end of the last).
  section: {kind: supports, start: {tension_length: TL1, support: 3}, end: {tension_length: TL1, support: 20}}
  filter: {kind: butterworth, order: 6, cutoff_Hz: 20, zero_phase: true}
