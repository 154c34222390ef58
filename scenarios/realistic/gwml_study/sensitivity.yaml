# yaml-language-server: $schema=../../../schemas/sweep.schema.json
# The measured effect of each assumption of the GWML study (docs/realistic_lines.md, "The GWML
# study"): scenario S2 of source 003 (study_base.yaml) as assumed, then with one assumed value
# changed at a time to another defensible one, at 100 % and 110 % speed.
#   ocl sweep scenarios/realistic/gwml_study/sensitivity.yaml -o OUT --jobs 2
sweep:
  name: gwml-sensitivity
  description: Scenario S2 of source 003 with one assumption changed at a time, 100 % and 110 % speed.
  base: study_base.yaml
  grid:
    operation.speed_kmh: [225, 247.5]
  zip:
    description:
      - as-assumed
      - contact-tension-22kN             # Annex A AC simple (Table A.1) instead of Table 4.2's 16.5 kN
      - dropper-stiffness-269kN          # the upper end of Table A.2 instead of its lower end
      - system-height-1.2m               # Annex A AC simple (Table A.1) instead of 1.35 m
      - overlap-lift-0.3m                # the anchor spans 0.3 m above running height, not 0.5 m
      - stagger-320mm                    # Table 4.2's largest stagger instead of 230 mm
      - section-from-support-10          # the analysis from 495 m instead of 330 m (a longer run-in)
      - damping-beta-2e-4                # twice the stiffness-proportional damping of A.2.1
      - contact-stiffness-50kN           # a contact spring of 50 kN/m, not the rigid limit
    catenary.wires.contact.tension_N: [16500, 22000, 16500, 16500, 16500, 16500, 16500, 16500, 16500]
    catenary.dropper.stiffness_tension_N_m: [200000, 200000, 269000, 200000, 200000, 200000, 200000, 200000, 200000]
    catenary.tension_lengths[0].layout.encumbrance_m: [1.35, 1.35, 1.35, 1.2, 1.35, 1.35, 1.35, 1.35, 1.35]
    catenary.tension_lengths[1].layout.encumbrance_m: [1.35, 1.35, 1.35, 1.2, 1.35, 1.35, 1.35, 1.35, 1.35]
    catenary.tension_lengths[0].layout.lift_end_m: [[0.5], [0.5], [0.5], [0.5], [0.3], [0.5], [0.5], [0.5], [0.5]]
    catenary.tension_lengths[1].layout.lift_start_m: [[0.5], [0.5], [0.5], [0.5], [0.3], [0.5], [0.5], [0.5], [0.5]]
    catenary.tension_lengths[0].layout.cw_stagger_m: [0.23, 0.23, 0.23, 0.23, 0.23, 0.32, 0.23, 0.23, 0.23]
    catenary.tension_lengths[1].layout.cw_stagger_m: [0.23, 0.23, 0.23, 0.23, 0.23, 0.32, 0.23, 0.23, 0.23]
    analysis.section.start.support: [7, 7, 7, 7, 7, 7, 10, 7, 7]
    solver.damping.beta_s: [0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0002, 0.0001]
    solver.contact_stiffness_N_m: [1000000, 1000000, 1000000, 1000000, 1000000, 1000000, 1000000, 1000000, 50000]
  case_id: "{description}_v{operation.speed_kmh}"
  plot_x: operation.speed_kmh
  plots: [std_N, max_N, min_N, mean_N, contact_loss_pct, max_uplift_support_mm]
