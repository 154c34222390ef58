# yaml-language-server: $schema=../../../schemas/track.schema.json
# The track of source 003's realistic scenarios S4-S6 (Table 4.1): straights, clothoid
# transitions and two circular curves with cant. The curves' directions (Table 4.1's signs: the
# 2400 m curve left, the 4700 m curve right) and the head's working half-width 0.6 m are
# ASSUMPTIONS (not in our sources).
start_x_m: 0.0
elements:
  - {kind: straight, length_m: 1497.4}
  - {kind: transition, length_m: 445.2}
  - {kind: circular, length_m: 182.2, radius_m: 2400.0, direction: left, cant_mm: 150.0}
  - {kind: transition, length_m: 445.2}
  - {kind: straight, length_m: 150.7}
  - {kind: transition, length_m: 227.3}
  - {kind: circular, length_m: 2742.1, radius_m: 4700.0, direction: right, cant_mm: 127.32}
  - {kind: transition, length_m: 227.3}
  - {kind: straight, length_m: 2082.6}
head:
  working_half_width_m: 0.6                # ASSUMPTION, see above
  height_above_rail_m: 4.700
