# yaml-language-server: $schema=../../schemas/scenario.schema.json
# The base of sweeps/defects_monte_carlo.yaml: the defects example line
# (examples/simple_60m_defects.yaml: simple catenary, 60 m spans, seeded contact-wire height and
# stagger defects within Table 4.6 of the GWML study, 003_3637278f5abeeea4.txt section 4.4)
# shortened to 14 spans (840 m) so that 20 seeds run in minutes on two cores, without the
# example's assumed bridge zone (it lay beyond 840 m). ASSUMPTIONS as in the example.
name: defects_monte_carlo_base
description: The defects example shortened to 14 spans for a Monte Carlo study over its seeds, Annex A AC pantograph at 250 km/h.
catenary:
  include: ocl:catenaries/annexA_ac_simple   # Table A.1 wires and components (ocl list --components)
  name: Simple 60 m with defects (example)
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
  defects:
    seed: 20260101
    distribution: uniform          # as the study (MATLAB rand(), section 4.4)
    cw_height_supports_mm: 15      # Table 4.6: contact-wire height ±15 mm, open route
    # ASSUMPTION: ±5 mm at the droppers, not Table 4.6's ±15 mm. Drawn independently from
    # dropper to dropper, ±15 mm kinks the 20 kN contact wire so much that droppers would have
    # to push (0 of 10 seeds hang at ±15 mm, 4 of 10 at ±10 mm; all 10 at ±5 mm, the least
    # dropper force then 34 N; docs/realistic_lines.md). The support deviations still give the
    # wire ±15 mm between the supports: the droppers follow the chord of the actual supports.
    cw_height_droppers_mm: 5
    cw_stagger_mm: 30              # Table 4.6: contact-wire stagger ±30 mm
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
        spans: {length_m: 60.0, count: 14}
        start_x_m: 0.0
        contact_wire_height_m: 5.30      # above rail level [m]
        encumbrance_m: 1.20              # system height, as the AC simple line (Table A.1)
        cw_stagger_m: 0.20               # ±0.20 m alternating (Table A.1)
        droppers: span60
pantographs:
  AC: {include: ocl:pantographs/annexA_ac}   # Table A.5 "AC"
operation:
  speed_kmh: 250
  train:
    # 125 N: below f_c,max(250 km/h) = 0.00097·250² + 70 = 130.6 N (ocl_sim/standards/en50367.yaml)
    - {pantograph: AC, distance_m: 0, force: {kind: mean, mean_contact_force_N: 125}}
solver: {include: ocl:solver/default}
analysis:
  # Four spans, supports 8 to 12: the pantograph runs 390 m (6.5 spans) before the section and two
  # spans stay between the section and the anchor.
  section: {kind: supports, start: {tension_length: TL1, support: 8}, end: {tension_length: TL1, support: 12}}
  filter: {kind: butterworth, order: 6, cutoff_Hz: 20, zero_phase: true}
validation:
  dynamic: {kind: acceptance, system: AC}
