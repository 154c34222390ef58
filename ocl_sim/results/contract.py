"""The typed contract of ``summary.json`` (docs/results.md), exported to
``schemas/summary.schema.json`` by ``ocl schema``: read with :meth:`Summary.from_json_file` or
``Summary.model_validate_json``, write with :meth:`Summary.to_json` (``write_summary``'s bytes).

Unknown keys are refused (``extra="forbid"``: a renamed key is an error, not a default or a
value derived again, and no file carries keys a reader would ignore); types are strict
(``"143.1"`` is no number); non-finite numbers are ``null`` (``float | None``). Keys older
summaries of this version lack are derived where absent, as ``with_strict``, ``check_counts``
and ``verdict`` (``ocl_sim.assess.checks``) derive them (``run.advisories`` and
``untrustworthy_reasons``: empty). A :class:`Summary` is consistent: its counts and verdicts
follow from its checks (:meth:`Summary.problems` lists what is not, one located line each).
"""

import json
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    Field,
    ValidationError,
    model_validator,
)

from ocl_sim.errors import ScenarioError
from ocl_sim.results.contract_types import (
    ContractModel,
    Count,
    Finite,
    Index,
    Number,
    Sha256,
    Target,
    Verdict,
    is_number,
    optional_field,
)
from ocl_sim.results.pantograph_results import ContactWireMovement, PantographResult


class FilterInfo(ContractModel):
    """The low-pass filter applied before the time-domain statistics (EN 50318:2018, 9.1)."""

    kind: Literal["butterworth"]
    order: Index
    """Design order n of the Butterworth filter [-]."""
    cutoff_Hz: Finite
    """The −3 dB frequency of the response as applied [Hz]."""
    design_cutoff_Hz: Finite
    """Frequency of the analog prototype [Hz] (above ``cutoff_Hz`` for a zero-phase pass)."""
    zero_phase: bool
    """Applied forwards and backwards (no phase lag)."""
    effective_order: Index
    """Roll-off order of the applied response: 2n for a zero-phase pass, else n [-]."""
    note: str
    """The filter in words, as the results state it (9.1)."""


class SolverSettings(ContractModel):
    """The numerical settings the run used (scenario ``solver``)."""

    element_length_m: Finite
    """Largest wire element length [m]."""
    time_step_s: Finite
    integrator: Literal["newmark", "hht"]
    """Newmark average acceleration, or HHT-α."""
    contact_stiffness_N_m: Finite
    """Penalty stiffness of the unilateral contact [N/m]."""
    hht_alpha: Finite
    """HHT-α parameter used (0 for Newmark) [-]."""
    rayleigh_on: Literal["wires", "wires_and_droppers", "line"]
    """Matrices carrying the Rayleigh damping term."""
    method: Literal["direct", "window"] = "direct"
    """Integration method: the whole line (the reference) or a window around the train
    (summaries written before it existed: direct)."""
    window: dict[str, Finite] | None = None
    """The window's lengths [m] and damping [1/s] (``method: window`` only)."""


class RunInfo(ContractModel):
    """Where the pantographs started and how far they ran before the section (clause 8)."""

    leading_x0_m: Number
    """Chainage of the leading pantograph at t = 0 [m]."""
    start_x_m: list[Number]
    """Start chainage of each pantograph, leading first [m]."""
    run_in_m: list[Number]
    """Distance each pantograph ran before the analysis section [m]."""
    duration_s: Number
    end_clearance_m: Number
    """Distance of the leading pantograph from the end of the line at the end [m]."""
    uplift_force_N: list[Number]
    """Static uplift force of each pantograph finally used [N]."""
    passes: Index
    """Full passages made (more than 1 where the uplift was corrected again after the first)."""
    prepass_time_step_s: Number | None = None
    """Time step of the coarse pre-pass that predicted the uplift forces of the first passage
    [s] (``ocl_sim.run.mean_force``); absent or None where none ran."""
    advisories: list[str] = []
    """Notes that are not errors (run-in, time step, plausibility); empty where absent."""


class SlackDropper(ContractModel):
    """A dropper slack at rest: its given length exceeds the wires' distance."""

    tension_length: str
    span: Index
    """Span of the tension length, 1-based."""
    x_m: Finite
    gap_mm: Finite
    """Length minus the wires' distance [mm]."""


class EquilibriumInfo(ContractModel):
    """The static state the run starts from (docs/static.md section 3)."""

    droppers: Count
    slack_at_rest: list[SlackDropper]


def printed_decimals(*values: float) -> int:
    """Decimals a table prints ``values`` with (0–4): the precision of a range of A.6–A.8."""
    for d in range(4):
        if all(abs(round(v, d) - v) < 1e-9 for v in values):
            return d
    return 4


class Check(ContractModel):
    """One result against its range: Tables A.6–A.8 (reference models, A.4, 11.4) or the
    measured value ± the tolerance of Table 2 (line tests, 10.2; Tables B.40, B.47)."""

    quantity: str
    """The table's quantity (``mean_force_N``, ``sigma_0_5Hz_N``, ``uplift_M13_mm``, …)."""
    pantograph: Index
    value: Number
    """The result compared."""
    shown: Number = optional_field()
    """``value`` at the precision of the range (86.32 against "71 to 86": 86). Derived."""
    lower: Number
    upper: Number
    passed: bool
    """``lower ≤ shown ≤ upper`` (contact loss: ``value ≤ upper``), the verdict's basis."""
    passed_strict: bool = optional_field()
    """``lower ≤ value ≤ upper`` without rounding. Derived where absent."""
    clause: str
    """Clause and table of the range, e.g. ``"A.4, Table A.6"``."""
    informative: bool = False
    """The limit is informative: quoted second-hand by our sources (EN 50367 acceptance values,
    ``standards/en50367.yaml``), not read from the standard itself."""

    @model_validator(mode="before")
    @classmethod
    def _derive_strict(cls, data: Any) -> Any:
        """``shown``/``passed_strict`` of an older check, as ``with_strict`` derives them."""
        if not isinstance(data, dict) or ("shown" in data and "passed_strict" in data):
            return data
        v, lo, hi = data.get("value"), data.get("lower"), data.get("upper")
        rounded = (
            "Table A." in str(data.get("clause")) and data.get("quantity") != "contact_loss_pct"
        )
        if rounded and all(is_number(x) for x in (v, lo, hi)):
            derived = {"shown": round(v, printed_decimals(lo, hi)), "passed_strict": lo <= v <= hi}
        else:
            derived = {"shown": v, "passed_strict": data.get("passed")}
        return derived | data


class CheckCounts(ContractModel):
    """How many checks passed, at printed precision and strictly (top-level keys)."""

    checks_total: Count
    checks_passed: Count
    checks_passed_strict: Count

    @classmethod
    def of(cls, checks: list[Check]) -> "CheckCounts":
        """The counts of ``checks``."""
        return cls(
            checks_total=len(checks),
            checks_passed=sum(c.passed for c in checks),
            checks_passed_strict=sum(c.passed_strict for c in checks),
        )


def _verdict(passed: list[bool], reasons: list[str]) -> Verdict:
    if reasons:
        return "untrustworthy"
    return "none" if not passed else "pass" if all(passed) else "fail"


class Summary(ContractModel):
    """``summary.json``: the clause-9 results of every pantograph, the checks and the verdict."""

    scenario: str
    ocl_sim_version: str
    """Version of ocl-sim that wrote the file."""
    input_sha256: Sha256
    """SHA-256 of ``scenario.resolved.yaml``: what defines the run."""
    input_files: dict[str, Sha256]
    """SHA-256 of every file read, by path."""
    speed_kmh: Finite
    filter: FilterInfo
    analysis_section_m: Annotated[list[Finite], Field(min_length=2, max_length=2)]
    """Start and end chainage of the analysis section (8, 10.2, 11.3) [m]."""
    solver: SolverSettings
    run: RunInfo
    equilibrium: EquilibriumInfo
    pantographs: Annotated[list[PantographResult], Field(min_length=1)]
    """Leading first."""
    contact_wire: ContactWireMovement | None = None
    """Maximum downward movement of the contact wire (9.3); None in older files."""
    target: Target = optional_field()
    """What the checks judge against (``validation.dynamic.kind``): ``"acceptance"`` (an
    "Assessment report"), ``"reference_model"`` or ``"line_test"`` (a "Validation report"),
    ``"none"``. Absent (None) in summaries written before it existed."""
    checks: list[Check]
    checks_total: Count = optional_field()
    """Number of checks. Derived where absent (older summaries), like the next five keys."""
    checks_passed: Count = optional_field()
    """Checks passed at the printed precision."""
    checks_passed_strict: Count = optional_field()
    """Checks passed without rounding."""
    trustworthy: bool = optional_field()
    """The result sanity check found no reason (``untrustworthy_reasons`` empty)."""
    untrustworthy_reasons: list[str] = []
    """Why the results cannot be trusted (``result_sanity_reasons``); empty where absent."""
    verdict: Verdict
    """By ``passed`` (printed precision): the run's verdict and exit status."""
    verdict_strict: Verdict = optional_field()
    """By ``passed_strict``."""

    @model_validator(mode="after")
    def _derive_and_check(self) -> "Summary":
        """Fill the keys older files lack; refuse what does not follow from the checks."""
        reasons, checks, panto = self.untrustworthy_reasons, self.checks, self.pantographs
        derived: dict[str, Any] = CheckCounts.of(checks).model_dump() | {
            "trustworthy": not reasons,
            "verdict_strict": _verdict([c.passed_strict for c in checks], reasons),
        }
        for key, value in derived.items():
            if getattr(self, key) is None:
                object.__setattr__(self, key, value)
                self.__pydantic_fields_set__.add(key)
        derived["verdict"] = _verdict([c.passed for c in checks], reasons)
        out = []
        n0 = len(panto[0].uplift_at_supports)
        for i, p in enumerate(panto):
            if p.index != i + 1:
                out.append(f"pantographs[{i}].index: is {p.index}, expected {i + 1}")
            if (n := len(p.uplift_at_supports)) != n0:
                out.append(f"pantographs[{i}].uplift_at_supports: has {n}, expected {n0} entries")
            if (n := len(p.histogram.counts)) and len(p.histogram.edges_N) != n + 1:
                out.append(f"pantographs[{i}].histogram.edges_N: expected {n + 1} entries")
        out += [
            f"checks[{i}].pantograph: is {c.pantograph}, expected 1 to {len(panto)}"
            for i, c in enumerate(checks)
            if c.pantograph > len(panto)
        ]
        out += [
            f"{key}: is {json.dumps(getattr(self, key))}, expected {json.dumps(value)} (from "
            "checks and untrustworthy_reasons)"
            for key, value in derived.items()
            if getattr(self, key) != value
        ]
        if out:
            raise ValueError("\n".join(out))
        return self

    def to_json(self) -> str:
        """The text of ``summary.json``, as ``write_summary`` writes it."""
        return json.dumps(self.model_dump(mode="json"), indent=2, allow_nan=False) + "\n"

    @classmethod
    def problems(cls, data: Any) -> list[str]:
        """Why ``data`` (parsed JSON, or JSON text or bytes) is no summary, one line per problem
        (``field.path: what is wrong``); empty when it is one."""
        try:
            if isinstance(data, str | bytes):
                cls.model_validate_json(data)
            else:
                cls.model_validate(data)
        except ValidationError as exc:
            return [line for e in exc.errors() for line in _lines(e)]
        return []

    @classmethod
    def from_json_file(cls, path: Path) -> "Summary":
        """Read and check a ``summary.json``; ``ScenarioError`` (exit 2): one line per problem,
        ``<path>: field.path: what is wrong``."""
        path = Path(path)
        try:
            data = path.read_bytes()
        except OSError as exc:
            raise ScenarioError(f"{path}: cannot be read ({exc.strerror or exc})") from None
        if problems := cls.problems(data):
            raise ScenarioError([f"{path}: {line}" for line in problems])
        return cls.model_validate_json(data)


def _lines(error: Any) -> list[str]:
    """A pydantic error as ``field.path: message`` lines."""
    where = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in error["loc"])
    msg = str(error["msg"]).removeprefix("Value error, ")
    return [f"{where.lstrip('.')}: {line}" if where else line for line in msg.splitlines()]
