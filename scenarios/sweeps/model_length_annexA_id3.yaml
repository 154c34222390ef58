# yaml-language-server: $schema=../../schemas/sweep.schema.json
# Model-length study (clause 8: the analysis section must not be influenced by start-up
# transients or end effects) on reference model combination 3, the Annex A line most
# sensitive to its run-in (docs/validation.md, "Model length"). The middle ten spans stay the
# analysis section; more spans give the pantographs a longer run-in and run-out. The same
# study on a user's own uniform line tells whether its model is long enough.
sweep:
  name: model-length-annexA_id3
  description: Clause-9 values of reference combination 3 against the number of spans of the line.
  base: ../annexA_id3.yaml
  grid:
    catenary.uniform.n_spans: [26, 30, 40, 50, 60]
  plots: [std_N, std_0_5_N, std_5_20_N, max_N, min_N]
