# Transcription of EN 50318:2018 / IEC 63453 data used by ocl-sim.
#
# Source text: shared/seeds/001_45b01cd35d9b4328.txt, a plain-text extraction of the IEC 63453
# FDIS (document 9/3145/FDIS, "Railway applications - Current collection systems - Validation of
# simulation of the dynamic interaction between pantograph and overhead contact line"), the IEC
# counterpart of EN 50318:2018. The project takes its tables as the EN 50318:2018 tables; this
# was not checked against the EN text itself. Clause and table numbers below are those of the
# source text.
#
# Conventions
# - Decimal points (the source prints decimal commas: "0,206" -> 0.206).
# - Units are in the key suffix: _m, _mm, _kmh, _N, _mm_N, _kN_m, _Hz, _per_s, _s, _pct.
# - A range is [lower, upper] exactly as printed ("31,9 to 34,8" -> [31.9, 34.8]).
# - Every block carries `clause:` and/or `table:` and short `notes:` for any judgement made.
# - Nothing here is computed; derived quantities live in code (ocl_sim/standards/*.py).

meta:
  standard: "EN 50318:2018 / IEC 63453"
  source_file: "shared/seeds/001_45b01cd35d9b4328.txt"
  source_document: "IEC 63453 FDIS 9/3145/FDIS (plain-text extraction of the PDF)"
  decimal_separator_in_source: ","

# ---------------------------------------------------------------------------------------------
# Clause 7.3, Table 1 - Required accuracy of simulated static values
# ---------------------------------------------------------------------------------------------
static_tolerances:
  clause: "7.3"
  table: "1"
  title: "Required accuracy of simulated static values"
  contact_wire_position_mm: 5.0      # "Contact wire position  ±5 mm"
  elasticity:                        # "Elasticity  ±0,1 mm/N or ± 10 % whichever is greater"
    absolute_mm_N: 0.1
    relative: 0.10                   # 10 % (of the reference value; the text does not say of what)
    rule: "whichever_is_greater"
  dropper_length_mm: 10.0            # "Dropper length  ±10 mm"
  symmetric: true                    # all three entries are printed as ± values
  notes:
    - "Tolerances apply to one span: position of the contact wire at each dropper and at the
      steady arm, elasticity at the same points, dropper length (7.3)."
    - "NOTE 1: not applicable to rigid overhead contact line."
    - "NOTE 2: the two-part elasticity tolerance covers OCLs with high and low tension forces."
    - "The 10 % is read as 10 % of the reference (measured or design) elasticity. For every
      reference table here (e <= 0.41 mm/N) the absolute 0.1 mm/N governs; the relative part
      governs only above 1.0 mm/N."

# ---------------------------------------------------------------------------------------------
# Clause 10.2, Table 2 - Required accuracy of simulated dynamic values
# ---------------------------------------------------------------------------------------------
dynamic_accuracy:
  clause: "10.2"
  table: "2"
  title: "Required accuracy of simulated dynamic values"
  sigma_relative: 0.20               # "Standard deviation of the contact force σ  ±20 %"
  sigma_bands: ["0-20 Hz", "0-5 Hz", "5-20 Hz"]  # "valid for all three frequency bands" (10.2)
  max_uplift_at_support_mm: [-10.0, 20.0]        # "-10 mm; +20 mm" (simulated minus measured)
  contact_point_range_mm: 20.0       # "Range of vertical position of the point of contact ±20 mm"
  mean_force_N: 2.5                  # "Mean contact force F_m  ±2,5 N"
  notes:
    - "Deviation = simulated - measured. The uplift tolerance is asymmetric: the simulation may be
      up to 10 mm below and up to 20 mm above the measurement."
    - "Rigid OCL: only the sigma limit applies (10.2)."
    - "The contact-point range comparison is for the span with maximum length, excluding
      overlaps, if measured values are available (10.2)."
    - "For validation with measurements the analysis section shall cover at least two half
      tension lengths and one overlap (10.2)."
    - "NOTE 2: empirically determined values."

# ---------------------------------------------------------------------------------------------
# Clauses 7.2, 9.2, 11.3, A.2.1, A.4 - analysis settings
# ---------------------------------------------------------------------------------------------
analysis:
  frequency_range_Hz:
    clause: "9.2"
    value: [0.0, 20.0]               # "frequency range of interest shall be 0 Hz to 20 Hz"
    notes: ["Also 11.3 (reference models) and B.1.1.2 / B.2.2.1 / B.3.2.1 (line tests)."]
  frequency_bands_Hz:
    clause: "9.2"
    value: [[0.0, 5.0], [5.0, 20.0]]  # "the bands shall be 0 Hz to 5 Hz and 5 Hz to 20 Hz"
    notes:
      - "Bands relate to span passing (0-5 Hz) and dropper passing (5-20 Hz) frequencies."
      - "Band sigma may be computed in the time domain (pass-band filters) or the frequency
        domain; compared values shall use the same method (9.2). For the reference models
        results shall be filtered in the frequency domain (11.4)."
  reference_analysis_section_spans:
    clause: "11.3"
    value: 10
    notes:
      - "10 spans, including the boundary supports, in the middle of the OCL model (11.3);
        A.2.1: '10 uniform spans'; the model consists of more than ten identical spans."
  filter_min_order:
    clause: "A.4"
    value: 6
    notes:
      - "'As specified in IEC 62846, the filter order should be at least 6' (recommendation).
        Line tests B.40 and B.47 were filtered with a 6th order filter, cut-off 20 Hz."
  typical_ocl_damping_ratio:
    clause: "7.2"
    value: [0.0005, 0.002]           # NOTE: "between 0,05 % and 0,2 %"
    notes: ["Informative NOTE in 7.2: typical damping rates of OCLs (ratio to critical)."]

limits_of_validation:
  speed_allowance_wave_fraction:
    clause: "10.3.4"
    value: 0.05                      # "validation speed increased by 5 % of the wave propagation
                                     # velocity of the contact wire of the validated model"
    notes:
      - "NOTE 1 of 10.3.4: an empirically determined value based on the experience of
        European railways. The wave speed is that of IEC 60913:2024, 5.2.4 (sqrt(T/m'))."

# ---------------------------------------------------------------------------------------------
# Clause 6.3 - Validation of pantograph models (apparent mass on a test rig, eq. (3)-(5))
# ---------------------------------------------------------------------------------------------
pantograph_validation:
  clause: "6.3"
  title: "Validation of pantograph models"
  frequency_range_Hz: [0.5, 20.0]    # "the excitation shall be from 0,5 Hz up to 20 Hz
  frequency_step_Hz: 0.5             #  in 0,5 Hz steps" ("may be reduced at resonant frequencies")
  low_band_Hz: [0.5, 5.0]            # "for the whole frequency range 0,5 Hz to 20 Hz and for the
                                     #  band 0,5 Hz to 5 Hz"
  min_accuracy_pct: 90.0             # "The accuracy Q ... shall be greater than 90 %"
  min_measured_apparent_mass_kg: 2.0 # "frequencies with measured apparent mass below 2 kg shall be
                                     #  excluded" (NOTE 2: "to avoid the denominator approaching zero")
  amplitude_fraction_of_mean: 0.15   # NOTE 1: "the greater between ±15 % of the mean contact force
  amplitude_min_N: 20.0              #  and ± 20 N usually gives representative results"
  working_range_fraction: [0.2, 0.8] # "extension at a typical height inside of 20 % to 80 % of the
                                     #  working range, as defined in IEC 60494-1"
  notes:
    - "Apparent mass m_app = F_applied / a_head (eq. (3) measured, eq. (4) model), the force
      applied centrally to the pantograph head, sinusoidal excitation, at the predicted mean
      contact force for the maximum design speed (6.3)."
    - "Q by eq. (5) on the magnitudes; 'greater than 90 %' is read as Q > 90 % (strict)."
    - "NOTE 1 (amplitude) is informative ('usually gives'); the requirement is that the
      amplitude 'shall be high enough to overcome the static friction in the pantograph'."
    - "The procedure follows IEC 62846:2016, 7.5 (calibration of the measurement system),
      which is not in the source text."

rayleigh_damping:
  clause: "A.2.1"
  equation: "A.1"                    # C_s = alpha M + beta K (contact and messenger wire terms)
  alpha_per_s: 1.25e-2               # "α = 1,25 × 10^-2 s^-1"
  beta_s: 1.0e-4                     # "β = 1,0 × 10^-4 s"
  target_damping_ratio: [0.001, 0.0015]  # "0,1 % to 0,15 %"
  notes:
    - "Other damping forms may be used if calibrated to similar damping ratios (A.2.1)."

# ---------------------------------------------------------------------------------------------
# Clause 11.3, Table 3 - Combinations of OCL and pantograph reference models
# ---------------------------------------------------------------------------------------------
reference_combinations:
  clause: "11.3"
  table: "3"
  title: "Combinations of OCL and pantograph reference models"
  # static_table: dropper/geometry table of that OCL type (Table A.1 row "details for droppers").
  rows:
    - {id: 1, ocl_type: "AC simple", pantograph: "AC", speed_kmh: 275, mean_force_N: 143,
       n_pantographs: 2, pantograph_distance_m: 200, results_table: "A.6", static_table: "A.2"}
    - {id: 2, ocl_type: "AC simple", pantograph: "AC", speed_kmh: 320, mean_force_N: 169,
       n_pantographs: 2, pantograph_distance_m: 200, results_table: "A.6", static_table: "A.2"}
    - {id: 3, ocl_type: "AC stitched", pantograph: "AC", speed_kmh: 275, mean_force_N: 143,
       n_pantographs: 2, pantograph_distance_m: 200, results_table: "A.7", static_table: "A.3"}
    - {id: 4, ocl_type: "AC stitched", pantograph: "AC", speed_kmh: 320, mean_force_N: 169,
       n_pantographs: 2, pantograph_distance_m: 200, results_table: "A.7", static_table: "A.3"}
    - {id: 5, ocl_type: "DC simple", pantograph: "DC", speed_kmh: 200, mean_force_N: 149,
       n_pantographs: 2, pantograph_distance_m: 200, results_table: "A.8", static_table: "A.4"}
  notes:
    - "OCL types: Clause A.2; pantographs: Clause A.3 (Table A.5)."
    - "'Mean force' is the applied mean contact force of each pantograph."

# ---------------------------------------------------------------------------------------------
# Tables A.2, A.3, A.4, B.46 - static reference data (one span, support to support)
# ---------------------------------------------------------------------------------------------
# Point keys: point ("S" = support, else dropper number), x_m, presag_mm, cw (contact wire index,
# A.4 only; null at supports and for single-wire OCLs), e_mm_N (system elasticity),
# dropper_length_m (null at supports), k_dropper_kN_m (A.2 only, dropper stiffness for tension).
# presag_mm: height of the contact wire at the support minus its height at the point (positive =
# below the support).  A.4 prints it as "sag"; its negative values mean above the support height.
static_reference:
  A.2:
    clause: "A.2.2"
    table: "A.2"
    title: "AC - Simple - Overhead contact line model - Geometry and elasticity of droppers"
    span_length_m: 55.0              # Table A.1
    force_N: 200.0                   # "applying a constant vertical force of 200 N" (A.2.2)
    uplift_mm: null
    n_contact_wires: 1               # Table A.1
    spans:
      - name: null
        left_support: null
        right_support: null
        points:
          - {point: S, x_m: 0.0,   presag_mm: 0,  e_mm_N: 0.206, dropper_length_m: null,  k_dropper_kN_m: null}
          - {point: 1, x_m: 4.50,  presag_mm: 0,  e_mm_N: 0.165, dropper_length_m: 1.023, k_dropper_kN_m: 197}
          - {point: 2, x_m: 10.25, presag_mm: 24, e_mm_N: 0.273, dropper_length_m: 0.902, k_dropper_kN_m: 223}
          - {point: 3, x_m: 16.0,  presag_mm: 41, e_mm_N: 0.345, dropper_length_m: 0.815, k_dropper_kN_m: 247}
          - {point: 4, x_m: 21.75, presag_mm: 52, e_mm_N: 0.388, dropper_length_m: 0.764, k_dropper_kN_m: 264}
          - {point: 5, x_m: 27.50, presag_mm: 55, e_mm_N: 0.400, dropper_length_m: 0.747, k_dropper_kN_m: 269}
          - {point: 6, x_m: 33.25, presag_mm: 52, e_mm_N: 0.388, dropper_length_m: 0.764, k_dropper_kN_m: 264}
          - {point: 7, x_m: 39.00, presag_mm: 41, e_mm_N: 0.345, dropper_length_m: 0.815, k_dropper_kN_m: 247}
          - {point: 8, x_m: 44.75, presag_mm: 24, e_mm_N: 0.273, dropper_length_m: 0.902, k_dropper_kN_m: 223}
          - {point: 9, x_m: 50.50, presag_mm: 0,  e_mm_N: 0.165, dropper_length_m: 1.023, k_dropper_kN_m: 197}
          - {point: S, x_m: 55.0,  presag_mm: 0,  e_mm_N: 0.206, dropper_length_m: null,  k_dropper_kN_m: null}
    notes:
      - "Table A.1: maximum pre-sag at midspan 55 mm; dropper stiffness for tension 'see Table
        A.2', for compression 0."
      - "NOTE: operational practice adjusts support and first dropper to pre-sag 0 by regulating
        the steady arm."
  A.3:
    clause: "A.2.3"
    table: "A.3"
    title: "AC - Stitched catenary overhead contact line model - Geometry and elasticity of droppers"
    span_length_m: 65.0              # Table A.1
    force_N: 200.0                   # (A.2.3)
    uplift_mm: null
    n_contact_wires: 1
    spans:
      - name: null
        left_support: null
        right_support: null
        points:
          - {point: S, x_m: 0.0,    presag_mm: 0, e_mm_N: 0.361, dropper_length_m: null}
          - {point: 1, x_m: 5.000,  presag_mm: 0, e_mm_N: 0.350, dropper_length_m: 1.354}
          - {point: 2, x_m: 14.167, presag_mm: 0, e_mm_N: 0.328, dropper_length_m: 1.352}
          - {point: 3, x_m: 23.333, presag_mm: 0, e_mm_N: 0.388, dropper_length_m: 1.225}
          - {point: 4, x_m: 32.500, presag_mm: 0, e_mm_N: 0.407, dropper_length_m: 1.182}
          - {point: 5, x_m: 41.667, presag_mm: 0, e_mm_N: 0.388, dropper_length_m: 1.225}
          - {point: 6, x_m: 50.833, presag_mm: 0, e_mm_N: 0.328, dropper_length_m: 1.352}
          - {point: 7, x_m: 60.000, presag_mm: 0, e_mm_N: 0.350, dropper_length_m: 1.354}
          - {point: S, x_m: 65.0,   presag_mm: 0, e_mm_N: 0.361, dropper_length_m: null}
    notes:
      - "Table A.1: stitch wire 18 m, pre-sag 0, dropper stiffness for tension 100 000 N/m (not
        tabulated per dropper). Droppers 1 and 7 presumably hang from the stitch wire (Figure A.2
        is not in the text extraction; x = 5 m lies within the 9 m half of the 18 m stitch wire)."
  A.4:
    clause: "A.2.4"
    table: "A.4"
    title: "DC - Simple catenary overhead contact line model - Geometry and elasticity of overhead contact line"
    span_length_m: 56.0              # Table A.1
    force_N: 200.0                   # (A.2.4)
    uplift_mm: null
    n_contact_wires: 2               # twin contact wires, droppers alternate between them
    spans:
      - name: null
        left_support: null
        right_support: null
        points:
          - {point: S,  x_m: 0.00,  cw: null, presag_mm: 0,  e_mm_N: 0.176, dropper_length_m: null}
          - {point: 1,  x_m: 3.50,  cw: 1,    presag_mm: -8, e_mm_N: 0.170, dropper_length_m: 1.422}
          - {point: 2,  x_m: 7.00,  cw: 2,    presag_mm: -6, e_mm_N: 0.209, dropper_length_m: 1.243}
          - {point: 3,  x_m: 12.25, cw: 1,    presag_mm: 3,  e_mm_N: 0.280, dropper_length_m: 1.047}
          - {point: 4,  x_m: 15.75, cw: 2,    presag_mm: 11, e_mm_N: 0.316, dropper_length_m: 0.957}
          - {point: 5,  x_m: 19.25, cw: 1,    presag_mm: 19, e_mm_N: 0.344, dropper_length_m: 0.897}
          - {point: 6,  x_m: 22.75, cw: 2,    presag_mm: 26, e_mm_N: 0.363, dropper_length_m: 0.861}
          - {point: 7,  x_m: 26.25, cw: 1,    presag_mm: 29, e_mm_N: 0.373, dropper_length_m: 0.844}
          - {point: 8,  x_m: 29.75, cw: 2,    presag_mm: 29, e_mm_N: 0.373, dropper_length_m: 0.844}
          - {point: 9,  x_m: 33.25, cw: 1,    presag_mm: 26, e_mm_N: 0.363, dropper_length_m: 0.861}
          - {point: 10, x_m: 36.75, cw: 2,    presag_mm: 19, e_mm_N: 0.344, dropper_length_m: 0.897}
          - {point: 11, x_m: 40.25, cw: 1,    presag_mm: 11, e_mm_N: 0.316, dropper_length_m: 0.957}
          - {point: 12, x_m: 43.75, cw: 2,    presag_mm: 3,  e_mm_N: 0.280, dropper_length_m: 1.047}
          - {point: 13, x_m: 49.00, cw: 1,    presag_mm: -6, e_mm_N: 0.209, dropper_length_m: 1.243}
          - {point: 14, x_m: 52.50, cw: 2,    presag_mm: -8, e_mm_N: 0.170, dropper_length_m: 1.422}
          - {point: S,  x_m: 56.00, cw: null, presag_mm: 0,  e_mm_N: 0.176, dropper_length_m: null}
    notes:
      - "Printed as 'sag [mm]'. Negative values (-8, -6 at droppers 1, 2, 13, 14) mean the
        contact wire is above its support height there."
      - "A.2.4 text: 'sinusoidal pre-sag with a value of 32 mm at mid-span' (Table A.1: 32 mm);
        no dropper sits at mid-span (28 m) - the largest tabulated value is 29 mm."
      - "CW column: support cells are blank (each wire has its own steady arm); the support
        elasticity 0.176 mm/N is not attributed to a wire."
      - "Dropper length cells at the supports are blank in the source (recorded as null)."
  B.46:
    clause: "B.2.4"
    table: "B.46"
    title: "Dropper length and system elasticity"
    span_length_m: 62.98             # B.2.4: "Each span ... is 62,98 m long"
    force_N: null
    uplift_mm: 100.0                 # "measured at each support and dropper position applying an uplift of 100 mm"
    n_contact_wires: 1
    # presag_mm is not given in B.46 (null).  "Position inside of span" is common to both spans.
    spans:
      - name: S14
        left_support: M15
        right_support: M16
        points:
          - {point: S, x_m: 0.0,   presag_mm: null, e_mm_N: 0.299, dropper_length_m: null}
          - {point: 1, x_m: 5.00,  presag_mm: null, e_mm_N: 0.308, dropper_length_m: 1.418}
          - {point: 2, x_m: 13.83, presag_mm: null, e_mm_N: 0.357, dropper_length_m: 1.419}
          - {point: 3, x_m: 22.66, presag_mm: null, e_mm_N: 0.358, dropper_length_m: 1.292}
          - {point: 4, x_m: 31.49, presag_mm: null, e_mm_N: 0.374, dropper_length_m: 1.244}
          - {point: 5, x_m: 40.32, presag_mm: null, e_mm_N: 0.358, dropper_length_m: 1.277}
          - {point: 6, x_m: 49.15, presag_mm: null, e_mm_N: 0.346, dropper_length_m: 1.389}
          - {point: 7, x_m: 57.98, presag_mm: null, e_mm_N: 0.323, dropper_length_m: 1.377}
          - {point: S, x_m: 62.98, presag_mm: null, e_mm_N: 0.346, dropper_length_m: null}
      - name: S15
        left_support: M16
        right_support: M17
        points:
          - {point: S, x_m: 0.0,   presag_mm: null, e_mm_N: 0.346, dropper_length_m: null}
          - {point: 1, x_m: 5.00,  presag_mm: null, e_mm_N: 0.328, dropper_length_m: 1.373}
          - {point: 2, x_m: 13.83, presag_mm: null, e_mm_N: 0.364, dropper_length_m: 1.380}
          - {point: 3, x_m: 22.66, presag_mm: null, e_mm_N: 0.355, dropper_length_m: 1.262}
          - {point: 4, x_m: 31.49, presag_mm: null, e_mm_N: 0.367, dropper_length_m: 1.225}
          - {point: 5, x_m: 40.32, presag_mm: null, e_mm_N: 0.349, dropper_length_m: 1.266}
          - {point: 6, x_m: 49.15, presag_mm: null, e_mm_N: 0.353, dropper_length_m: 1.388}
          - {point: 7, x_m: 57.98, presag_mm: null, e_mm_N: 0.294, dropper_length_m: 1.381}
          - {point: S, x_m: 62.98, presag_mm: null, e_mm_N: 0.289, dropper_length_m: null}
    notes:
      - "Elasticity is measured with a 100 mm uplift, not a fixed force; dropper lengths come
        from an independent design software (B.2.4)."
      - "Support M16 is printed twice (end of S14 row, start of S15 row), both 0.346 mm/N."
      - "Dropper 1 and 7 hang from the 18 m stitch wires; droppers 2-6 from the messenger (B.2.4)."
      - "Table B.43 (garbled in the extraction) gives CWH 5,3 m at these droppers. Its row that
        the extraction labels S16 equals the B.46 S15 lengths exactly; its row labelled S14
        (1,475 1,479 1,350 1,302 1,333 1,444 1,427) is 50-60 mm longer than B.46 S14. B.46 is
        transcribed as printed; B.43 is not reconciled here."

# ---------------------------------------------------------------------------------------------
# Clause A.4, Tables A.6, A.7, A.8 - ranges of results from the reference models
# ---------------------------------------------------------------------------------------------
# Quantity keys (each [lower, upper]):
#   mean_force_N               F_m [N]
#   sigma_N                    σ [N]                                  (a: time domain)
#   sigma_0_5Hz_N              σ (0 Hz to 5 Hz) [N]                   (b: FFT)
#   sigma_5_20Hz_N             σ (5 Hz to 20 Hz) [N]                  (b: FFT)
#   max_force_N                actual maximum of contact force [N]    (a: time domain)
#   min_force_N                actual minimum of contact force [N]    (a: time domain)
#   contact_point_range_mm     range of vertical position of the point of contact [mm]
#   max_uplift_support_mm      maximum uplift at support [mm]
#   contact_loss_pct           percentage of contact loss [%]  (printed "0" -> [0, 0])
# Pantograph 1 is the leading pantograph, 2 the trailing one (A.4 NOTE 2).
reference_ranges:
  footnotes:
    a: {text: "Analysed in time domain.", domain: time}
    b: {text: "Analysed in frequency domain by FFT.", domain: fft}
  quantity_footnotes:
    sigma_N: a
    sigma_0_5Hz_N: b
    sigma_5_20Hz_N: b
    max_force_N: a
    min_force_N: a
  tables:
    A.6:
      clause: "A.4"
      table: "A.6"
      title: "Ranges of results from reference model AC simple"
      combinations:
        1:
          speed_kmh: 275
          pantograph_distance_m: 200
          pantographs:
            1: {mean_force_N: [141.5, 146.5], sigma_N: [31.9, 34.8], sigma_0_5Hz_N: [26.4, 28.9],
                sigma_5_20Hz_N: [16.2, 22.4], max_force_N: [219, 244], min_force_N: [71, 86],
                contact_point_range_mm: [38, 49], max_uplift_support_mm: [39, 48],
                contact_loss_pct: [0, 0]}
            2: {mean_force_N: [141.5, 146.5], sigma_N: [50.0, 54.5], sigma_0_5Hz_N: [41.2, 45.4],
                sigma_5_20Hz_N: [25.2, 34.7], max_force_N: [241, 290], min_force_N: [14, 50],
                contact_point_range_mm: [53, 70], max_uplift_support_mm: [45, 54],
                contact_loss_pct: [0, 0]}
        2:
          speed_kmh: 320
          pantograph_distance_m: 200
          pantographs:
            1: {mean_force_N: [166.5, 171.5], sigma_N: [49.5, 62.9], sigma_0_5Hz_N: [38.7, 44.4],
                sigma_5_20Hz_N: [29.0, 46.2], max_force_N: [295, 343], min_force_N: [55, 82],
                contact_point_range_mm: [39, 51], max_uplift_support_mm: [57, 64],
                contact_loss_pct: [0, 0]}
            2: {mean_force_N: [166.5, 171.5], sigma_N: [30.2, 43.8], sigma_0_5Hz_N: [14.3, 23.3],
                sigma_5_20Hz_N: [26.7, 38.2], max_force_N: [252, 317], min_force_N: [21, 86],
                contact_point_range_mm: [18, 35], max_uplift_support_mm: [50, 61],
                contact_loss_pct: [0, 0]}
      notes:
        - "F_m is printed once per combination, spanning both pantograph columns; it is
          recorded for each pantograph."
        - "NOTE 1 (A.4): A.6 values come from independent simulation tools, hence wider ranges."
    A.7:
      clause: "A.4"
      table: "A.7"
      title: "Ranges of results from reference model AC stitched"
      combinations:
        3:
          speed_kmh: 275
          pantograph_distance_m: 200
          pantographs:
            1: {mean_force_N: [143, 144], sigma_N: [20.2, 24.7], sigma_0_5Hz_N: [11.7, 15.2],
                sigma_5_20Hz_N: [16.5, 19.0], max_force_N: [185, 199], min_force_N: [92, 102],
                contact_point_range_mm: [18, 25], max_uplift_support_mm: [55, 79],
                contact_loss_pct: [0, 0]}
            2: {mean_force_N: [142, 144], sigma_N: [24.4, 36.2], sigma_0_5Hz_N: [17.0, 18.2],
                sigma_5_20Hz_N: [16.4, 27.4], max_force_N: [203, 252], min_force_N: [56, 88],
                contact_point_range_mm: [26, 36], max_uplift_support_mm: [51, 79],
                contact_loss_pct: [0, 0]}
        4:
          speed_kmh: 320
          pantograph_distance_m: 200
          pantographs:
            1: {mean_force_N: [169, 169], sigma_N: [20.5, 24.7], sigma_0_5Hz_N: [11.8, 13.3],
                sigma_5_20Hz_N: [15.2, 20.9], max_force_N: [210, 232], min_force_N: [105, 128],
                contact_point_range_mm: [13, 23], max_uplift_support_mm: [74, 95],
                contact_loss_pct: [0, 0]}
            2: {mean_force_N: [169, 169], sigma_N: [30.4, 38.3], sigma_0_5Hz_N: [20.4, 24.2],
                sigma_5_20Hz_N: [21.5, 29.8], max_force_N: [239, 255], min_force_N: [43, 78],
                contact_point_range_mm: [38, 63], max_uplift_support_mm: [69, 95],
                contact_loss_pct: [0, 0]}
      notes:
        - "Combination 4 F_m is printed as a single value '169' for each pantograph (no range);
          recorded as [169, 169]. A tool check of F_m for id 4 then needs its own tolerance
          (e.g. Table 2's ±2,5 N) - the table gives none."
    A.8:
      clause: "A.4"
      table: "A.8"
      title: "Ranges of results from reference model DC simple"
      combinations:
        5:
          speed_kmh: 200
          pantograph_distance_m: 200
          pantographs:
            1: {mean_force_N: [149, 150], sigma_N: [28.0, 33.3], sigma_0_5Hz_N: [22.4, 27.8],
                sigma_5_20Hz_N: [15.5, 22.7], max_force_N: [232, 255], min_force_N: [46, 88],
                contact_point_range_mm: [31, 45], max_uplift_support_mm: [35, 52],
                contact_loss_pct: [0, 0]}
            2: {mean_force_N: [149, 150], sigma_N: [35.4, 45.3], sigma_0_5Hz_N: [21.0, 34.2],
                sigma_5_20Hz_N: [24.5, 31.3], max_force_N: [228, 307], min_force_N: [34, 52],
                contact_point_range_mm: [24, 69], max_uplift_support_mm: [35, 53],
                contact_loss_pct: [0, 0]}
      notes: []

# ---------------------------------------------------------------------------------------------
# Tables B.40, B.47 - measurement results from line tests (for validation, Clause 10)
# ---------------------------------------------------------------------------------------------
# Each quantity: values (one per pantograph, leading first), unit, footnotes (letters as
# printed), label (row text). The loader derives the analysis domain (footnote a: time, b: fft,
# none: not stated) and used_for_validation (false where footnote c applies) from `footnotes`.
line_tests:
  footnotes:
    a: {text: "Analysed in time domain.", domain: time}
    b: {text: "Analysed in frequency domain by FFT.", domain: fft}
    c: {text: "Values not used for validation.", used_for_validation: false}
  tables:
    B.40:
      clause: "B.1.3"
      table: "B.40"
      title: "Measurement result from line test"
      ocl: "B.1 simple AC high speed OCL"
      speed_kmh: 300
      n_pantographs: 1
      pantograph_distance_m: null
      filter: {order: 6, cutoff_Hz: 20.0, standard: "IEC 62846"}
      quantities:
        mean_force_N:    {values: [182],  unit: "N",   footnotes: [],       label: "F_m [N]"}
        sigma_N:         {values: [48.0], unit: "N",   footnotes: [a],      label: "σ [N] (including low pass filter 20 Hz)"}
        sigma_0_5Hz_N:   {values: [32.2], unit: "N",   footnotes: [b],      label: "σ (0 Hz to 5 Hz) [N]"}
        sigma_5_20Hz_N:  {values: [36.5], unit: "N",   footnotes: [b],      label: "σ (5 Hz to 20 Hz) [N]"}
        sigma_0_20Hz_N:  {values: [48.7], unit: "N",   footnotes: [b],      label: "σ (0 Hz to 20 Hz) [N]"}
        max_force_N:     {values: [345],  unit: "N",   footnotes: [a, c],   label: "Actual maximum of contact force [N]"}
        min_force_N:     {values: [52],   unit: "N",   footnotes: [a, c],   label: "Actual minimum of contact force [N]"}
        contact_loss_pct: {values: [0],   unit: "%", footnotes: [c],      label: "Percentage of contact loss [%]"}
        max_uplift_mm:   {values: [88],   unit: "mm",  footnotes: [],       label: "Max. uplift [mm]"}
      notes:
        - "One pantograph (B.1.1.2); Table B.39 also gives F_m = 182 N at 300 km/h."
        - "'Max. uplift' does not name the support(s); analysis section 1 113,5 m (B.1.1.2)."
    B.47:
      clause: "B.2.5"
      table: "B.47"
      title: "Measurement result from line test"
      ocl: "B.2 stitched AC high speed OCL"
      speed_kmh: 302
      n_pantographs: 2
      pantograph_distance_m: 192
      filter: {order: 6, cutoff_Hz: 20.0, standard: "EN 50317"}
      quantities:
        mean_force_N:     {values: [143.0, 161.0], unit: "N",   footnotes: [],     label: "F_m [N]"}
        sigma_N:          {values: [27.0, 32.6],   unit: "N",   footnotes: [a],    label: "σ [N] (incl. low pass filter 20 Hz)"}
        sigma_0_5Hz_N:    {values: [19.8, 22.7],   unit: "N",   footnotes: [b],    label: "σ (0 Hz to 5 Hz) [N]"}
        sigma_5_20Hz_N:   {values: [17.3, 22.0],   unit: "N",   footnotes: [b],    label: "σ (5 Hz to 20 Hz) [N]"}
        sigma_0_20Hz_N:   {values: [26.3, 31.6],   unit: "N",   footnotes: [b],    label: "σ (0 Hz to 20 Hz) [N]"}
        max_force_N:      {values: [230.0, 254.0], unit: "N",   footnotes: [a, c], label: "Actual maximum of contact force [N]"}
        min_force_N:      {values: [27.0, 42.0],   unit: "N",   footnotes: [a, c], label: "Actual minimum of contact force [N]"}
        uplift_M13_mm:    {values: [47.0, 49.0],   unit: "mm",  footnotes: [],     label: "Uplift at support M13 [mm]"}
        uplift_M14_mm:    {values: [52.0, 56.0],   unit: "mm",  footnotes: [],     label: "Uplift at support M14 [mm]"}
        contact_loss_pct: {values: [0.0, 0.0],     unit: "%", footnotes: [c],    label: "Percentage of contact loss [%]"}
      notes:
        - "Pantograph 1 leading, 2 trailing; Table B.45 gives F_m 143,00 N (leading) and
          161,00 N (trailing) at 302 km/h."
        - "Uplift at M13 and M14 measured with stationary uplift equipment according to
          EN 50317 (B.2.5)."
        - "B.2.5 says the test is 'according to EN 50317' while B.1.3 says 'IEC 62846'."
