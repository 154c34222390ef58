"""Memory of a run, estimated from the scenario before anything is built.

:func:`memory_estimate` (a lower bound of what a run needs) against
:func:`machine_memory_bytes`: :func:`memory_problems` refuses a model that cannot fit, one of the
plausibility errors of :func:`ocl_sim.assess.plausibility.plausibility_problems` (exit status 2
before the run rather than a ``MemoryError`` after minutes).
"""

from __future__ import annotations

import functools
import math
import os
from dataclasses import dataclass

from ocl_sim.assess.quantities import contact_wave_speed_m_s, span_lengths_m, speed_m_s
from ocl_sim.model.compile_rail import rail_properties, rail_sections
from ocl_sim.model.pantograph import pantograph_dof_count
from ocl_sim.post.filters import TAIL_S, settling_steps
from ocl_sim.solve.banded import WINDOW_TOLERANCE
from ocl_sim.spec.locations import Loc
from ocl_sim.spec.rules import Problem, line_extent_m
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "BYTES_BASE",
    "BYTES_PER_DOF",
    "COLUMN_CACHE_SLOTS",
    "MemoryEstimate",
    "machine_memory_bytes",
    "memory_estimate",
    "memory_problems",
]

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
_BYTES_PER_GIB = 2.0**30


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


def rail_extent_m(sc: Scenario) -> tuple[float, float]:
    """First and last chainage of a rigid rail's sections [m]."""
    secs = sc.rigid_rail.sections
    return float(secs[0].start_m), float(secs[-1].end_m)


def _rail_nodes(sc: Scenario, le: float) -> tuple[float, int]:
    """Nodes and supports of a rigid rail: each section's length over the element length plus
    its supports and flanges (keys; the supports as the model places them)."""
    nodes, n_sup = 0.0, 0
    for sec in rail_sections(sc.rigid_rail):
        n = len(sec.supports_x_m)
        nodes += (sec.end_m - sec.start_m) / le + _NODES_PER_KEY * 2 * n
        n_sup += n
    return nodes, n_sup


def _section_bounds_m(sc: Scenario, lo: float, hi: float) -> tuple[float, float]:
    """Start and end chainage of the analysis section, within the line ``[lo, hi]`` [m]."""
    sec = sc.analysis.section
    cat = sc.catenary
    if sec.kind == "chainage":
        return min(max(float(sec.start_m), lo), hi), min(max(float(sec.end_m), lo), hi)
    if sec.kind == "middle_spans":
        if cat.uniform is None:
            return lo, hi
        n, k = cat.uniform.n_spans, min(sec.n_spans, cat.uniform.n_spans)
        start = lo + ((n - k) // 2) * float(cat.uniform.span_length_m)
        return start, start + k * float(cat.uniform.span_length_m)

    def at(ref, default: float) -> float:
        for tl in cat.tension_lengths or []:
            if tl.name == ref.tension_length and 1 <= ref.support <= len(tl.supports):
                return float(tl.supports[ref.support - 1].x_m)
        return default

    return at(sec.start, lo), at(sec.end, hi)


def _first_span_m(sc: Scenario, lo: float) -> float:
    cat = sc.catenary
    if cat is None:
        return max(span_lengths_m(sc), default=0.0)
    if cat.uniform is not None:
        return float(cat.uniform.span_length_m)
    for tl in cat.tension_lengths or []:
        if abs(tl.supports[0].x_m - lo) < 1e-6:
            return float(tl.spans[0].length_m)
    return max(span_lengths_m(sc), default=0.0)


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
      mean-force correction keeps the previous pass. The steady arms' and the section's
      droppers' histories are kept only over their window (``analysis.history_window_m``:
      ``2D`` plus the train's length at the speed, plus the filter's settling each side;
      :func:`ocl_sim.solve.history.history_windows`), at most every step. Steps: the
      rearmost pantograph runs from the middle of the first span (or the given start) to the
      end of the analysis section, plus 0.25 s (:func:`ocl_sim.run.plan.plan_run`).

    The estimate is meant as a lower bound (about 1.2–1.5× below peak resident memory in the
    measurements of ``docs/benchmarks.md``): a run refused by it would not have fitted.

    Returns
    -------
    MemoryEstimate
    """
    cat = sc.catenary
    le = float(sc.solver.element_length_m)
    n_cw = int(cat.wires.contact.count) if cat is not None else 1
    lo, hi = line_extent_m(cat) if cat is not None else rail_extent_m(sc)
    length = max(hi - lo, 0.0)
    # -- DOFs ------------------------------------------------------------------------------
    nodes = 0.0
    n_arms = 0
    n_drops = 0
    stitch_m = 0.0
    if cat is None:
        nodes, n_arms = _rail_nodes(sc, le)
    elif cat.uniform is not None:
        u = cat.uniform
        keys = (u.n_spans + 1) + u.n_spans * _droppers_of(u.droppers)
        n_drops = u.n_spans * _droppers_of(u.droppers)
        nodes += (n_cw + 1) * (length / le + _NODES_PER_KEY * keys)
        n_arms = (u.n_spans - 1) * n_cw
        if u.stitch_length_m is not None and cat.wires.stitch is not None:
            stitch_m = (u.n_spans - 1) * float(u.stitch_length_m)
    else:
        for tl in cat.tension_lengths or []:
            extent = tl.supports[-1].x_m - tl.supports[0].x_m
            drops = sum(_droppers_of(cat.dropper_tables.get(s.droppers or "")) for s in tl.spans)
            keys = len(tl.supports) + drops
            n_drops += drops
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
    if cat is not None:
        c = contact_wave_speed_m_s(sc)
        window_m = 2.0 * math.log(1.0 / WINDOW_TOLERANCE) * c * float(s.time_step_s)
        window_m *= math.sqrt(beta * (1.0 + alpha))
    else:  # a beam without tension: m'/(b dt^2) w = EI w(4) decays over (EI b dt^2/m')^(1/4)
        r = rail_properties(sc.rigid_rail)
        ell = (
            r.EI_Nm2 * beta * float(s.time_step_s) ** 2 / ((1.0 + alpha) * r.mass_per_length_kg_m)
        ) ** 0.25
        window_m = 2.0 * math.log(1.0 / WINDOW_TOLERANCE) * ell
    dofs_per_m = n_dof / length if length > 0 else 0.0
    slot = _SLOT_BANDWIDTHS * _BANDWIDTH_PER_WIRE * (n_cw + 1)
    full = window_m * dofs_per_m > slot
    column_bytes = COLUMN_CACHE_SLOTS * 8.0 * (n_dof if full else min(slot, n_dof))
    # -- histories ---------------------------------------------------------------------------
    v = speed_m_s(sc)
    dist = [float(p.distance_m) for p in sc.operation.train]
    start, end = _section_bounds_m(sc, lo, hi)
    if sc.operation.start_chainage_m is not None:
        rear0 = float(sc.operation.start_chainage_m) - max(dist)
    else:
        rear0 = lo + 0.5 * _first_span_m(sc, lo)
    duration = max(end - rear0, 0.0) / v + TAIL_S
    profile = sc.operation.speed_profile
    if profile is not None and profile.kind == "ramp":
        duration += float(profile.distance_m) / v  # a ramp of D takes 2D/V, D/V more
    n_steps = int(math.ceil(duration / float(s.time_step_s)))
    n_p = len(dist)
    n_q = n_p * n_cw
    n_z = sum(
        pantograph_dof_count(sc.pantographs[p.pantograph])
        for p in sc.operation.train
        if p.pantograph in sc.pantographs
    )
    n_probe = len(sc.analysis.probes)
    # the section's droppers (analysis.dropper_histories): elongation recorded, force, the
    # previous pass's copy — 24 B each per step, their share of the line's droppers by length
    n_drop_sec = 0.0
    if cat is not None and sc.analysis.dropper_histories and length > 0:
        n_drop_sec = n_drops * max(end - start, 0.0) / length
    per_step = 16 + 64 * n_p + 113 * n_q + 16 * n_z + 16 * n_probe
    series = 8 * (5 * n_p + n_q + n_z + n_probe)  # the previous pass
    n_cols = _history_steps(sc, v, dist, float(s.time_step_s), n_steps)
    windowed = n_cols * ((24 + 8) * n_arms + (16 + 8) * n_drop_sec)
    step_bytes = float(n_steps) * (per_step + series) + windowed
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


def _history_steps(sc: Scenario, v: float, dist: list[float], dt: float, n_steps: int) -> int:
    """Steps kept of each support's and dropper's history (``solve.history.history_windows``)."""
    D = sc.analysis.history_window_m
    if D is None or v <= 0.0:
        return n_steps
    flt = sc.analysis.filter
    try:
        margin = settling_steps(flt.order, flt.cutoff_Hz, dt, zero_phase=flt.zero_phase)
    except ValueError:  # a cut-off above the Nyquist frequency: refused by its own check
        margin = 0
    spread = max(dist) - min(dist) if dist else 0.0
    return min(n_steps, int(math.ceil((2.0 * float(D) + spread) / v / dt)) + 2 * margin)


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
        ("rigid_rail", "sections")
        if cat is None
        else ("catenary", "uniform", "n_spans")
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
