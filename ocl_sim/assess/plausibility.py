"""Physical plausibility of a scenario before it runs, and of its results after (issue 13).

Three kinds of rule, each derived below from the physics of the model or from the standard
(IEC 63453 / EN 50318:2018, cited by clause), none from a measured result:

* **Errors** (:func:`plausibility_problems`; run by :func:`ocl_sim.assess.inputs.validate_document`,
  so by ``ocl validate`` and before every run; exit status 2 with ``file:line:col: field:``):
  cases that cannot give a meaningful result — a speed at or above the contact wire's wave speed
  (:func:`speed_problems`), a time step that cannot carry the 0–20 Hz range, the filter or the
  speed (:func:`time_step_problems`), a contact force beyond the small-slope model of the wires
  or not positive (:func:`contact_force_problems`), a model whose memory estimate exceeds the
  machine's (:func:`memory_problems`).
* **Advisories** (:func:`plan_advisories`; added by :func:`ocl_sim.run.pipeline.plan_run` to
  ``RunPlan.advisories``, hence the ``note:`` lines of ``ocl run``, ``summary.json``
  ``run.advisories`` and the report): cases that run but are doubtful — v/c above 0.7
  (:func:`speed_advisories`), an estimated uplift above the system height
  (:func:`uplift_advisories`), droppers much softer than the wires they join
  (:func:`dropper_stiffness_advisories`).
* **Result sanity** (:func:`result_sanity_reasons`; used by
  :func:`ocl_sim.run.pipeline.build_summary`): results outside what the model can represent — an
  uplift at a support larger than the system height there, or contact lost for longer than the
  clause-9 statistics can describe. Such a run's verdict is ``"untrustworthy"``, never
  ``"pass"`` (exit status 3, :attr:`ocl_sim.run.pipeline.RunResult.exit_code`).

Every function is plain: scenario (and model or results) in, lines out. Units are in the names.
"""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from ocl_sim.model.characteristics import (
    KMH_TO_M_S,
    RECOMMENDED_SPEED_FRACTION,
    scenario_wave_characteristics,
    wave_speed_m_s,
)
from ocl_sim.spec.loader import Loc
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "BYTES_BASE",
    "BYTES_PER_DOF",
    "COLUMN_CACHE_SLOTS",
    "CONTACT_LOSS_BOUND_PCT",
    "DROPPER_ELASTICITY_TOLERANCE",
    "ERROR_TRAVEL_PER_STEP_BAYS",
    "FORCE_LINEARISATION_TOLERANCE",
    "FREQUENCY_OF_INTEREST_HZ",
    "MAX_WIRE_SLOPE",
    "MemoryEstimate",
    "contact_force_problems",
    "dropper_stiffness_advisories",
    "dropper_stiffness_min_N_m",
    "estimated_uplift_m",
    "holding_points_spacing_m",
    "machine_memory_bytes",
    "memory_estimate",
    "memory_problems",
    "plan_advisories",
    "plausibility_problems",
    "result_sanity_reasons",
    "speed_advisories",
    "speed_problems",
    "system_heights_m",
    "target_forces_N",
    "time_step_problems",
    "uplift_advisories",
]

Problem = tuple[Loc, str]

#: Top of the frequency range of interest [Hz] (9.2, 11.3): the bands 0–5, 5–20 and 0–20 Hz are
#: always in ``summary.json`` (``ocl_sim.run.pipeline.STANDARD_BANDS_HZ``).
FREQUENCY_OF_INTEREST_HZ = 20.0
#: Travel of the contact point per time step above which a run is refused [shortest dropper
#: bays]: beyond one bay the pantograph can pass a dropper between steps. Every element is at
#: most a bay long, so it lies above the advisory of
#: :func:`ocl_sim.run.pipeline.discretisation_advisories` (half an element).
ERROR_TRAVEL_PER_STEP_BAYS = 1.0
#: Relative error of the small-slope vertical force of a wire above which a contact force is
#: refused [-]: Table 2's tolerance on σ (±20 %), the loosest on a force.
FORCE_LINEARISATION_TOLERANCE = 0.20
#: Largest slope of the contact wire beside the contact point, ``√((1 + tol)² − 1)`` [-] (0.663).
MAX_WIRE_SLOPE = math.sqrt((1.0 + FORCE_LINEARISATION_TOLERANCE) ** 2 - 1.0)
#: Relative increase of the local elasticity by a dropper's own stretch above which the dropper
#: gets an advisory [-]: Table 1's accuracy of a simulated elasticity (± 10 %).
DROPPER_ELASTICITY_TOLERANCE = 0.10
#: Contact loss above which a run's results are untrustworthy [%]: ``100·Φ(−1)`` = 15.87 %, the
#: share a normally distributed force spends below ``F_m − σ`` (see :func:`result_sanity_reasons`).
CONTACT_LOSS_BOUND_PCT = 100.0 * 0.5 * math.erfc(1.0 / math.sqrt(2.0))
#: Memory of the interpreter with the tool's libraries loaded, before any model [bytes]
#: (``benchmarks/``: 130–190 MB with the report's libraries).
BYTES_BASE = 150 * 2**20
#: Memory per degree of freedom of the model [bytes]: compiled model and equilibrium
#: (0.75 kB/DOF measured up to 440 000 DOFs) plus the solver's matrices, banded factors and
#: state vectors (≈ 0.5–0.8 kB/DOF; 1.2 kB/DOF measured in all for a 21 000-DOF line).
BYTES_PER_DOF = 1500
#: Slots of the dynamic solver's column cache (``ColumnCache(factor, capacity=4096)`` in
#: :func:`ocl_sim.solve.dynamic.simulate`); each slot holds one column of ``A⁻¹`` on its window,
#: or the whole column once one window is wider than a slot (:mod:`ocl_sim.solve.banded`).
COLUMN_CACHE_SLOTS = 4096
#: Width of a slot in units of the half-bandwidth + 1 (``2 × 16 (kd + 1)``, ``ColumnCache``).
_SLOT_BANDWIDTHS = 32
#: ``kd + 1`` per wire at one chainage (measured 6–8 for two wires; the larger, so that the
#: estimate predicts full-width columns only where they surely happen).
_BANDWIDTH_PER_WIRE = 4
#: Extra nodes per key position (support, dropper) beside the regular ones: the key itself and
#: the boundary-layer nodes either side (:func:`ocl_sim.model.mesh.node_chainages`; 2.4 measured
#: on the Annex A lines at 0.5 m).
_NODES_PER_KEY = 2
#: Simulated time after the rearmost pantograph left the section (``pipeline.TAIL_S``) [s].
_TAIL_S = 0.25
_BYTES_PER_GIB = 2.0**30


# -- small helpers on the scenario --------------------------------------------------------------
def _speed_m_s(sc: Scenario) -> float:
    return float(sc.operation.speed_kmh) * KMH_TO_M_S


def _contact_wave_speed_m_s(sc: Scenario) -> float:
    cw = sc.catenary.wires.contact
    return wave_speed_m_s(cw.tension_N, cw.mass_per_length_kg_m)


def target_forces_N(sc: Scenario) -> list[float]:
    """Mean contact force of each pantograph at the scenario speed [N] (Table 3 or the law).

    As :func:`ocl_sim.run.pipeline.target_mean_forces_N`: the given mean, or
    ``static_force_N + coefficient_N_h2_km2 · v²`` (v in km/h).
    """
    v = float(sc.operation.speed_kmh)
    out = []
    for p in sc.operation.train:
        f = p.force
        if f.kind == "mean":
            out.append(float(f.mean_contact_force_N))
        else:
            out.append(float(f.static_force_N + f.coefficient_N_h2_km2 * v * v))
    return out


def _span_lengths_m(sc: Scenario) -> list[float]:
    cat = sc.catenary
    if cat.uniform is not None:
        return [float(cat.uniform.span_length_m)]
    return [float(s.length_m) for tl in cat.tension_lengths or [] for s in tl.spans]


def system_heights_m(sc: Scenario) -> list[float]:
    """System height (encumbrance) at every intermediate support [m].

    Messenger minus contact-wire height: ``uniform.encumbrance_m`` on a uniform line (Table
    A.1), else ``mw_height_m − cw_height_m`` of each support between the anchors (Tables
    B.8–B.10; at an anchor both wires may end at one point, annexB2).
    """
    cat = sc.catenary
    if cat.uniform is not None:
        return [float(cat.uniform.encumbrance_m)]
    return [
        float(s.mw_height_m - s.cw_height_m)
        for tl in cat.tension_lengths or []
        for s in tl.supports[1:-1]
    ]


def _table_positions_m(table) -> list[float]:
    if table.positions_m is not None:
        return [float(x) for x in table.positions_m]
    out, x = [], 0.0
    for s in table.spacings_m[:-1]:
        x += float(s)
        out.append(x)
    return out


def holding_points_spacing_m(sc: Scenario) -> float:
    """Shortest distance between consecutive droppers or supports along the line [m].

    Per span: its supports and the droppers of its table (a span without droppers: its length).
    Stitch-wire clamps are not counted (they hold the messenger, not the contact wire).
    """
    cat = sc.catenary
    if cat.uniform is not None:
        spans = [(float(cat.uniform.span_length_m), cat.uniform.droppers)]
    else:
        spans = [
            (float(s.length_m), cat.dropper_tables.get(s.droppers or ""))
            for tl in cat.tension_lengths or []
            for s in tl.spans
        ]
    best = math.inf
    for length, table in spans:
        xs = [0.0] + (_table_positions_m(table) if table is not None else []) + [length]
        best = min([best] + [b - a for a, b in zip(xs, xs[1:], strict=False) if b > a])
    return best


# -- errors ---------------------------------------------------------------------------------------
def speed_problems(sc: Scenario) -> list[Problem]:
    """A speed at or above the wave speed of the contact wire (3.24, 10.3.4).

    Derivation: a force moving at ``v`` along a string of tension ``T`` and mass ``m′`` lifts it
    by ``y ∝ F/(m′(c² − v²))`` with ``c = √(T/m′)`` (Kiessling et al., quoted in ``002_…``
    eq. 3.8): the steady response grows without bound as ``v → c`` and above ``c`` the load
    outruns every wave it sends, so the wire ahead of the pantograph is at rest when it
    arrives (a "supersonic" passage): there is no interaction left to validate. The standard
    measures speeds against this wave speed (3.24; 10.3.4: validation speed + 5 % of it).

    Returns
    -------
    list of (location, message)
        At ``operation.speed_kmh`` where ``v ≥ c``.
    """
    v = _speed_m_s(sc)
    c = _contact_wave_speed_m_s(sc)
    if v < c:
        return []
    cw = sc.catenary.wires.contact
    return [
        (
            ("operation", "speed_kmh"),
            f"{sc.operation.speed_kmh:g} km/h is at or above the contact wire's wave speed "
            f"c = sqrt(T/m') = sqrt({cw.tension_N:g} N / {cw.mass_per_length_kg_m:g} kg/m) = "
            f"{c / KMH_TO_M_S:.1f} km/h (v/c = {v / c:.3f}; clauses 3.24, 10.3.4): the wire "
            f"cannot carry the passage, expected a speed below {c / KMH_TO_M_S:.1f} km/h "
            f"(advised at most {RECOMMENDED_SPEED_FRACTION:g} c = "
            f"{RECOMMENDED_SPEED_FRACTION * c / KMH_TO_M_S:.0f} km/h) or a higher contact-wire "
            "tension",
        )
    ]


def time_step_problems(sc: Scenario) -> list[Problem]:
    """A time step that cannot carry the frequency range, the filter or the speed (5.1, 9.1, 9.2).

    Derivation: the results are sampled at the time step ``Δt``; nothing above the Nyquist
    frequency ``f_N = 1/(2Δt)`` exists in them.

    a. The frequency range of interest is 0–20 Hz (9.2, 11.3) and ``summary.json`` always holds
       the σ of 0–5, 5–20 and 0–20 Hz: ``f_N`` must exceed 20 Hz (``Δt < 25 ms``).
    b. The low-pass filter of 9.1 needs its cut-off below ``f_N``
       (:func:`ocl_sim.post.filters.butterworth_sos` refuses it otherwise, after the run).
    c. Each band of ``analysis.bands`` must end at or below ``f_N`` (its σ by FFT would
       silently miss the part above).
    d. The contact point travels ``v·Δt`` per step. Beyond the shortest distance ``s_min``
       between two consecutive points that hold the contact wire (droppers and supports,
       :func:`holding_points_spacing_m`) the pantograph can pass a whole dropper bay between
       two steps: the line's structure, whose passing is what excites the interaction (the
       dropper- and span-passing frequencies ``v/s``), is not sampled in the moving frame and
       the speed cannot be carried. Every element of the mesh is at most that long (droppers
       and supports are nodes), so the load then also skips whole elements: the rule lies above
       the advisory of :func:`ocl_sim.run.pipeline.discretisation_advisories` (half an element
       per step), whatever the mesh. (A rule in elements, ``v·Δt > l_e``, would refuse a fine
       mesh at the default step — 0.05 m at 1 ms and 320 km/h travels 1.8 elements — where the
       time step, not the mesh, limits the resolution; the advisory covers that.)

    Returns
    -------
    list of (location, message)
        At ``solver.time_step_s``, ``analysis.filter.cutoff_Hz`` or ``analysis.bands[i].high_Hz``.
    """
    dt = float(sc.solver.time_step_s)
    f_n = 0.5 / dt
    out: list[Problem] = []
    if f_n <= FREQUENCY_OF_INTEREST_HZ:
        out.append(
            (
                ("solver", "time_step_s"),
                f"time step {dt:g} s samples up to its Nyquist frequency 1/(2 dt) = {f_n:.3g} Hz, "
                f"not the frequency range of interest 0-{FREQUENCY_OF_INTEREST_HZ:g} Hz "
                "(clauses 9.2, 11.3), expected solver.time_step_s below "
                f"{0.5 / FREQUENCY_OF_INTEREST_HZ:g} s (the default is 0.001 s)",
            )
        )
    fc = float(sc.analysis.filter.cutoff_Hz)
    if fc >= f_n:
        out.append(
            (
                ("analysis", "filter", "cutoff_Hz"),
                f"cut-off {fc:g} Hz is not below the Nyquist frequency 1/(2 dt) = {f_n:.3g} Hz of "
                f"solver.time_step_s {dt:g} s: the filter of clause 9.1 cannot be applied, "
                f"expected a cut-off below {f_n:.3g} Hz or a time step below {0.5 / fc:.3g} s",
            )
        )
    for i, band in enumerate(sc.analysis.bands):
        if band.high_Hz > f_n:
            out.append(
                (
                    ("analysis", "bands", i, "high_Hz"),
                    f"band {band.low_Hz:g}-{band.high_Hz:g} Hz reaches above the Nyquist frequency "
                    f"1/(2 dt) = {f_n:.3g} Hz of solver.time_step_s {dt:g} s, expected it to end "
                    f"at or below {f_n:.3g} Hz",
                )
            )
    v = _speed_m_s(sc)
    s_min = holding_points_spacing_m(sc)
    travel = v * dt
    if travel > ERROR_TRAVEL_PER_STEP_BAYS * s_min:
        out.append(
            (
                ("solver", "time_step_s"),
                f"at {sc.operation.speed_kmh:g} km/h the contact point travels {travel:.3g} m per "
                f"time step of {dt:g} s, more than the shortest dropper bay of the line "
                f"({s_min:.3g} m between droppers or supports): the pantograph passes whole bays "
                "between two steps and the speed is not resolved (clause 5.1), expected "
                f"solver.time_step_s <= {ERROR_TRAVEL_PER_STEP_BAYS * s_min / v:.3g} s (advised: "
                "at most half an element per step, ocl run notes it)",
            )
        )
    return out


def contact_force_problems(sc: Scenario) -> list[Problem]:
    """Contact forces that are not positive or beyond the small-slope model of the wires (A.2.1).

    Derivation: the model's wires are strings (with bending) about their equilibrium with
    constant tension and small slopes (A.2.1; :mod:`ocl_sim.model.model`): the vertical force
    a wire of tension ``T`` exerts through a kink of slope ``s`` on each side is taken as
    ``2T·s`` where the true force is ``2T·s/√(1 + s²)``. A contact force ``F`` lifts the
    contact wire(s) against at least their own tension, so the slope beside the contact point is
    at least ``s = F/(2 n T_cw)`` (``n`` contact wires, droppers slack: the messenger no longer
    helps). The model's force is then too large by ``√(1 + s²) − 1``; above
    :data:`FORCE_LINEARISATION_TOLERANCE` (20 %, Table 2's tolerance on σ) no result can meet
    the standard's accuracy: ``F > 2 n T_cw · √(1.2² − 1)`` = ``1.33 n T_cw`` is refused (29 kN
    on the Annex A AC lines, where Table 3 asks for 143–169 N).

    A mean force of zero or below (an aerodynamic law whose coefficient is negative enough at the
    scenario's speed) leaves the pantograph without contact: refused too.

    Returns
    -------
    list of (location, message)
        At ``operation.train[i].force`` (its ``mean_contact_force_N`` where given).
    """
    cw = sc.catenary.wires.contact
    limit = 2.0 * cw.count * cw.tension_N * MAX_WIRE_SLOPE
    out: list[Problem] = []
    for i, (p, f) in enumerate(zip(sc.operation.train, target_forces_N(sc), strict=True)):
        loc: Loc = ("operation", "train", i, "force")
        if p.force.kind == "mean":
            loc = (*loc, "mean_contact_force_N")
        if f <= 0.0:
            out.append(
                (
                    loc,
                    f"pantograph {i + 1}: mean contact force {f:.4g} N at "
                    f"{sc.operation.speed_kmh:g} km/h (static force + coefficient * v^2), "
                    "expected a positive force",
                )
            )
        elif f > limit:
            slope = f / (2.0 * cw.count * cw.tension_N)
            out.append(
                (
                    loc,
                    f"pantograph {i + 1}: mean contact force {f:.4g} N kinks the contact wire "
                    f"({cw.count} x {cw.tension_N:g} N) to a slope of at least {slope:.2f} beside "
                    f"the contact point, where the model's small-slope wires (A.2.1) overstate its "
                    f"force by {100 * (math.hypot(1.0, slope) - 1):.0f} % (more than Table 2's "
                    f"20 %), expected at most {limit:.0f} N",
                )
            )
    return out


@dataclass(frozen=True)
class MemoryEstimate:
    """What a run of a scenario needs in memory (:func:`memory_estimate`).

    Attributes
    ----------
    line_length_m
        Length of the line (first to last support) [m].
    n_dof
        Estimated degrees of freedom of the model.
    n_steps
        Estimated time steps of one passage.
    full_width_columns
        Whether the dynamic solver's column windows are predicted wider than its cache slots
        (then every slot holds a whole column).
    dof_bytes, column_bytes, step_bytes
        The three parts [bytes]: per DOF, the column cache, the recorded time histories.
    total_bytes
        Their sum with :data:`BYTES_BASE` [bytes].
    """

    line_length_m: float
    n_dof: int
    n_steps: int
    full_width_columns: bool
    dof_bytes: float
    column_bytes: float
    step_bytes: float
    total_bytes: float

    def text(self) -> str:
        """The estimate and its parts in one line (GiB)."""
        g = _BYTES_PER_GIB
        cols = "whole columns" if self.full_width_columns else "windowed columns"
        return (
            f"about {self.total_bytes / g:.1f} GiB: {self.n_dof:,} DOFs on "
            f"{self.line_length_m / 1e3:.3g} km of line ({self.dof_bytes / g:.1f} GiB), the "
            f"solver's column cache ({cols}, {self.column_bytes / g:.1f} GiB) and "
            f"{self.n_steps:,} time steps of histories ({self.step_bytes / g:.1f} GiB)"
        )


def _section_end_m(sc: Scenario, lo: float, hi: float) -> float:
    sec = sc.analysis.section
    cat = sc.catenary
    if sec.kind == "chainage":
        return min(max(float(sec.end_m), lo), hi)
    if sec.kind == "middle_spans":
        if cat.uniform is None:
            return hi
        n, k = cat.uniform.n_spans, min(sec.n_spans, cat.uniform.n_spans)
        return lo + ((n - k) // 2 + k) * float(cat.uniform.span_length_m)
    for tl in cat.tension_lengths or []:
        if tl.name == sec.end.tension_length and 1 <= sec.end.support <= len(tl.supports):
            return float(tl.supports[sec.end.support - 1].x_m)
    return hi


def _first_span_m(sc: Scenario, lo: float) -> float:
    cat = sc.catenary
    if cat.uniform is not None:
        return float(cat.uniform.span_length_m)
    for tl in cat.tension_lengths or []:
        if abs(tl.supports[0].x_m - lo) < 1e-6:
            return float(tl.spans[0].length_m)
    return max(_span_lengths_m(sc), default=0.0)


def _droppers_of(table) -> int:
    if table is None:
        return 0
    if table.positions_m is not None:
        return len(table.positions_m)
    return max(len(table.spacings_m) - 1, 0)


def memory_estimate(sc: Scenario) -> MemoryEstimate:
    """Memory of one run, from the scenario alone (no model is built).

    Derivation (the parts that grow; :mod:`ocl_sim.solve.banded`, :mod:`ocl_sim.solve.dynamic`,
    ``benchmarks/bench_solver.py``):

    * **DOFs**: every wire (contact wires, messenger, stitch wires) has a node at least every
      ``solver.element_length_m`` plus about :data:`_NODES_PER_KEY` more at each support and
      dropper (:func:`ocl_sim.model.mesh.node_chainages`), two DOFs (``w``, ``θ``) a node.
      :data:`BYTES_PER_DOF` each: the compiled model and its equilibrium, the solver's sparse
      matrices, banded factors, the static start's cache of 64 whole columns (512 B/DOF) and
      the state vectors.
    * **Column cache**: :data:`COLUMN_CACHE_SLOTS` slots of ``32 (kd + 1)`` entries (``kd`` the
      half-bandwidth, ≈ 4 per wire); where one column of the effective matrix
      ``A = M/(βΔt²) + (1+α)K`` is wider than a slot, every slot is widened to the whole column
      (``8 n`` bytes each: 32 kB per DOF). A column decays over ``ℓ = c Δt √(β(1+α))`` (the
      mass term against the tension: ``m′/(βΔt²) = T(1+α)/ℓ²``), and the solver keeps it until
      it is below ``10⁻¹⁷`` of its peak (``banded.WINDOW_TOLERANCE``): ``2 ln(10¹⁷) ℓ`` ≈
      ``39 c Δt`` of line (Newmark), times the DOFs per metre. Checked against the windows the
      solver chooses: 4.8–9.6 m at 1 ms for 0.05–0.1 m elements, 26–52 m at 10 ms, 52–105 m at
      20 ms (the continuum length is a lower bound; coarse meshes need more).
    * **Histories** (one passage): per step the contact track of each pantograph × contact wire
      (73 B), the recorded and copied forces, heights and stages, and each steady arm's
      displacement (recorded, copied and filtered: 24 B measured); twice over while the
      mean-force correction keeps the previous pass. Steps: the rearmost pantograph runs from the
      middle of the first span (or the given start) to the end of the analysis section, plus
      0.25 s (:func:`ocl_sim.run.pipeline.plan_run`).

    The estimate is meant as a lower bound (about 1.2–1.5× below peak resident memory in the
    measurements of ``docs/benchmarks.md``): a run refused by it would not have fitted.

    Returns
    -------
    MemoryEstimate
    """
    from ocl_sim.solve.banded import WINDOW_TOLERANCE
    from ocl_sim.spec.rules import line_extent_m

    cat = sc.catenary
    le = float(sc.solver.element_length_m)
    n_cw = int(cat.wires.contact.count)
    lo, hi = line_extent_m(cat)
    length = max(hi - lo, 0.0)
    # -- DOFs ------------------------------------------------------------------------------
    nodes = 0.0
    n_arms = 0
    stitch_m = 0.0
    if cat.uniform is not None:
        u = cat.uniform
        keys = (u.n_spans + 1) + u.n_spans * _droppers_of(u.droppers)
        nodes += (n_cw + 1) * (length / le + _NODES_PER_KEY * keys)
        n_arms = (u.n_spans - 1) * n_cw
        if u.stitch_length_m is not None and cat.wires.stitch is not None:
            stitch_m = (u.n_spans - 1) * float(u.stitch_length_m)
    else:
        for tl in cat.tension_lengths or []:
            extent = tl.supports[-1].x_m - tl.supports[0].x_m
            drops = sum(_droppers_of(cat.dropper_tables.get(s.droppers or "")) for s in tl.spans)
            keys = len(tl.supports) + drops
            nodes += (n_cw + 1) * (extent / le + _NODES_PER_KEY * keys)
            n_arms += max(len(tl.supports) - 2, 0) * n_cw
            stitch_m += sum(
                (s.stitch_before_m or 0.0) + (s.stitch_after_m or 0.0) for s in tl.supports
            )
    nodes += stitch_m / le
    n_dof = int(2 * nodes)
    dof_bytes = BYTES_PER_DOF * n_dof
    # -- column cache ------------------------------------------------------------------------
    s = sc.solver
    alpha = float(s.hht_alpha) if s.integrator == "hht" else 0.0
    beta = 0.25 * (1.0 - alpha) ** 2
    c = _contact_wave_speed_m_s(sc)
    window_m = 2.0 * math.log(1.0 / WINDOW_TOLERANCE) * c * float(s.time_step_s)
    window_m *= math.sqrt(beta * (1.0 + alpha))
    dofs_per_m = n_dof / length if length > 0 else 0.0
    slot = _SLOT_BANDWIDTHS * _BANDWIDTH_PER_WIRE * (n_cw + 1)
    full = window_m * dofs_per_m > slot
    column_bytes = COLUMN_CACHE_SLOTS * 8.0 * (n_dof if full else min(slot, n_dof))
    # -- histories ---------------------------------------------------------------------------
    v = _speed_m_s(sc)
    dist = [float(p.distance_m) for p in sc.operation.train]
    end = _section_end_m(sc, lo, hi)
    if sc.operation.start_chainage_m is not None:
        rear0 = float(sc.operation.start_chainage_m) - max(dist)
    else:
        rear0 = lo + 0.5 * _first_span_m(sc, lo)
    duration = max(end - rear0, 0.0) / v + _TAIL_S
    n_steps = int(math.ceil(duration / float(s.time_step_s)))
    n_p = len(dist)
    n_q = n_p * n_cw
    n_z = sum(
        len(sc.pantographs[p.pantograph].stages)
        for p in sc.operation.train
        if p.pantograph in sc.pantographs
    )
    n_probe = len(sc.analysis.probes)
    per_step = 16 + 64 * n_p + 113 * n_q + 16 * n_z + 24 * n_arms + 16 * n_probe
    series = 8 * (5 * n_p + n_q + n_z + n_arms + n_probe)  # the previous pass's TimeSeries
    step_bytes = float(n_steps) * (per_step + series)
    total = BYTES_BASE + dof_bytes + column_bytes + step_bytes
    return MemoryEstimate(
        line_length_m=length,
        n_dof=n_dof,
        n_steps=n_steps,
        full_width_columns=full,
        dof_bytes=float(dof_bytes),
        column_bytes=float(column_bytes),
        step_bytes=step_bytes,
        total_bytes=float(total),
    )


@functools.lru_cache(maxsize=1)
def machine_memory_bytes() -> int | None:
    """Physical memory of this machine, or the cgroup limit where lower [bytes].

    ``SC_PAGE_SIZE × SC_PHYS_PAGES``; a cgroup-v2 ``memory.max`` (a container's limit) is taken
    where it is a number below that. ``None`` where neither can be read (the check is skipped).
    """
    try:
        phys = int(os.sysconf("SC_PAGE_SIZE")) * int(os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        phys = None
    try:
        with open("/sys/fs/cgroup/memory.max", encoding="ascii") as fh:
            text = fh.read().strip()
        limit = int(text) if text.isdigit() else None
    except OSError:
        limit = None
    values = [x for x in (phys, limit) if x]
    return min(values) if values else None


def memory_problems(sc: Scenario, available_bytes: int | None = None) -> list[Problem]:
    """A model whose memory estimate exceeds the machine's memory.

    :func:`memory_estimate` (a lower bound of what the run needs) against
    :func:`machine_memory_bytes` (or ``available_bytes``): such a run would end in a
    ``MemoryError`` or be killed, after minutes. The location is the field that drives the
    largest part: ``solver.element_length_m`` for the DOFs and the column cache,
    ``solver.time_step_s`` for the histories where the time step is below the default 1 ms,
    else the line's layout (``catenary.uniform.n_spans`` or ``catenary.tension_lengths``).

    Parameters
    ----------
    sc
        The scenario.
    available_bytes
        Memory to compare with [bytes]; default :func:`machine_memory_bytes`.

    Returns
    -------
    list of (location, message)
    """
    avail = machine_memory_bytes() if available_bytes is None else int(available_bytes)
    if not avail:
        return []
    est = memory_estimate(sc)
    if est.total_bytes <= avail:
        return []
    cat = sc.catenary
    layout: Loc = (
        ("catenary", "uniform", "n_spans")
        if cat.uniform is not None
        else ("catenary", "tension_lengths")
    )
    if est.dof_bytes + est.column_bytes >= est.step_bytes:
        loc = ("solver", "element_length_m") if sc.solver.element_length_m < 0.5 else layout
    else:
        loc = ("solver", "time_step_s") if sc.solver.time_step_s < 1e-3 else layout
    return [
        (
            loc,
            f"the run needs {est.text()}; this machine has {avail / _BYTES_PER_GIB:.1f} GiB. "
            "Expected a model that fits: a coarser solver.element_length_m (default 0.5 m), a "
            "longer solver.time_step_s (default 0.001 s) or a shorter line",
        )
    ]


def plausibility_problems(sc: Scenario) -> list[Problem]:
    """Every plausibility error of a scenario (speed, time step, forces, memory), in that order.

    Run by :func:`ocl_sim.assess.inputs.validate_document` once the cross-field rules hold.
    """
    out = speed_problems(sc) + time_step_problems(sc) + contact_force_problems(sc)
    if not out:  # the estimate assumes a runnable time step and speed
        out += memory_problems(sc)
    return out


# -- advisories -----------------------------------------------------------------------------------
def speed_advisories(sc: Scenario) -> tuple[str, ...]:
    """v/c above :data:`~ocl_sim.model.characteristics.RECOMMENDED_SPEED_FRACTION` (0.7).

    Derivation: the uplift of the moving-load string grows as ``1/(1 − (v/c)²)``
    (:func:`speed_problems`), twice the static one at 0.7 c, and the Doppler factor
    ``α = (c − v)/(c + v)`` falls to 0.18 there, so waves reflected at the droppers are amplified
    (``γ = r/α``, ``002_…`` §3.1.4); the TSI recommends at most 0.7 c (``002_…`` §3.1.3). The
    same warning as ``ocl compile`` and the report's model section, now also a run advisory.
    """
    w = scenario_wave_characteristics(sc)
    if not w.above_recommended:
        return ()
    c_kmh = w.contact_wave_speed_m_s / KMH_TO_M_S
    return (
        f"speed close to the contact wire's wave speed: {w.speed_kmh:g} km/h is "
        f"{w.speed_ratio:.3f} of c = sqrt(T/m') = {c_kmh:.1f} km/h, above the recommended "
        f"{RECOMMENDED_SPEED_FRACTION:g} c ({RECOMMENDED_SPEED_FRACTION * c_kmh:.0f} km/h): the "
        f"uplift grows as 1/(1 - (v/c)^2) = {1.0 / (1.0 - w.speed_ratio**2):.2f} times the "
        f"static one and reflections are amplified (Doppler factor {w.doppler:.3f}, "
        f"amplification {w.amplification:.2f}); the contact quality deteriorates and the "
        "results are doubtful (clauses 3.24, 10.3.4)",
    )


def estimated_uplift_m(sc: Scenario, force_N: float) -> float:
    """Estimated uplift of the contact wire in mid-span under a moving force [m].

    Derivation: a point force ``F`` in the middle of a string of length ``L`` and tension ``T``
    fixed at both ends lifts it by ``F L/(4T)``. With its droppers taut the catenary lifts
    contact wire(s) and messenger together, ``T = n T_cw + T_mw``: the usual estimate of the
    mid-span elasticity ``L/(4(T_cw + T_mw))`` (0.36 mm/N on the Annex A AC simple line, where Table
    A.2 gives 0.400 mm/N in mid-span); slack droppers and sprung supports only make the line
    softer. Moving at ``v`` the uplift grows by ``1/(1 − (v/c)²)`` (:func:`speed_problems`;
    ``c`` the contact wire's wave speed). ``L`` is the longest span.

    Parameters
    ----------
    sc
        The scenario (wires, spans, speed).
    force_N
        Mean contact force [N].

    Returns
    -------
    float
        ``F L/(4(n T_cw + T_mw)) / (1 − (v/c)²)`` [m] (``inf`` at ``v ≥ c``).
    """
    w = sc.catenary.wires
    tension = w.contact.count * w.contact.tension_N + w.messenger.tension_N
    span = max(_span_lengths_m(sc), default=0.0)
    ratio = _speed_m_s(sc) / _contact_wave_speed_m_s(sc)
    if ratio >= 1.0:
        return math.inf
    return force_N * span / (4.0 * tension) / (1.0 - ratio * ratio)


def uplift_advisories(sc: Scenario) -> tuple[str, ...]:
    """A mean force whose estimated uplift exceeds the system height (7.2, 9.3).

    Derivation: :func:`estimated_uplift_m` (the dynamic mid-span uplift of a catenary whose
    droppers stay taut) against the smallest system height at the supports
    (:func:`system_heights_m`): a contact wire lifted by more than the distance between the
    wires there would meet the messenger, its droppers all slack — geometry the model's
    wires, which pass through each other, cannot represent. The shipped cases estimate 5–10 %
    of it.
    """
    heights = system_heights_m(sc)
    h = min(heights) if heights else math.inf
    out = []
    for i, f in enumerate(target_forces_N(sc)):
        u = estimated_uplift_m(sc, f)
        if f > 0.0 and u > h:
            out.append(
                f"pantograph {i + 1}: mean contact force {f:.4g} N lifts the contact wire by "
                f"about {u:.2f} m in mid-span (F L/(4 sum T) / (1 - (v/c)^2), droppers taut), "
                f"more than the system height of {h:.2f} m at the supports: the contact wire "
                "would reach the messenger, which the model cannot represent; the results are "
                "doubtful. Check the force (Table 3: 143-169 N) and the wire tensions"
            )
    return tuple(out)


def dropper_stiffness_min_N_m(
    contact_tension_N: float, upper_tension_N: float, spacing_left_m: float, spacing_right_m: float
) -> float:
    """Dropper stiffness below which its own stretch raises the local elasticity by > 10 % [N/m].

    Derivation: at a dropper the contact wire is held by its tension towards the neighbouring
    droppers or supports (spacings ``s₁``, ``s₂``), a string stiffness
    ``a = T_cw (1/s₁ + 1/s₂)``, and by the dropper (``k_d``) in series with the upper wire,
    itself a string of stiffness ``b = T_u (1/s₁ + 1/s₂)``: ``k = a + k_d b/(k_d + b)``. A rigid
    dropper gives ``a + b``. The dropper's stretch raises the elasticity by
    ``(a + b)/k − 1``; it stays within :data:`DROPPER_ELASTICITY_TOLERANCE` (Table 1's
    accuracy of an elasticity, 10 %) while ``k_d b/(k_d + b) ≥ k* = (a + b)/1.1 − a``, i.e.
    ``k_d ≥ k* b/(b − k*)``. Where ``k* ≤ 0`` (an upper wire of less than 10 % of the contact
    wire's tension) no dropper stiffness matters: 0.

    On the Annex A AC simple line (22 and 16 kN) the bound is 20 kN/m at 5.75 m spacing, 23 kN/m
    next to the support (4.5 and 5.75 m); its droppers have 197–269 kN/m (Table A.2).

    Returns
    -------
    float
        The smallest stiffness [N/m] (0 where none is needed).
    """
    g = 1.0 / spacing_left_m + 1.0 / spacing_right_m
    a, b = contact_tension_N * g, upper_tension_N * g
    k_star = (a + b) / (1.0 + DROPPER_ELASTICITY_TOLERANCE) - a
    if k_star <= 0.0:
        return 0.0
    return k_star * b / (b - k_star)


def dropper_stiffness_advisories(model) -> tuple[str, ...]:
    """Droppers far softer than the wires they join (:func:`dropper_stiffness_min_N_m`).

    Parameters
    ----------
    model
        The compiled :class:`~ocl_sim.model.model.Model` (its droppers' stiffness in tension,
        ``E·A/L`` at the equilibrium's lengths where so given; NaN values are skipped).

    Returns
    -------
    tuple of str
        One line naming how many droppers and the softest one against its bound; empty when
        every dropper is stiff enough.
    """
    import numpy as np

    d = model.droppers
    if d.count == 0:
        return ()
    sup = model.supports
    names = [tl.name for tl in model.tension_lengths]
    weak = []
    for j, wire in enumerate(model.wires):
        if wire.role != "contact":
            continue
        on = np.flatnonzero(d.lower_wire == j)
        if on.size == 0:
            continue
        held = np.unique(
            np.concatenate(
                [d.x_m[on], sup.x_m[sup.tension_length == names.index(wire.tension_length)]]
            )
        )
        for i in on:
            x = float(d.x_m[i])
            k = int(np.searchsorted(held, x))
            left = x - held[k - 1] if k > 0 else math.inf
            right = held[k + 1] - x if k + 1 < held.size else math.inf
            if not (math.isfinite(left) or math.isfinite(right)):
                continue
            left = left if math.isfinite(left) else right
            right = right if math.isfinite(right) else left
            upper = model.wires[int(d.upper_wire[i])]
            kmin = dropper_stiffness_min_N_m(wire.tension_N, upper.tension_N, left, right)
            kd = float(d.stiffness_tension_N_m[i])
            if math.isfinite(kd) and kd < kmin:
                weak.append((kd / kmin, i, kd, kmin))
    if not weak:
        return ()
    _, i, kd, kmin = min(weak)
    return (
        f"{len(weak)} dropper(s) far softer than the wires they join, the softest in tension "
        f"length {names[int(d.tension_length[i])]} span {int(d.span[i]) + 1} at "
        f"{float(d.x_m[i]):.2f} m: {kd:.3g} N/m, below {kmin:.3g} N/m, where its own stretch "
        f"raises the local elasticity by more than {100 * DROPPER_ELASTICITY_TOLERANCE:g} % "
        "(Table 1's accuracy of an elasticity) over a rigid dropper; the results are doubtful. "
        "Check the dropper stiffness (N/m; Annex A: about 1e5 N/m)",
    )


def plan_advisories(model, sc: Scenario) -> tuple[str, ...]:
    """The plausibility advisories of a run: speed, uplift, droppers (in that order)."""
    return speed_advisories(sc) + uplift_advisories(sc) + dropper_stiffness_advisories(model)


# -- after the run --------------------------------------------------------------------------------
def _support_heights_m(model) -> dict[str, float]:
    sup = model.supports
    names = [tl.name for tl in model.tension_lengths]
    return {
        f"{names[int(sup.tension_length[s])]}/{int(sup.index[s]) + 1}": float(
            sup.mw_height_m[s] - sup.cw_height_m[s]
        )
        for s in range(sup.x_m.size)
    }


def result_sanity_reasons(results: Sequence[dict[str, Any]], model) -> list[str]:
    """Why the results of a run cannot be trusted (empty when they can).

    Two bounds that no meaningful result crosses:

    a. **Uplift at a support above the system height there** (3.26, 9.3): the contact wire at
       the steady arm would stand above the messenger's support point — it would have hit the
       cantilever; the model's wires pass through each other and report it anyway
       (system height: messenger minus contact-wire height of the support in the model).
    b. **Contact loss above** :data:`CONTACT_LOSS_BOUND_PCT` (15.9 %; 3.11, 9.2): the clause-9
       statistics describe the contact force by its mean and σ (with F_m ± 3σ as the
       statistical extremes). A force that is zero for longer than a normally distributed one
       spends below ``F_m − σ`` (``Φ(−1)``) is no longer such a signal: the pantograph is in
       flight for a sixth of the time, outside what its lumped in-contact model (6.2.2, A.3) was
       identified for, and F_m and σ describe the flight phases instead of the interaction.
       Tables A.6–A.8 expect 0 %. The contact loss is that of the filtered force
       (``contact_loss_pct``, the one the checks compare, 9.1): the unfiltered force of the
       penalty contact also drops to zero in chatter above 20 Hz (up to 2.4 % in the shipped
       cases, 32 % at 0.87 c), outside the frequency range of interest.

    Non-finite clause-9 values (mean or σ NaN) are a reason too.

    Parameters
    ----------
    results
        Per-pantograph results of :func:`ocl_sim.run.pipeline.postprocess`.
    model
        The model that was run (support heights).

    Returns
    -------
    list of str
        One line per reason.
    """
    heights = _support_heights_m(model)
    out = []
    for r in results:
        p = r.get("index")
        for key in ("mean_N", "std_N"):
            v = r.get(key)
            if v is None or not math.isfinite(float(v)):
                out.append(f"pantograph {p}: {key} is not a finite number")
        worst = None
        for u in r.get("uplift_at_supports", []):
            name = str(u.get("support", ""))
            base = name.rsplit("/cw", 1)[0] if "/cw" in name else name
            h = heights.get(base)
            up = float(u.get("uplift_mm", math.nan)) / 1e3
            if h is not None and math.isfinite(up) and up > h:
                if worst is None or up - h > worst[0] - worst[1]:
                    worst = (up, h, name, float(u.get("x_m", math.nan)))
        if worst is not None:
            up, h, name, x = worst
            out.append(
                f"pantograph {p}: uplift {1e3 * up:.0f} mm at support {name} ({x:.1f} m) is "
                f"larger than the system height there ({1e3 * h:.0f} mm): the contact wire "
                "would stand above the messenger's support, which no real line allows"
            )
        loss = float(r.get("contact_loss_pct", 0.0) or 0.0)
        if loss > CONTACT_LOSS_BOUND_PCT:
            out.append(
                f"pantograph {p}: contact lost {loss:.1f} % of the time, above "
                f"{CONTACT_LOSS_BOUND_PCT:.1f} % (the share below F_m - sigma of a normally "
                "distributed force): the clause-9 statistics then describe flight, not the "
                "interaction"
            )
    return out
