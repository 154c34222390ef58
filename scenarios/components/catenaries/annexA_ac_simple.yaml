# yaml-language-server: $schema=../../../schemas/catenary.schema.json
# IEC 63453 / EN 50318:2018 Annex A.2.2 — reference overhead contact line "AC – Simple".
# Data: Table A.1 (wires, droppers, steady arm, messenger support) and Table A.2 (geometry).
# Heights are relative to the nominal contact-wire height at the support (A.2.1).
name: AC simple (Annex A.2.2)
description: >-
  Simple catenary, single contact wire, 55 m spans, messenger wire on spring–damper supports.
  Table A.2's elasticities and dropper lengths are reference results (ocl_sim/standards), not inputs.
wires:
  contact:   {tension_N: 22000, mass_per_length_kg_m: 1.35, youngs_modulus_kN_mm2: 100, cross_section_mm2: 150}
  messenger: {tension_N: 16000, mass_per_length_kg_m: 1.080, youngs_modulus_kN_mm2: 97, cross_section_mm2: 120}
dropper:     # Table A.1 "Droppers"; the stiffness in tension is per dropper in Table A.2
  stiffness_compression_N_m: 0
  mass_per_length_kg_m: 0.117
  clamp_messenger_kg: 0.195
  clamp_contact_kg: 0.165
steady_arm: {length_m: 1.2, mass_per_length_kg_m: 0.730, clamp_mass_kg: 0, count: 1}
messenger_support: {kind: spring_damper, stiffness_N_m: 500000, damping_Ns_m: 1000}
form_finding: design_heights
uniform:
  span_length_m: 55
  n_spans: 50              # "more than ten identical spans" (A.2.1): long enough that the middle ten are free
                           # of start-up transients (clause 8; model-length convergence, docs/validation.md)
  contact_wire_height_m: 0.0
  cw_stagger_m: 0.20          # Table A.1 "stagger of contact wire" ±0.20 m
  encumbrance_m: 1.20
  droppers:                # Table A.2
    source: Table A.2
    positions_m:           [4.50, 10.25, 16.0, 21.75, 27.50, 33.25, 39.00, 44.75, 50.50]
    presag_mm:             [0, 24, 41, 52, 55, 52, 41, 24, 0]
    stiffness_tension_N_m: [197000, 223000, 247000, 264000, 269000, 264000, 247000, 223000, 197000]
