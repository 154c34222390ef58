# Design rules for the contact-wire stagger at the registration arms, AS QUOTED BY OUR SOURCE.
#
# informative: design guidelines of the overhead line, not EN 50318 requirements. Source 003
# quotes them from Kiessling et al. 2018 ("Contact Lines for Electric Railways"); we do not hold
# that text: only the values below are used (ocl_sim/assess/lateral.py).
#
# Conventions: decimal points; units in key suffixes (_N, _mm_m, _pct).

meta:
  informative: true
  primary_text_available: false
  sources:
    "003":
      file: "shared/seeds/003_3637278f5abeeea4.txt"
      title: "Analysis of the Pantograph-Catenary Interaction in Railway Operations"
      cites: ["Kiessling et al., 2018"]

stagger_rules:
  source: "003"
  location: "Section 4.2 (Stagger in Curves), list before eq. (4.1)"
  quote: >-
    Contact wire sweep Δb_m > 1.5 mm/m; Contact wire sweep Δb_m < 1.5 mm/m is allowed for up to
    30% of the span length; Lateral (radial) force at the supports 80 N < F_lat < 2000 N
  # The sweep Δb_m = d e_CW/dx of eq. (4.1); the lateral force F_lat of eq. (4.2), compared by
  # its magnitude (Table 4.2 lists negative forces down to -80.20 N as acceptable).
  min_sweep_mm_m: 1.5
  max_low_sweep_span_pct: 30.0
  min_lateral_force_N: 80.0
  max_lateral_force_N: 2000.0
