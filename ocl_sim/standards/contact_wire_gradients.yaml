# Limits of the contact-wire gradient and of the gradient change between consecutive spans, by
# speed, AS QUOTED BY OUR SOURCES.
#
# informative: a design guideline of the line, not an EN 50318 requirement. EN 50119 tabulates
# permissible gradients against speed, but we do not hold its text: only the values below, stated
# by source 003 (citing Furrer+Frey 2014), are used. At any other speed the limits are unknown
# and the gradients of a scenario are reported as not checked (ocl_sim/assess/gradients.py).
#
# Conventions: decimal points; units in key suffixes (_kmh, _permille).

meta:
  informative: true
  primary_text_available: false
  sources:
    "003":
      file: "shared/seeds/003_3637278f5abeeea4.txt"
      title: "Analysis of the Pantograph-Catenary Interaction in Railway Operations"
      cites: ["Furrer+Frey, 2014"]

gradient_limits:
  source: "003"
  location: "Section 4.3 (System Height Reduction), text before Table 4.3"
  quote: >-
    For speeds of 225 km/h, the maximum contact wire gradient is 1:1000 (1 ‰) and maximum
    gradient change between consecutive spans is 1:2000 (0.5 ‰).
  quantity: "maximum contact-wire gradient and maximum gradient change between consecutive spans"
  # One row a sourced speed, in increasing speed. Between two rows a limit is interpolated
  # linearly; outside the first and the last row's speed there is no limit (not checked).
  rows:
    - {speed_kmh: 225.0, max_gradient_permille: 1.0, max_gradient_change_permille: 0.5}
