"""Typed access to the standards' numbers, shipped as YAML package data with their clause or
table reference (``en50318_2018.yaml``, ``en50367.yaml``). Nothing here hard-codes a value from
a standard; the only computations are rules the standard states in words.

- :mod:`~ocl_sim.standards.source`: reading the YAML (cached) and the dataclass reader;
- :mod:`~ocl_sim.standards.static_tables`: Table 1 (7.3) and Tables A.2-A.4, B.46;
- :mod:`~ocl_sim.standards.dynamic_tables`: Table 2 (10.2) and Tables A.6-A.8;
- :mod:`~ocl_sim.standards.reference_model`: Table 3 (11.3) and Rayleigh damping (A.2.1);
- :mod:`~ocl_sim.standards.analysis`: analysis settings (7.2, 9.2, 11.3, A.4), limits of
  validation (10.3);
- :mod:`~ocl_sim.standards.line_tests`: Tables B.40, B.47 (Annex B);
- :mod:`~ocl_sim.standards.en50367`: EN 50367 acceptance values (informative).

Clause and table numbers are those of the IEC 63453 FDIS text the transcription was made from.
"""
