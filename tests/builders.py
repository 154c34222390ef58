"""What the tests build, in one place: the checkout's folders, small hand-made lines (no scenario
files), a short scenario text, the reading of located error lines, and small ``summary.json``
contents that the contract (:class:`ocl_sim.results.contract.Summary`) accepts, for tests of
what reads a summary (report, run folder, batch) without a run.

Importable from any test as ``builders`` (``pythonpath = ["tests"]`` in pyproject.toml)::

    from builders import simple_line, short_scenario_text, summary_dict

A test that needs a line of its own (other spans, stitch wires, twin contact wires, a component
under test) builds it with :mod:`ocl_sim.model` directly; these are the lines many tests share.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ocl_sim.errors import ScenarioError
from ocl_sim.model.assemble import build_model
from ocl_sim.model.components import (
    CatenaryProperties,
    DropperProperties,
    MessengerSupportProperties,
    SteadyArmProperties,
    WireProperties,
)
from ocl_sim.model.geometry import (
    DropperRow,
    SupportLayout,
    TensionLengthLayout,
    expand_span,
    uniform_tension_length,
)
from ocl_sim.model.model import Model
from ocl_sim.results.contract import Summary
from ocl_sim.results.pantograph_results import PantographResult
from ocl_sim.solve.dynamic import simulate
from ocl_sim.solve.settings import PantographInput

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"
COMPONENTS = SCENARIOS / "components"


# -- hand-made lines --------------------------------------------------------------------------
def catenary(
    *,
    T_cw: float = 20000.0,
    T_mw: float = 15000.0,
    m_cw: float = 1.2,
    m_mw: float = 1.0,
    EI_cw: float = 0.0,
    EI_mw: float = 0.0,
    k_dropper: float = 1.0e5,
    clamps: bool = True,
    arm_length_m: float = 1.2,
    arm_kg_m: float = 0.75,
    support: MessengerSupportProperties | None = None,
    n_cw: int = 1,
) -> CatenaryProperties:
    """Catenary data in round numbers: no stitch wire, fixed messenger supports unless
    ``support``; droppers with wire and clamp masses unless ``clamps`` is False (massless)."""
    return CatenaryProperties(
        contact=WireProperties(T_cw, m_cw, EI_cw),
        messenger=WireProperties(T_mw, m_mw, EI_mw),
        dropper=DropperProperties(
            stiffness_tension_N_m=k_dropper,
            mass_per_length_kg_m=0.12 if clamps else 0.0,
            clamp_messenger_kg=0.2 if clamps else 0.0,
            clamp_contact_kg=0.16 if clamps else 0.0,
        ),
        steady_arm=SteadyArmProperties(arm_length_m, arm_kg_m),
        messenger_support=support or MessengerSupportProperties(),
        n_contact_wires=n_cw,
    )


def single_span(
    length_m: float,
    rows: Sequence[DropperRow],
    *,
    cw_height: float = 0.0,
    encumbrance: float = 1.2,
    name: str = "TL",
) -> TensionLengthLayout:
    """One span between two anchors (no steady arm, no messenger support)."""
    a = SupportLayout(0.0, cw_height, cw_height + encumbrance)
    b = SupportLayout(length_m, cw_height, cw_height + encumbrance)
    return TensionLengthLayout(name=name, supports=(a, b), spans=(expand_span(a, b, rows),))


def bare_span(length_m: float, h: float, **catenary_kw) -> Model:
    """One span without droppers, meshed with elements of ``h`` [m]: contact and messenger
    wires are two separate tensioned strings (beams where ``EI_cw``/``EI_mw`` are given)."""
    return build_model([single_span(length_m, [])], catenary(**catenary_kw), max_element_length_m=h)


#: The dropper table of every span of :func:`simple_layout` (55 m spans, symmetric, as the
#: droppers of Table A.2): positions from the span's left support and design pre-sags [m].
SIMPLE_DROPPERS_X_M = (4.5, 10.25, 16.0, 21.75, 27.5, 33.25, 39.0, 44.75, 50.5)
SIMPLE_PRESAG_M = (0.0, 0.024, 0.041, 0.052, 0.055, 0.052, 0.041, 0.024, 0.0)
SIMPLE_SPAN_M = 55.0


def simple_layout(n_spans: int, stagger_m: float | None = None) -> TensionLengthLayout:
    """A uniform tension length ``TL`` of ``n_spans`` 55 m spans with the dropper table above."""
    rows = [
        DropperRow(x_m=x, presag_m=p)
        for x, p in zip(SIMPLE_DROPPERS_X_M, SIMPLE_PRESAG_M, strict=True)
    ]
    return uniform_tension_length(
        name="TL",
        span_length_m=SIMPLE_SPAN_M,
        n_spans=n_spans,
        contact_wire_height_m=0.0,
        encumbrance_m=1.2,
        droppers=rows,
        stagger_m=stagger_m,
    )


def simple_catenary(**overrides) -> CatenaryProperties:
    """:func:`catenary` with the wires of Annex A's simple catenary (22 kN / 16 kN, EI) and
    stiff droppers; ``overrides`` are :func:`catenary`'s keywords."""
    kw = {
        "T_cw": 22000.0,
        "T_mw": 16000.0,
        "m_cw": 1.35,
        "m_mw": 1.08,
        "EI_cw": 180.0,
        "EI_mw": 80.0,
        "k_dropper": 2.3e5,
    }
    kw.update(overrides)
    return catenary(**kw)


def simple_line(
    n_spans: int = 7,
    h: float = 0.25,
    mode: str = "design_heights",
    stagger_m: float | None = None,
    **catenary_kw,
) -> Model:
    """An Annex-A-like simple catenary of ``n_spans`` spans (:func:`simple_layout`,
    :func:`simple_catenary`), elements of ``h`` [m], form finding ``mode``."""
    return build_model(
        [simple_layout(n_spans, stagger_m)],
        simple_catenary(**catenary_kw),
        form_finding=mode,
        max_element_length_m=h,
    )


# -- scenario text ----------------------------------------------------------------------------
def two_mass_passage(equilibrium, settings, duration_s: float = 0.4):
    """A passage of a two-mass pantograph (7.5 + 15 kg, 120 N) at 60 m/s along the line of a
    static equilibrium (``solve_equilibrium(simple_line(...))``): the small dynamic run the
    solver's compiled-against-Python tests compare."""
    mass, damping = np.diag([7.5, 15.0]), np.diag([45.0, 100.0])
    stiffness = np.array([[7e3, -7e3], [-7e3, 7160.0]])
    pant = PantographInput("p", mass, damping, stiffness, 120.0, 60.0)
    return simulate(
        equilibrium.model,
        equilibrium.dropper_reference_tension_N,
        equilibrium.w_m,
        [pant],
        60.0,
        duration_s,
        settings,
    )


def short_scenario_text(name: str = "short_id1", static: bool = True) -> str:
    """A copy of annexA_id1 that runs in seconds: 10 spans, one pantograph, a 2-span analysis
    section (the checks against Table A.6 still made; the static check of Table A.2 unless
    ``static`` is False). Includes are absolute, so the text works from any folder."""
    static_line = "  static: {table: A.2}\n" if static else ""
    return f"""name: {name}
description: Short copy of annexA_id1 for the report tests.
catenary:
  include: {COMPONENTS / "catenaries" / "annexA_ac_simple.yaml"}
  uniform: {{n_spans: 10}}
pantographs:
  AC: {{include: {COMPONENTS / "pantographs" / "annexA_ac.yaml"}}}
operation:
  speed_kmh: 275
  train:
    - {{pantograph: AC, distance_m: 0, force: {{kind: mean, mean_contact_force_N: 143}}}}
solver: {{include: {COMPONENTS / "solver" / "default.yaml"}}}
analysis:
  section: {{kind: middle_spans, n_spans: 2}}
  filter: {{kind: butterworth, order: 6, cutoff_Hz: 20, zero_phase: true}}
validation:
{static_line}  dynamic: {{kind: reference_model, combination_id: 1}}
"""


def run_short_variants(tmp_path: Path, analysis_lines: dict[str, str]) -> Path:
    """Run ``ocl run`` on copies of :func:`short_scenario_text` (dynamic checks only), one per
    name, each with its line added under ``analysis:``; return the output folder (the runs
    must finish with exit status 0 or 1)."""
    from typer.testing import CliRunner

    from ocl_sim.cli import app

    paths = []
    for name, line in analysis_lines.items():
        text = short_scenario_text(name, static=False)
        if line:
            text = text.replace("analysis:\n", f"analysis:\n  {line}\n")
        paths.append(tmp_path / f"{name}.yaml")
        paths[-1].write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    result = CliRunner().invoke(app, ["run", *map(str, paths), "-o", str(out)])
    assert result.exit_code in (0, 1), result.output
    return out


# -- located error lines ----------------------------------------------------------------------
#: One line of a :class:`~ocl_sim.errors.ScenarioError`: ``file:line:col: field.path: message``.
ERROR_LINE = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<col>\d+): (?P<path>\S+): (?P<msg>.+)$")


def located_errors(load: Callable[[Path], object], path: Path) -> list[re.Match]:
    """The lines of the :class:`~ocl_sim.errors.ScenarioError` that ``load(path)`` raises,
    matched by :data:`ERROR_LINE` (the call must raise, and every line must be located)."""
    with pytest.raises(ScenarioError) as info:
        load(path)
    matches = [ERROR_LINE.match(line) for line in info.value.messages]
    assert all(matches), info.value.messages
    return matches


def line_of(path: Path, needle: str) -> int:
    """The number (from 1) of the first line of ``path`` that contains ``needle``."""
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        if needle in line:
            return number
    raise AssertionError(f"{needle!r} not in {path}")


# -- summary.json contents -----------------------------------------------------------------
#: Keys a summary of this version may lack: the contract derives them from the checks.
DERIVED_SUMMARY_KEYS = (
    "checks_total",
    "checks_passed",
    "checks_passed_strict",
    "trustworthy",
    "untrustworthy_reasons",
    "verdict_strict",
)


def pantograph_dict(index: int = 1, **values: Any) -> dict[str, Any]:
    """The ``pantographs`` entry of pantograph ``index``: every number 1.5 unless given."""
    p: dict[str, Any] = {k: 1.5 for k in PantographResult.model_fields}
    p.update(
        index=index,
        name="AC",
        contact_point_range_per_span_mm=[1.5, 2.0],
        uplift_at_supports=[{"support": "uniform/5", "x_m": 220.0, "uplift_mm": 51.0}],
        bands=[],
        histogram={"edges_N": [0.0, 100.0, 200.0], "counts": [3, 4]},
        n_samples=7,
        spans=[
            {
                "x_start_m": 165.0,
                "x_end_m": 220.0,
                "mean_N": 1.5,
                "std_N": 1.5,
                "max_N": 1.5,
                "min_N": 1.5,
            },
            {
                "x_start_m": 220.0,
                "x_end_m": 275.0,
                "mean_N": 1.5,
                "std_N": 1.5,
                "max_N": 1.5,
                "min_N": 1.5,
            },
        ],
        sections=[],
    )
    p.update(values)
    return p


def check_dict(passed: bool = True, pantograph: int = 1, **values: Any) -> dict[str, Any]:
    """A check of F_m against 141 to 145 N (Table A.6): ``passed`` at both precisions."""
    c: dict[str, Any] = {
        "quantity": "mean_force_N",
        "pantograph": pantograph,
        "value": 143.1,
        "shown": 143.0,
        "lower": 141.0,
        "upper": 145.0,
        "passed": passed,
        "passed_strict": passed,
        "clause": "A.4, Table A.6",
        "informative": False,
    }
    c.update(values)
    return c


def _verdict(passed: list[bool], reasons: list[str]) -> str:
    if reasons:
        return "untrustworthy"
    return "none" if not passed else "pass" if all(passed) else "fail"


def summary_dict(
    pantographs: list[dict[str, Any]] | None = None,
    checks: list[dict[str, Any]] | None = None,
    reasons: list[str] | None = None,
    **values: Any,
) -> dict[str, Any]:
    """A whole ``summary.json`` of scenario ``s``: two pantographs and two checks (one fails)
    unless given; counts and verdicts follow from the checks and ``reasons``."""
    pantographs = [pantograph_dict(1), pantograph_dict(2)] if pantographs is None else pantographs
    checks = [check_dict(True), check_dict(False, 2)] if checks is None else checks
    reasons = [] if reasons is None else reasons
    n = len(pantographs)
    s: dict[str, Any] = {
        "scenario": "s",
        "ocl_sim_version": "0.1.0",
        "input_sha256": "ab" * 32,
        "input_files": {"/x/s.yaml": "cd" * 32},
        "speed_kmh": 275.0,
        "filter": {
            "kind": "butterworth",
            "order": 6,
            "cutoff_Hz": 20.0,
            "design_cutoff_Hz": 21.5,
            "zero_phase": True,
            "effective_order": 12,
            "note": "low-pass",
        },
        "analysis_section_m": [110.0, 220.0],
        "solver": {
            "element_length_m": 0.5,
            "time_step_s": 0.001,
            "integrator": "newmark",
            "contact_stiffness_N_m": 1e6,
            "hht_alpha": 0.0,
            "rayleigh_on": "wires",
        },
        "run": {
            "leading_x0_m": -80.0,
            "start_x_m": [-80.0 - 200.0 * i for i in range(n)],
            "run_in_m": [190.0 + 200.0 * i for i in range(n)],
            "duration_s": 2.0,
            "end_clearance_m": 30.0,
            "uplift_force_N": [143.0] * n,
            "passes": 1,
            "advisories": [],
        },
        "equilibrium": {"droppers": 90, "slack_at_rest": []},
        "pantographs": pantographs,
        "contact_wire": {
            "max_downward_mm": 24.0,
            "x_m": 150.0,
            "time_s": 1.2,
            "wire": "uniform/contact1",
        },
        "target": "reference_model",
        "checks": checks,
        "checks_total": len(checks),
        "checks_passed": sum(c["passed"] for c in checks),
        "checks_passed_strict": sum(c["passed_strict"] for c in checks),
        "trustworthy": not reasons,
        "untrustworthy_reasons": reasons,
        "verdict": _verdict([c["passed"] for c in checks], reasons),
        "verdict_strict": _verdict([c["passed_strict"] for c in checks], reasons),
    }
    s.update(values)
    return s


def summary_model(**kwargs: Any) -> Summary:
    """:func:`summary_dict` as a :class:`Summary`."""
    return Summary.model_validate(summary_dict(**kwargs))


# -- pantograph apparent mass (6.3), written out independently of ocl_sim ------------------
def chain_apparent_mass(stages: list[dict], f_Hz) -> np.ndarray:
    """F/a at the head of a chain (head first, last stage to the roof), written out here from
    the equations of motion: (K − ω²M + iωC) X = e_0 F, a = −ω² X_0."""
    n = len(stages)
    out = []
    for f in f_Hz:
        w = 2 * math.pi * f
        A = np.zeros((n, n), dtype=complex)
        for i, s in enumerate(stages):
            z = s["stiffness_N_m"] + 1j * w * s["damping_Ns_m"]  # connection i: stage i to i+1
            A[i, i] += z - w * w * s["mass_kg"]
            if i + 1 < n:
                A[i + 1, i + 1] += z
                A[i, i + 1] -= z
                A[i + 1, i] -= z
        rhs = np.zeros(n)
        rhs[0] = 1.0
        out.append(1.0 / (-w * w * np.linalg.solve(A, rhs)[0]))
    return np.array(out)


def q_eq5(f, m_model, m_meas, band_Hz) -> float:
    """Eq. (5) of 6.3 as printed, over the measured points of the band at or above 2 kg
    (NOTE 2), on magnitudes."""
    pts = [
        (fi, abs(a), abs(b))
        for fi, a, b in zip(f, m_model, m_meas, strict=True)
        if band_Hz[0] <= fi <= band_Hz[1] and abs(b) >= 2.0
    ]
    total = sum(
        (pts[i + 1][0] - pts[i][0]) * abs(1 - math.log(pts[i][1]) / math.log(pts[i][2]))
        for i in range(len(pts) - 1)
    )
    return (1 - total / (pts[-1][0] - pts[0][0])) * 100
