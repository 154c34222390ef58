# yaml-language-server: $schema=../../schemas/sweep.schema.json
# Monte Carlo over the geometric defects (docs/sweeps.md "Monte Carlo", docs/realistic_lines.md):
# the defects example line, shortened to 14 spans (defects_monte_carlo_base.yaml), drawn with 20
# seeds: each case the same line with other random deviations within Table 4.6's tolerances.
# index.html shows the distribution of each statistic over the seeds and the seed that is worst
# for each acceptance check.
sweep:
  name: defects-monte-carlo
  description: The defects example line (14 spans) with 20 seeds of its geometric defects, 250 km/h.
  base: defects_monte_carlo_base.yaml
  monte_carlo: {n: 20, field: catenary.defects.seed, first: 1}
  plots: [std_N, max_N, min_N, mean_N, contact_point_range_mm, max_uplift_support_mm]
