# EN 50367 acceptance values for current collection quality, AS QUOTED BY OUR SOURCES.
#
# informative: we do not hold the EN 50367 text. Every value below comes from a secondary source
# (a research paper that cites EN 50367:2012), with file and location. Values that source does
# not give are listed under `not_in_sources` rather than filled in from memory.
#
# Conventions: decimal points; units in key suffixes (_kmh, _N, _pct).

meta:
  standard: "EN 50367 (edition cited by the source: EN 50367:2012)"
  informative: true
  primary_text_available: false
  sources:
    "003":
      file: "shared/seeds/003_3637278f5abeeea4.txt"
      title: "Analysis of the Pantograph-Catenary Interaction in Railway Operations"
      cites: ["CENELEC - EN 50367, 2012", "Bruni et al., 2014"]
    "000":
      file: "shared/seeds/000_0e96ff0f72ab75ba.txt"
      title: "prEN 50318 draft (definitions, 3.9: statistical minimum)"
    "002":
      file: "shared/seeds/002_3c8706b55866c3c5.txt"
      title: "A Parametric Study of Dynamic Response in Numerical Pantograph-Catenary Interaction Model"

# ---------------------------------------------------------------------------------------------
# Maximum mean contact force as a function of speed
# ---------------------------------------------------------------------------------------------
mean_force_max:
  source: "003"
  location: "Section 3 (Pantograph Dynamic Analysis and Modelling), eq. (3.1)"
  quote: "f_c,max = 0.00047 v^2 + 90 for v <= 200 km/h; 0.00097 v^2 + 70 for v >= 200 km/h [N]"
  quantity: "maximum mean contact force f_c,max"
  form: "a * v**2 + b"
  speed_unit: "km/h"
  force_unit: "N"
  a_unit: "N/(km/h)^2"
  branches:
    - {v_min_kmh: null, v_max_kmh: 200, a_N_per_kmh2: 0.00047, b_N: 90}
    - {v_min_kmh: 200, v_max_kmh: null, a_N_per_kmh2: 0.00097, b_N: 70}
  system: "AC"
  system_stated_in_source: false
  notes:
    - "The source calls it 'a maximum mean value of f_c to be enforced' per EN 50367:2012. Its
      text later calls the same law 'equation 6.1' (a slip; the equation is numbered 3.1)."
    - "Electrification system: the source does not say AC or DC. It is applied to the Network
      Rail Great Western Main Line, which is AC, so it is recorded as AC by inference."
    - "Speed range: the source gives no lower or upper speed bound beyond the 200 km/h branch
      point. Both branches give 108.8 N at 200 km/h."
    - "The IEC 63453 Table 3 AC reference forces (143 N at 275 km/h, 169 N at 320 km/h) agree
      with the v >= 200 branch rounded to 1 N; this is an observation, not a statement of
      either source."
  # Worked values printed by the same source (Table 5.2: uplift force f_up per speed, set to the
  # law above - Section 5 says "the limiting values for the mean contact force are the same as
  # the uplift force values described in Table 5.2"). Used by the tests to check a and b.
  source_check_values:
    location: "Section 5 (Simulation Cases), Table 5.2"
    points:
      - {speed_kmh: 247.50, force_N: 129.4186}
      - {speed_kmh: 225.00, force_N: 119.1063}
      - {speed_kmh: 202.50, force_N: 109.7761}
      - {speed_kmh: 168.75, force_N: 103.3840}
      - {speed_kmh: 112.50, force_N: 95.9484}

# ---------------------------------------------------------------------------------------------
# Limits on the contact force statistics (same paragraph of source 003)
# ---------------------------------------------------------------------------------------------
sigma_max:
  source: "003"
  location: "Section 5 (Simulation Cases), paragraph before 5.1"
  quote: "Standard deviation must not exceed 30% of the mean contact force."
  factor_of_mean_force: 0.3
  notes:
    - "No speed range is stated for this limit in the source."

max_force:
  source: "003"
  location: "Section 5 (Simulation Cases), paragraph before 5.1; also 5.1 and Section 6"
  quote: "Maximum contact force must not exceed 350 N."
  max_N: 350.0
  notes:
    - "No speed range is stated for this limit in the source."

contact_loss:
  source: "003"
  location: "Section 5 (Simulation Cases), paragraph before 5.1"
  quote: "The percentage of contact loss must not exceed 0.1% for speeds up to 250 km/h, and
    0.2% for speeds above 250 km/h (Bruni et al. 2014; CENELEC - EN 50367 2012)."
  limits:
    - {v_min_kmh: null, v_max_kmh: 250, max_pct: 0.1}   # "up to 250 km/h" (inclusive)
    - {v_min_kmh: 250, v_max_kmh: null, max_pct: 0.2}   # "above 250 km/h" (exclusive)
  notes:
    - "The source speaks of 'contact loss'; whether EN 50367 phrases this criterion as
      percentage of contact loss or of arcing cannot be checked from our sources."

# ---------------------------------------------------------------------------------------------
# Checks the acceptance target makes whose LIMIT no source of ours states (informative; the
# reason for each is given). They are kept here so that every number the checks use is in one
# file with where it comes from.
# ---------------------------------------------------------------------------------------------
statistical_minimum:
  source: "000"
  location: "prEN 50318 draft, 3.9 and its Note 1"
  quote: "value of contact force represented by F_m - 3 sigma ... In case of a Gaussian
    distribution 99,865 % of all contact forces will be higher than the statistical minimum."
  min_N: 0.0
  strict: true   # F_m - 3 sigma > 0: the statistical minimum must be positive
  limit_in_sources: false
  notes:
    - "The definition is in seed 000; the limit (> 0, contact kept in 99.865 % of a Gaussian
      force) is not quoted by any of our sources as an EN 50367 value: the check is the
      physical reading of the definition. It is implied by sigma <= 0.3 F_m
      (then F_m - 3 sigma >= 0.1 F_m > 0) and is shown for completeness."

steady_arm_uplift:
  source: "002"
  location: "Section 5 (validation outputs): 'a large value may cause the steady arm to hit the
    registration arm'"
  factor_of_uplift: 2.0   # 2 x maximum uplift at the support <= the steady arm's free movement
  limit_in_sources: false
  notes:
    - "Seed 002 says why the uplift at the supports matters (the steady arm may hit the
      registration arm), which makes the user's clearance (catenary.steady_arm.
      uplift_clearance_mm) the limit. The factor 2 on the simulated uplift is the design
      margin of EN 50119 as commonly applied; EN 50119 is not among our sources, so the factor
      is informative and stated here, not read."

not_in_sources:
  - "Mean contact force law for DC systems (e.g. 1,5 kV / 3 kV): not given by any of our sources."
  - "Minimum contact force or statistical minimum (F_m - 3 sigma) criterion of EN 50367: the
    F_m - 3 sigma definition appears in the prEN 50318 draft (seed 000, 3.9) but no EN 50367
    limit on it is in our sources (see statistical_minimum above for the check made)."
  - "Lower limit of the mean contact force (EN 50367 gives a band; our sources only the
    maximum): the acceptance check of F_m has an upper limit only."
  - "Speed-dependent variants of the sigma and maximum force limits: not in our sources."
  - "Uplift limits at the steady arm: not in our sources (see steady_arm_uplift above)."
