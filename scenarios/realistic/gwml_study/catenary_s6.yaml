# yaml-language-server: $schema=../../../schemas/catenary.schema.json
# Scenario S6 of source 003 (section 5.3): S5 with seeded geometric defects within the
# tolerances of Table 4.6 (drawn uniformly, as the study's MATLAB rand(), section 4.4).
include: catenary_s5.yaml
name: GWML-like 8 km line (7 sections)
description: Annex A AC simple wires and components with the GWML's 16.5 kN contact wire, seven sections of 55 m spans, overlaps, gradient zones.
defects:
  seed: 1
  distribution: uniform                    # as the study (MATLAB rand(), section 4.4)
  cw_height_supports_mm: 15                # Table 4.6, open route
  cw_height_droppers_mm: 5                 # ASSUMPTION (Table 4.6: 15): +-15 mm would make droppers push
  cw_stagger_mm: 30                        # Table 4.6
  zones:                                   # Table 4.6: +-10 mm in bridge areas
    - {label: bridge area section 4, from_m: 3465.0, to_m: 4400.0, cw_height_supports_mm: 10}
    - {label: bridge area section 7, from_m: 6765.0, to_m: 7700.0, cw_height_supports_mm: 10}
