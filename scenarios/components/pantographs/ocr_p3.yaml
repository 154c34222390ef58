# yaml-language-server: $schema=../../../schemas/pantograph.schema.json
# Pantograph P3 of the rigid-conductor-rail study, shared/seeds/004_9c547ff346c76387.txt,
# Table 2 (model [34] of that paper; Table 3: DSA380, 250 and 300 km/h). As P1 (m_1 pan-head,
# m_2 upper frame, m_3 lower frame, k_i/C_i below m_i) but with one damper only, C_1 = 0, and
# C_3 = 70 Ns/m (the source's text: "only one damper element, which is located between m_1 and
# m_2" while its Table 2 gives C_1 = 0, C_2 = 0, C_3 = 70; the table's values are used). Stages
# are listed head first.
name: P3 DSA380 (004, Table 2)
description: Three-mass pantograph P3 of the rigid conductor rail study (004, Table 2), pan-head m1.
source: "004_9c547ff346c76387.txt, Table 2 (P3 [34]); Table 3 (DSA380)"
stages:
  - {label: m1 (pan-head), mass_kg: 7.12, stiffness_N_m: 9430.0, damping_Ns_m: 0.0}
  - {label: m2 (upper frame), mass_kg: 6.0, stiffness_N_m: 14100.0, damping_Ns_m: 0.0}
  - {label: m3 (lower frame), mass_kg: 5.8, stiffness_N_m: 80.0, damping_Ns_m: 70.0}
