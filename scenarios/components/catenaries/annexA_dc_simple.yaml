# yaml-language-server: $schema=../../../schemas/catenary.schema.json
# IEC 63453 / EN 50318:2018 Annex A.2.4 — reference overhead contact line "DC – Simple".
# Data: Table A.1 and Table A.4. Heights relative to the nominal contact-wire height (A.2.1).
name: DC simple (Annex A.2.4)
description: >-
  Simple catenary with twin contact wires under one messenger wire, 56 m spans; successive
  droppers alternate between the two contact wires; one steady arm per contact wire.
  Table A.4 "sag" is the pre-sag (negative: above the support height).
wires:
  contact:   {tension_N: 14850, mass_per_length_kg_m: 1.07, youngs_modulus_kN_mm2: 120, cross_section_mm2: 120, count: 2}
  messenger: {tension_N: 13000, mass_per_length_kg_m: 0.880, youngs_modulus_kN_mm2: 100, cross_section_mm2: 94}
dropper:
  stiffness_tension_N_m: 100000
  stiffness_compression_N_m: 0
  mass_per_length_kg_m: 0.155
  clamp_messenger_kg: 0.11
  clamp_contact_kg: 0.11
steady_arm: {length_m: 1.2, mass_per_length_kg_m: 1.375, clamp_mass_kg: 0.240, count: 2}
messenger_support: {kind: fixed}
form_finding: design_heights
uniform:
  span_length_m: 56
  n_spans: 50              # "more than ten identical spans" (A.2.1): long enough that the middle ten are free
                           # of start-up transients (clause 8; model-length convergence, docs/validation.md)
  contact_wire_height_m: 0.0
  cw_stagger_m: 0.20          # Table A.1 "stagger of contact wire" ±0.20 m
  encumbrance_m: 1.650
  droppers:                # Table A.4
    source: Table A.4
    positions_m:  [3.50, 7.00, 12.25, 15.75, 19.25, 22.75, 26.25, 29.75, 33.25, 36.75, 40.25, 43.75, 49.00, 52.50]
    contact_wire: [1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2]
    presag_mm:    [-8, -6, 3, 11, 19, 26, 29, 29, 26, 19, 11, 3, -6, -8]
