# yaml-language-server: $schema=../../../schemas/catenary.schema.json
# IEC 63453 / EN 50318:2018 Annex A.2.3 — reference overhead contact line "AC – Stitched".
# Data: Table A.1 and Table A.3. Heights relative to the nominal contact-wire height (A.2.1).
name: AC stitched (Annex A.2.3)
description: >-
  Stitched catenary, single contact wire, 65 m spans, 18 m stitch wire at every support,
  messenger support and steady-arm hinge fixed. Droppers 1 and 7 hang from the stitch wire
  (5 m from the support, inside the 9 m half-length of the stitch wire).
wires:
  contact:   {tension_N: 27000, mass_per_length_kg_m: 1.07, youngs_modulus_kN_mm2: 120, cross_section_mm2: 120}
  messenger: {tension_N: 21000, mass_per_length_kg_m: 1.060, youngs_modulus_kN_mm2: 110, cross_section_mm2: 117}
  stitch:    {tension_N: 3500, mass_per_length_kg_m: 0.31, youngs_modulus_kN_mm2: 110, cross_section_mm2: 35}
dropper:
  stiffness_tension_N_m: 100000
  stiffness_compression_N_m: 0
  mass_per_length_kg_m: 0.089
  clamp_messenger_kg: 0.155
  clamp_contact_kg: 0.140
stitch_clamp_kg: 0.38
steady_arm: {length_m: 1.15, mass_per_length_kg_m: 0.780, clamp_mass_kg: 0.460, count: 1}
messenger_support: {kind: fixed}
form_finding: design_heights
uniform:
  span_length_m: 65
  n_spans: 50              # "more than ten identical spans" (A.2.1): long enough that the middle ten are free
                           # of start-up transients (clause 8; model-length convergence, docs/validation.md)
  contact_wire_height_m: 0.0
  cw_stagger_m: 0.30          # Table A.1 "stagger of contact wire" ±0.30 m
  encumbrance_m: 1.80
  stitch_length_m: 18
  droppers:                # Table A.3
    source: Table A.3
    positions_m: [5.000, 14.167, 23.333, 32.500, 41.667, 50.833, 60.000]
    presag_mm:   [0, 0, 0, 0, 0, 0, 0]
    upper_wire:  [stitch, messenger, messenger, messenger, messenger, messenger, stitch]
