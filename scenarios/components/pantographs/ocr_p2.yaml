# yaml-language-server: $schema=../../../schemas/pantograph.schema.json
# Pantograph P2 of the rigid-conductor-rail study, shared/seeds/004_9c547ff346c76387.txt,
# Table 2 (model [13] of that paper; Table 3: WBL, 250 km/h). Two lumped masses: m_1 = 6 kg the
# pan-head, m_2 = 19.7 kg the frame; k_1 = 5800 N/m joins them, C_2 = 63.5 Ns/m joins the frame to
# the roof (no k_2: the free frame is a rigid-body mode, Table 3 f_r1 = 0.00 Hz).
# ASSUMPTIONS (the source's Figure 4b, which places the elements, is not in our text):
# * the two friction saturations act one per connection, F_1 = ±4 N across the head suspension
#   (beside k_1) and F_2 = ±3 N between frame and roof (beside C_2), the numbering of the other
#   elements; the source regularises them with k_f = 1e6 N/m, the solver uses the set-valued
#   Coulomb law, the stiff limit of that element (4 N / 1e6 N/m = 4 µm of stick travel);
# * the bump stop (k_s = 1e6 N/m, d_s = 0.053 m) limits the head suspension's compression:
#   53 mm of free travel of the head downwards relative to the frame from the static working
#   position (the preloads of the study compress k_1 by 12 to 22 mm statically).
# Their effect on the study's results is measured with the study (docs/ocr.md).
name: P2 WBL (004, Table 2)
description: Two-mass pantograph P2 of the rigid conductor rail study (004, Table 2) with friction and a bump stop, pan-head m1.
source: "004_9c547ff346c76387.txt, Table 2 (P2 [13]); Table 3 (WBL)"
stages:
  - label: m1 (pan-head)
    mass_kg: 6.0
    stiffness_N_m: 5800.0
    damping_Ns_m: 0.0
    friction_N: 4.0
    bump_stop: {gap_m: 0.053, stiffness_N_m: 1000000.0, direction: down}
  - label: m2 (frame)
    mass_kg: 19.7
    stiffness_N_m: 0.0
    damping_Ns_m: 63.5
    friction_N: 3.0
