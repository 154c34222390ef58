# yaml-language-server: $schema=../../../schemas/catenary.schema.json
# Scenario S2 of source 003 (shared/seeds/003_3637278f5abeeea4.txt, section 4): two straight
# sections of the GWML-like line joined by an overlap - sections SC1 and SC2 of the 8-km line
# (23 spans of 55 m each, a 3-span overlap: 2365 m of line). The assumptions are those of
# README.md in this folder (docs/realistic_lines.md, "The GWML study").
name: GWML-like line, two sections (S2)
description: Annex A AC simple wires and components with the GWML's 16.5 kN contact wire, two sections of 23 spans of 55 m and an overlap.
include: ocl:catenaries/annexA_ac_simple   # Table A.1 wires and components
uniform: null
wires:
  contact: {tension_N: 16500}            # source 003 Table 4.2
dropper:
  stiffness_tension_N_m: 200000            # ASSUMPTION (Table A.2: 197-269 kN/m)
steady_arm:
  uplift_clearance_mm: 200                 # ASSUMPTION: as the examples (acceptance: 2 x uplift)
dropper_tables:
  span55:
    source: Table A.2 (positions and pre-sag of the AC simple 55 m span)
    positions_m: [4.50, 10.25, 16.0, 21.75, 27.50, 33.25, 39.00, 44.75, 50.50]
    presag_mm:   [0, 24, 41, 52, 55, 52, 41, 24, 0]
tension_lengths:
  - name: SC1
    layout:
      spans: {length_m: 55.0, count: 23}
      start_x_m: 0.0
      contact_wire_height_m: 4.700
      encumbrance_m: 1.35
      cw_stagger_m: 0.23
      droppers: span55
      lift_end_m: [0.5]
  - name: SC2
    layout:
      spans: {length_m: 55.0, count: 23}
      start_x_m: 1100.0
      contact_wire_height_m: 4.700
      encumbrance_m: 1.35
      cw_stagger_m: 0.23
      droppers: span55
      lift_start_m: [0.5]        # ASSUMPTION: anchor end 0.5 m above running height
