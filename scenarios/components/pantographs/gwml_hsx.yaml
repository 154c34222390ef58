# yaml-language-server: $schema=../../../schemas/pantograph.schema.json
# Brecknell-Willis HSX pantograph as source 003 (shared/seeds/003_3637278f5abeeea4.txt, section 3,
# Figure 3.1) models it: a three-mass lumped model with parameters identified by DB (Munich).
# Figure 3.1 numbers the stages from the roof up (the uplift force acts on M1, stage 1), as
# Figure A.4 does; listed here head first. Stage 1 has no spring to the roof (0 N/m), only its
# damper (32.6 Ns/m): the uplift force alone holds the frame up, so the mean contact force equals
# the uplift (Table 5.2 f_up).
# READING: stage 3 (5.30 kg, 6300 N/m, 70.0 Ns/m) is the head and its suspension, stage 2
# (7.50 kg, 5000 N/m, no damper) the upper frame; the figure's "Lengths" column (0.20, 0.15,
# 0.10 m) are the drawing's element lengths and no model parameter.
name: HSX pantograph (source 003, Figure 3.1)
source: 003_3637278f5abeeea4.txt, Figure 3.1
stages:
  - {label: M3 (head), mass_kg: 5.30, stiffness_N_m: 6300.0, damping_Ns_m: 70.0}
  - {label: M2, mass_kg: 7.50, stiffness_N_m: 5000.0, damping_Ns_m: 0.0}
  - {label: M1, mass_kg: 3.53, stiffness_N_m: 0.0, damping_Ns_m: 32.6}
