# yaml-language-server: $schema=../../../schemas/solver.schema.json
# The one set of solver settings used for every shipped scenario (design notes §4).
element_length_m: 0.5
time_step_s: 0.001
integrator: newmark
contact_stiffness_N_m: 1000000   # rigid-contact limit: A.3 models have no contact spring (docs/validation.md)
damping:                 # IEC 63453 A.2.1, eq. (A.1): C = alpha M + beta K of the wires
  alpha_per_s: 0.0125
  beta_s: 0.0001
