# yaml-language-server: $schema=../../schemas/scenario.schema.json
# An 8-km line after the GWML study of source 003 (shared/seeds/003_3637278f5abeeea4.txt): seven
# sections (tension lengths) of 55 m spans joined by overlaps, contact-wire gradient zones under
# bridges in sections 4 and 7, the track's curves and cant, seeded geometric defects, and two HSX
# pantographs 100 m apart at 225 km/h (the 100 % speed of its Table 5.2) — its scenario S6 as far
# as our data go (docs/realistic_lines.md). Sourced: span length 55 m, 23 spans a section (25 in
# section 7), 7975 m of line (section 4.1), contact-wire height 4.700 m and the gradient zone of
# Table 4.3 in sections 4 and 7 at spans 4-20 (Tables 4.4, 4.5), the track of Table 4.1, the
# stagger +-230 mm and contact-wire tension 16.5 kN of Table 4.2 (straight track), the defect
# tolerances of Table 4.6, the HSX pantograph of Figure 3.1, its uplift and start position of
# Table 5.2, pantographs 100 m apart (section 5).
#
# ASSUMPTIONS (what source 003 does not give; each to be measured, docs/realistic_lines.md):
# - wires other than the contact-wire tension, droppers, steady arms and messenger supports of the
#   Annex A AC simple line (Table A.1) and its 55 m dropper table (Table A.2): the GWML's own
#   Series 1 data are not in our copy; one dropper stiffness, 200 kN/m (Table A.2: 197-269 kN/m);
# - system height 1.35 m (the minimum dropper of 500 mm under the bridge, section 4.3);
# - overlaps of three shared spans (6 x 1265 + 1375 - 7975 = 990 m = 6 x 3 spans): the anchor
#   span of each section ends 0.5 m above the running height, both wires in running over the
#   middle span; the bridge span 55 m (Table 4.3: 63 m; one dropper table a section);
# - the stagger alternates +-230 mm also in the curves (Table 4.2 reduces it inside tighter
#   curves): the lateral check then reports what that breaks;
# - the curves' directions (Table 4.1's signs: the 2400 m curve left, the 4700 m curve right) and
#   the head's working half-width 0.6 m (not in our sources);
# - contact-wire height deviations of +-5 mm at the droppers (Table 4.6: +-15 mm), as the
#   defects example explains (drawn independently, +-15 mm would make droppers push), +-15 mm at
#   the supports, +-10 mm in the bridge areas (the gradient zones), stagger +-30 mm.
name: gwml_8km
description: Seven sections of 55 m spans with overlaps, gradient zones, curves and seeded defects (source 003, scenario S6), two HSX pantographs 100 m apart at 225 km/h.
catenary:
  include: gwml_study/catenary_s6.yaml       # seven sections, gradient zones, defects (seed 1)
track: {include: gwml_study/track_table_4_1.yaml}   # source 003 Table 4.1
pantographs:
  HSX: {include: ocl:pantographs/gwml_hsx}   # source 003 Figure 3.1
operation:
  speed_kmh: 225                             # Table 5.2, 100 %
  start_chainage_m: 218.25                   # Table 5.2: the trailing one at 118.25 m
  train:
    # Table 5.2: f_up = 119.1063 N; without a roof spring the mean contact force is the uplift
    - {pantograph: HSX, distance_m: 0, force: {kind: mean, mean_contact_force_N: 119.1063}}
    - {pantograph: HSX, distance_m: 100, force: {kind: mean, mean_contact_force_N: 119.1063}}
solver: {include: ocl:solver/default}
analysis:
  # All seven sections: from the seventh support of section 1 (330 m; the trailing pantograph
  # runs 212 m before it) to support 21 of section 7 (7700 m, the end of its gradient zone).
  section: {kind: supports, start: {tension_length: SC1, support: 7}, end: {tension_length: SC7, support: 21}}
  filter: {kind: butterworth, order: 6, cutoff_Hz: 20, zero_phase: true}
  # 1368 droppers x 121 558 steps: their force histories were 1.3 of the 6.1 GB the run took
  # (docs/realistic_lines.md); the clause-9 results do not depend on them.
  dropper_histories: false
validation:
  dynamic: {kind: acceptance, system: AC}
