# yaml-language-server: $schema=../../../schemas/catenary.schema.json
# Scenario S4 of source 003 (section 5.1): the seven sections of the 8-km line (section 4.1:
# six of 23 spans and one of 25, 55 m spans, 3-span overlaps, 7975 m) without gradients or
# defects; the track's curves are the scenario's `track` block (Table 4.1).
name: GWML-like 8 km line, seven sections (S4)
description: Annex A AC simple wires and components with the GWML's 16.5 kN contact wire, seven sections of 55 m spans and overlaps.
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
      lift_end_m: [0.5]
  - name: SC3
    layout:
      spans: {length_m: 55.0, count: 23}
      start_x_m: 2200.0
      contact_wire_height_m: 4.700
      encumbrance_m: 1.35
      cw_stagger_m: 0.23
      droppers: span55
      lift_start_m: [0.5]        # ASSUMPTION: anchor end 0.5 m above running height
      lift_end_m: [0.5]
  - name: SC4
    layout:
      spans: {length_m: 55.0, count: 23}
      start_x_m: 3300.0
      contact_wire_height_m: 4.700
      encumbrance_m: 1.35
      cw_stagger_m: 0.23
      droppers: span55
      lift_start_m: [0.5]        # ASSUMPTION: anchor end 0.5 m above running height
      lift_end_m: [0.5]
  - name: SC5
    layout:
      spans: {length_m: 55.0, count: 23}
      start_x_m: 4400.0
      contact_wire_height_m: 4.700
      encumbrance_m: 1.35
      cw_stagger_m: 0.23
      droppers: span55
      lift_start_m: [0.5]        # ASSUMPTION: anchor end 0.5 m above running height
      lift_end_m: [0.5]
  - name: SC6
    layout:
      spans: {length_m: 55.0, count: 23}
      start_x_m: 5500.0
      contact_wire_height_m: 4.700
      encumbrance_m: 1.35
      cw_stagger_m: 0.23
      droppers: span55
      lift_start_m: [0.5]        # ASSUMPTION: anchor end 0.5 m above running height
      lift_end_m: [0.5]
  - name: SC7
    layout:
      spans: {length_m: 55.0, count: 25}
      start_x_m: 6600.0
      contact_wire_height_m: 4.700
      encumbrance_m: 1.35
      cw_stagger_m: 0.23
      droppers: span55
      lift_start_m: [0.5]        # ASSUMPTION: anchor end 0.5 m above running height
