# yaml-language-server: $schema=../../schemas/sweep.schema.json
# The example user line (scenarios/examples/simple_60m_250kmh.yaml) at two speeds, assessed for
# acceptance at each (docs/acceptance.md). The mean contact force follows the speed: each value
# lies below the maximum mean force of EN 50367 as our sources quote it,
# f_c,max = 0.00097 v^2 + 70 N (source 003, eq. 3.1): 108.8 N at 200 km/h, 130.6 N at 250 km/h.
# index.html shows the combined plot of F_m, F_m +- 3 sigma, F_max and F_min with the limits.
sweep:
  name: speeds-simple-60m
  description: The 60 m-span example line at 200 and 250 km/h, assessed for acceptance.
  base: ../examples/simple_60m_250kmh.yaml
  zip:
    operation.speed_kmh: [200, 250]
    operation.train[0].force.mean_contact_force_N: [105, 125]
  plots: [mean_N, std_N, max_N, min_N, max_uplift_support_mm]
