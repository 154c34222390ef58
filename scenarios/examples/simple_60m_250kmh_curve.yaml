# yaml-language-server: $schema=../../schemas/scenario.schema.json
# The example simple_60m_250kmh.yaml (Annex A AC simple wires on 60 m spans, 250 km/h) laid on a
# curved, canted track (the `track` block, docs/realistic_lines.md "Track geometry and the lateral
# contact point"): straight, a transition, a 5000 m left-hand curve with 50 mm of cant, a
# transition and straight again, in the manner of source 003's Table 4.1. The vertical dynamics
# are those of the straight line; the track only places the contact wire across the head: the
# report plots the contact point on the head along the line and the advisories state the stagger
# design rules of source 003 §4.2 that the plain ±0.20 m stagger breaks on the curve (a real
# design reduces the stagger on the inside of the curve, source 003 Table 4.2).
name: simple_60m_250kmh_curve
description: Simple catenary, 60 m spans, one 25-span tension length, on a 5000 m curve with 50 mm cant, Annex A AC pantograph at 250 km/h.
catenary:
  include: ocl:catenaries/annexA_ac_simple   # Table A.1 wires and components (ocl list --components)
  name: Simple 60 m (example)
  description: Annex A AC simple wires and components on 60 m spans, 25 spans in one tension length.
  uniform: null            # the included line's 55 m uniform layout is replaced by the one below
  dropper:
    # Table A.2 tabulates a stiffness per dropper for its 55 m span only; here one value for all
    # droppers. ASSUMPTION: 200 kN/m, the lower end of Table A.2's 197–269 kN/m.
    stiffness_tension_N_m: 200000
  steady_arm:
    # ASSUMPTION: 200 mm of free vertical movement of the steady arm before it meets a stop, a
    # typical design value for a 250 km/h line (not from our sources); the acceptance target
    # checks 2 × uplift at the supports against it.
    uplift_clearance_mm: 200
  dropper_tables:
    span60:
      # Designed for this example: 7 droppers, the outer ones 4.5 m from the supports as in
      # Table A.2, the others 8.5 m apart; contact-wire pre-sag 0.1 % of the span (60 mm at mid
      # span, as Table A.2's 55 mm on 55 m), parabolic between the outer droppers, rounded to mm.
      source: example design (60 m span, pre-sag 0.1 % of the span)
      positions_m: [4.5, 13.0, 21.5, 30.0, 38.5, 47.0, 55.5]
      presag_mm:   [0, 33, 53, 60, 53, 33, 0]
  tension_lengths:
    - name: TL1
      layout:
        spans: {length_m: 60.0, count: 25}
        start_x_m: 0.0
        contact_wire_height_m: 5.30      # above rail level [m]
        encumbrance_m: 1.20              # system height, as the AC simple line (Table A.1)
        cw_stagger_m: 0.20               # ±0.20 m alternating (Table A.1)
        droppers: span60
track:
  start_x_m: 0.0
  elements:
    - {kind: straight, length_m: 300.0}
    - {kind: transition, length_m: 120.0}      # clothoid: curvature and cant linear
    - {kind: circular, length_m: 660.0, radius_m: 5000.0, direction: left, cant_mm: 50.0}
    - {kind: transition, length_m: 120.0}
    - {kind: straight, length_m: 300.0}
  head:
    # ASSUMPTION: 0.6 m working half-width (not from our sources: take it from the pantograph's
    # data sheet); the contact strip at the contact wire's height, 5.30 m above the rail plane.
    working_half_width_m: 0.6
    height_above_rail_m: 5.30
pantographs:
  AC: {include: ocl:pantographs/annexA_ac}   # Table A.5 "AC"
operation:
  speed_kmh: 250
  train:
    # 125 N: below f_c,max(250 km/h) = 0.00097·250² + 70 = 130.6 N (ocl_sim/standards/en50367.yaml)
    - {pantograph: AC, distance_m: 0, force: {kind: mean, mean_contact_force_N: 125}}
solver: {include: ocl:solver/default}
analysis:
  # Ten spans (clause 11.3 analyses ten spans of a reference line), supports 13 to 23: the
  # pantograph starts in the middle of span 1, so it runs 690 m (11.5 spans) before the section
  # (clause 8: no start-up transient; 11.5 spans left sigma within 1 % on the Annex A stitched
  # line, docs/validation.md 2.3), and three spans stay between the section and the anchor.
  section: {kind: supports, start: {tension_length: TL1, support: 13}, end: {tension_length: TL1, support: 23}}
  filter: {kind: butterworth, order: 6, cutoff_Hz: 20, zero_phase: true}
validation:
  dynamic: {kind: acceptance, system: AC}
