# yaml-language-server: $schema=../../schemas/sweep.schema.json
# The 144 simulations of the rigid-conductor-rail study, shared/seeds/004_9c547ff346c76387.txt
# (section 4): pantographs P1, P2, P3 (its Table 2) x speeds 70, 100, 130, 160 km/h x preloads 70, 90,
# 110, 130 N (the static contact force set at standstill; the aerodynamic force 0.000845 V^2 is added
# as the train accelerates) x spans 8, 10, 12 m, on the line of scenarios/ocr/ocr_study.yaml.
# Case ids as the source names them: P<pantograph>_<speed>_<preload>_<span>, e.g. P2_130_90_10.
# summary.csv holds per case p1.max_N, p1.min_N, p1.mean_N, p1.median_N, p1.std_N (the 20 Hz-filtered
# force over the 275 m stretch 60 m after the expansion joint); index.html plots sigma against
# speed, one panel per pantograph and span length, one line per preload. docs/ocr.md compares the
# results with what the source's text says; its numeric results (Table 5, Annexes A-D) are not in
# our copy and are compared independently.
sweep:
  name: ocr-144
  description: Rigid conductor rail study of source 004, 3 pantographs x 4 speeds x 4 preloads x 3 spans.
  base: ../ocr/ocr_study.yaml
  case_id: "{operation.train[0].pantograph}_{operation.speed_kmh}_{operation.train[0].force.static_force_N}_{rigid_rail.span_length_m}"
  grid:
    operation.train[0].pantograph: [P1, P2, P3]
    operation.speed_kmh: [70, 100, 130, 160]
    operation.train[0].force.static_force_N: [70, 90, 110, 130]
    rigid_rail.span_length_m: [8, 10, 12]
  plot_x: operation.speed_kmh
  plot_panels: ["operation.train[0].pantograph", rigid_rail.span_length_m]
  plots: [std_N, mean_N, median_N, max_N, min_N, contact_loss_pct]
