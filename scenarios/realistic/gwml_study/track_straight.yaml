# yaml-language-server: $schema=../../../schemas/track.schema.json
# The straight track of source 003's scenario S2 (section 4: "two straight sections with
# overlap"), as long as its line; the head as in track_table_4_1.yaml.
start_x_m: 0.0
elements:
  - {kind: straight, length_m: 2365.0}
head:
  working_half_width_m: 0.6                # ASSUMPTION (not in our sources)
  height_above_rail_m: 4.700
