# yaml-language-server: $schema=../../../schemas/sweep.schema.json
# The GWML study of source 003 (section 5) set against our model: its scenarios S2 (two straight
# sections with an overlap), S4 (seven sections on the curved track of Table 4.1), S5 (S4 with
# the gradient zones of Table 4.3) and S6 (S5 with seeded defects), each at 100 % and 110 % of
# the design speed (Table 5.2), two HSX pantographs 100 m apart. The comparison of the trailing
# pantograph's statistics with the source's Tables in section 5 is docs/realistic_lines.md.
#   ocl sweep scenarios/realistic/gwml_study/study.yaml -o OUT --jobs 2
sweep:
  name: gwml-study
  description: Source 003's scenarios S2, S4, S5 and S6 at 100 % and 110 % speed, two HSX pantographs 100 m apart.
  base: study_base.yaml
  grid:
    operation.speed_kmh: [225, 247.5]         # Table 5.2: 100 %, 110 %
  zip:
    description: [S2-two-straight-sections, S4-seven-sections-curves, S5-with-gradients, S6-with-defects]
    catenary:
      - {include: catenary_s2.yaml}
      - {include: catenary_s4.yaml}
      - {include: catenary_s5.yaml}
      - {include: catenary_s6.yaml}
    track:
      - {include: track_straight.yaml}
      - {include: track_table_4_1.yaml}
      - {include: track_table_4_1.yaml}
      - {include: track_table_4_1.yaml}
    analysis.section.end.tension_length: [SC2, SC7, SC7, SC7]
    analysis.section.end.support: [20, 21, 21, 21]   # S2: 220 m before the end of its line
  case_id: "{description}_v{operation.speed_kmh}"
  plot_x: operation.speed_kmh
  plots: [std_N, max_N, min_N, mean_N, contact_loss_pct, max_uplift_support_mm]
