# yaml-language-server: $schema=../../../schemas/pantograph.schema.json
# Pantograph P1 of the rigid-conductor-rail study, shared/seeds/004_9c547ff346c76387.txt,
# Table 2 (model [33] of that paper; Table 3: ATR95, 10 to 365 km/h). Three lumped masses: the
# source names m_1 the pan-head, m_2 the upper frame, m_3 the lower frame; k_1/C_1 join m_1 and
# m_2, k_2/C_2 join m_2 and m_3, k_3/C_3 join m_3 to the roof (the reading that reproduces the
# natural frequencies of its Table 3, tests/unit/model/test_ocr_pantographs.py). Stages are listed
# head first. The values are those of the AC reference pantograph of EN 50318 Table A.5.
name: P1 ATR95 (004, Table 2)
description: Three-mass pantograph P1 of the rigid conductor rail study (004, Table 2), pan-head m1.
source: "004_9c547ff346c76387.txt, Table 2 (P1 [33]); Table 3 (ATR95)"
stages:
  - {label: m1 (pan-head), mass_kg: 7.5, stiffness_N_m: 7000.0, damping_Ns_m: 45.0}
  - {label: m2 (upper frame), mass_kg: 9.0, stiffness_N_m: 15500.0, damping_Ns_m: 0.1}
  - {label: m3 (lower frame), mass_kg: 6.0, stiffness_N_m: 160.0, damping_Ns_m: 100.0}
