# yaml-language-server: $schema=../../schemas/sweep.schema.json
# Monte Carlo over the geometric defects (docs/sweeps.md "Monte Carlo", docs/realistic_lines.md):
# the defects example line (simple catenary, 60 m spans, Table 4.6 tolerances of the GWML study)
# drawn with 20 seeds, each case the same line with other random deviations. index.html shows the
# distribution of each statistic over the seeds and the seed that is worst for each acceptance
# check.
# To keep the study to minutes on two cores the line is shortened to 14 spans (840 m): the
# pantograph runs 7.5 spans before a 4-span analysis section (supports 8 to 12), and the
# example's bridge zone (960-1080 m) lies beyond the line and draws nothing. For a study of the
# full example line, remove the three one-valued grid entries.
sweep:
  name: defects-monte-carlo
  description: The defects example line (shortened to 14 spans) with 20 seeds of its geometric defects, 250 km/h.
  base: ../examples/simple_60m_defects.yaml
  grid:                                                   # one value each: the same in every case
    catenary.tension_lengths[0].layout.spans.count: [14]
    catenary.defects.zones: [[]]
    analysis.section: [{kind: supports, start: {tension_length: TL1, support: 8}, end: {tension_length: TL1, support: 12}}]
  monte_carlo: {n: 20, field: catenary.defects.seed, first: 1}
  plots: [std_N, max_N, min_N, mean_N, contact_point_range_mm, max_uplift_support_mm]
