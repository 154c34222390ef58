"""A sweep file planned into cases (docs/sweeps.md): the file and its base scenario checked
(schema, field paths against the base, fields that overlap), the product of the grid and the
zip expanded into case ids, then each case made and validated as a scenario.

:func:`plan_sweep` checks everything but the cases and lets :meth:`SweepPlan.iter_cases` make
them one at a time (``ocl sweep --dry-run`` lists a large sweep from the start);
:func:`load_sweep` makes them all and reports every problem at once.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import marshal
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from ocl_sim.assess.inputs import validate_document
from ocl_sim.batch.cases import Case, case_ids, id_problem, template_ids
from ocl_sim.errors import ScenarioError
from ocl_sim.spec.files import LoadedScenario, check_document, resolved_dict
from ocl_sim.spec.loader import load_document
from ocl_sim.spec.locations import LoadedDocument, Loc, display_path, format_loc
from ocl_sim.spec.messages import validation_messages
from ocl_sim.spec.scenario import Scenario
from ocl_sim.spec.sweep import SweepFile, SweepSpec, parse_field_path, template_fields

__all__ = ["MAX_CASE_ERRORS", "Sweep", "SweepPlan", "add_problems", "load_sweep", "plan_sweep"]

#: At most this many problems are reported for the cases of an invalid sweep.
MAX_CASE_ERRORS = 20


@dataclass(frozen=True)
class Sweep:
    """A loaded, validated sweep file and its cases."""

    spec: SweepSpec
    path: Path
    base: Path
    fields: tuple[str, ...]
    """Every grid and zip field path, in file order."""
    varied: tuple[str, ...]
    """The fields that take more than one value (they name the cases)."""
    cases: tuple[Case, ...]


def _field_problem(scenario: Scenario, data: Any, loc: Loc) -> str | None:
    """Why ``loc`` is not a field of the scenario (``None`` when it is one)."""
    model: Any = scenario
    current = data
    for n, part in enumerate(loc):
        here = format_loc(loc[:n]) if n else "the scenario"
        last = n == len(loc) - 1
        if isinstance(model, BaseModel):
            fields = type(model).model_fields
            if not isinstance(part, str) or part not in fields:
                return f"{here} has no field {part!r}, expected one of {', '.join(fields)}"
            model = getattr(model, part)
            if isinstance(current, dict) and part in current:
                current = current[part]
            elif not last:
                if model is None:
                    return f"{format_loc(loc[: n + 1])} is not set in the base scenario"
                current = None
        elif isinstance(model, dict):
            if part not in model:
                keys = ", ".join(repr(k) for k in model) or "none"
                return f"{here} has no key {part!r} (keys: {keys})"
            model = model[part]
            current = current[part] if isinstance(current, dict) else None
        elif isinstance(model, (list, tuple)):
            if not isinstance(part, int) or not 0 <= part < len(model):
                return f"{here} has {len(model)} items, expected an index 0 to {len(model) - 1}"
            model = model[part]
            current = current[part] if isinstance(current, list) else None
        else:
            return f"{here} is a value, not a group of fields"
    return None


def _set(data: dict, loc: Loc, value: Any) -> None:
    target: Any = data
    for part in loc[:-1]:
        target = target[part]
    target[loc[-1]] = copy.deepcopy(value)


def _load_base(path: Path) -> tuple[LoadedDocument, LoadedScenario, Scenario]:
    """The base's document, the base validated in full, and the base as written: layouts not
    yet expanded into supports and spans, so that a sweep may vary a layout's fields (each
    case's layouts are expanded when the case is validated)."""
    doc = load_document(path)
    as_written = check_document(doc)
    scenario = validate_document(doc, as_written)
    loaded = LoadedScenario(scenario=scenario, path=path.resolve(), files=tuple(doc.files))
    return doc, loaded, as_written


def load_sweep(path: str | Path) -> Sweep:
    """Load a sweep file, check its field paths against the base scenario, expand the cases.

    Every case is validated as a scenario; a problem in a value that the sweep sets is reported
    at that value's line in the sweep file, any other with the grid entries that made the case.

    Raises
    ------
    ScenarioError
        With one ``file:line:col: field.path: message`` line per problem (exit status 2).
    """
    plan = plan_sweep(path)
    cases, errors = [], []
    for case, problems in plan.iter_cases():
        if case is not None:
            cases.append(case)
        elif add_problems(errors, problems):
            break
    if errors:
        raise ScenarioError(errors)
    return Sweep(
        spec=plan.spec,
        path=plan.path,
        base=plan.base,
        fields=plan.fields,
        varied=plan.varied,
        cases=tuple(cases),
    )


def add_problems(errors: list[str], problems: list[str]) -> bool:
    """Add a case's problem lines not yet reported (one per place and message); True once
    :data:`MAX_CASE_ERRORS` are there."""
    for line in problems:
        if not any(e.split(" (case ")[0] == line.split(" (case ")[0] for e in errors):
            errors.append(line)
    return len(errors) >= MAX_CASE_ERRORS


@dataclass(frozen=True)
class SweepPlan:
    """A sweep file checked up to its cases (schema, field paths against the base, case ids);
    the cases are made and validated one at a time by :meth:`iter_cases`."""

    spec: SweepSpec
    path: Path
    base: Path
    fields: tuple[str, ...]
    varied: tuple[str, ...]
    ids: tuple[str, ...]
    """The case ids, in the order of the cases."""
    combos: tuple[tuple[tuple[str, Any, int], ...], ...]
    """Per case: (field path, value, index in its list) of every grid and zip field."""
    doc: LoadedDocument = field(repr=False)
    base_doc: LoadedDocument = field(repr=False)
    base_data: dict = field(repr=False)
    locs: dict[str, Loc] = field(repr=False)
    inputs: dict[str, str] = field(repr=False)

    @property
    def n_cases(self) -> int:
        return len(self.ids)

    def iter_cases(self) -> Iterator[tuple[Case | None, list[str]]]:
        """Each case in order: ``(case, [])``, or ``(None, problems)`` for an invalid one
        (``file:line:col: field.path: message (case …)`` lines)."""
        section_of = {
            p: s for s, entries in _sections(self.spec) for p in entries if p in self.fields
        }
        for case_id, combo in zip(self.ids, self.combos, strict=True):
            # the resolved base holds JSON types only: marshal copies it exactly, and fast
            data = marshal.loads(marshal.dumps(self.base_data))
            for p, value, _ in combo:
                _set(data, self.locs[p], value)
            data["name"] = case_id
            try:
                # the base's marks serve a valid case; an invalid one is validated again below
                # with the marks of the values the sweep set, for located messages
                scenario = validate_document(
                    LoadedDocument(data=data, marks=self.base_doc.marks, files=self.base_doc.files)
                )
            except ScenarioError:
                yield None, self._problems(case_id, combo, data, section_of)
                continue
            values = {p: v for p, v, _ in combo}
            yield Case(case_id, scenario, values, self.inputs), []

    def _problems(
        self, case_id: str, combo: tuple, data: dict, section_of: dict[str, str]
    ) -> list[str]:
        marks = dict(self.base_doc.marks)
        where = []
        for p, value, i in combo:
            loc = self.locs[p]
            for k in [k for k in marks if k[: len(loc)] == loc]:
                del marks[k]
            src = ("sweep", section_of[p], p, i)
            for k, m in self.doc.marks.items():
                if k[: len(src)] == src:
                    marks[(*loc, *k[len(src) :])] = m
            where.append(f"{p}={json.dumps(value)} at {self.doc.mark(src)}")
        case_doc = LoadedDocument(data=data, marks=marks, files=list(self.base_doc.files))
        try:
            validate_document(case_doc)
        except ScenarioError as exc:
            messages = exc.messages
        else:  # pragma: no cover - the same data failed a moment ago
            messages = [f"{self.doc.mark(())}: (document): invalid case"]
        out = []
        for line in messages:
            if not line.startswith(str(Path(display_path(self.path)))):
                out.append(f"{line} (case {case_id}: {', '.join(where) or 'the base'})")
            else:
                out.append(f"{line} (case {case_id})")
        return out


def _named_field(text: str, locs: dict[str, Loc]) -> str | None:
    """The grid or zip path that ``text`` names (another spelling of one path counts)."""
    loc = parse_field_path(text)
    return next((p for p, q in locs.items() if q == loc), None)


def _template_ids(doc: LoadedDocument, spec: SweepSpec, combos: list, locs: dict) -> list[str]:
    """The case ids of ``sweep.case_id``; a located error where they cannot name the cases."""
    mark = f"{doc.mark(('sweep', 'case_id'))}: sweep.case_id"
    slot_of, problems = {}, []
    for text in template_fields(spec.case_id or ""):
        slot_of[text] = _named_field(text, locs)
        if slot_of[text] is None:
            problems.append(
                f"{mark}: {{{text}}} is not a grid or zip field of this sweep, expected one of "
                + (", ".join(locs) or "none (the sweep has no grid or zip)")
            )
    if problems:
        raise ScenarioError(problems)
    try:
        ids = template_ids(spec.case_id or "", combos, slot_of)
    except ValueError as exc:
        raise ScenarioError(f"{mark}: {exc}") from None
    why = id_problem(ids, combos)
    if why:
        raise ScenarioError(f"{mark}: {why}")
    return ids


def _sections(spec: SweepSpec) -> list[tuple[str, dict[str, list[Any]]]]:
    """The fields that vary, by the part of the sweep file that sets them: ``grid``, the seeds
    of ``monte_carlo`` (``first … first + n − 1``, one more axis of the product) and ``zip``."""
    out = [("grid", spec.grid)]
    mc = spec.monte_carlo
    if mc is not None:
        out.append(("monte_carlo", {mc.field: list(range(mc.first, mc.first + mc.n))}))
    out.append(("zip", spec.zip_))
    return out


def _all_values(spec: SweepSpec) -> dict[str, list[Any]]:
    """Field path → the values it takes, of every part (:func:`_sections`)."""
    return {p: v for _, entries in _sections(spec) for p, v in entries.items()}


def _check_plot_fields(doc: LoadedDocument, spec: SweepSpec, varied: tuple[str, ...]) -> None:
    """``sweep.plot_x``: a varied field of numbers; ``sweep.plot_panels``: other varied fields
    (each spelt as in the grid or zip)."""
    values = _all_values(spec)
    expected = f"expected one of {', '.join(varied) or 'none (nothing varies)'}"
    problems = []
    if spec.samples is not None:
        mark = f"{doc.mark(('sweep', 'samples'))}: sweep.samples"
        if spec.samples not in varied:
            problems.append(f"{mark}: {spec.samples} is not a varied field, {expected}")
        elif spec.samples == spec.plot_x or spec.samples in spec.plot_panels:
            problems.append(
                f"{mark}: {spec.samples} is plot_x or a plot panel; random samples are shown as "
                "distributions, expected another field there"
            )
    if spec.plot_x is not None:
        mark = f"{doc.mark(('sweep', 'plot_x'))}: sweep.plot_x"
        if spec.plot_x not in varied:
            problems.append(f"{mark}: {spec.plot_x} is not a varied field, {expected}")
        elif not all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in values[spec.plot_x]
        ):
            problems.append(f"{mark}: {spec.plot_x} takes values that are not numbers")
    for i, text in enumerate(spec.plot_panels):
        mark = f"{doc.mark(('sweep', 'plot_panels', i))}: sweep.plot_panels"
        if text not in varied:
            problems.append(f"{mark}: {text} is not a varied field, {expected}")
        elif text == spec.plot_x:
            problems.append(f"{mark}: {text} is plot_x, expected another varied field")
    if problems:
        raise ScenarioError(problems)


def plan_sweep(path: str | Path) -> SweepPlan:
    """Load a sweep file and check everything but the cases themselves (see :func:`load_sweep`).

    Raises
    ------
    ScenarioError
        With one ``file:line:col: field.path: message`` line per problem (exit status 2).
    """
    path = Path(path)
    doc = load_document(path)
    if not isinstance(doc.data, dict):
        raise ScenarioError(f"{doc.mark(())}: (document): expected a mapping with a sweep key")
    try:
        spec = SweepFile.model_validate(doc.data).sweep
    except ValidationError as exc:
        raise ScenarioError(validation_messages(exc, doc)) from None
    base_path = (path.resolve().parent / spec.base).resolve()
    base_mark = doc.mark(("sweep", "base"))
    if not base_path.is_file():
        raise ScenarioError(
            f"{base_mark}: sweep.base: file {display_path(base_path)} not found, expected a "
            "scenario file (relative to the sweep file)"
        )
    try:
        base_doc, base, base_written = _load_base(base_path)
    except ScenarioError as exc:
        raise ScenarioError(
            [f"{base_mark}: sweep.base: the base scenario is invalid:", *exc.messages]
        ) from None
    base_data = resolved_dict(base_written)

    sections = _sections(spec)
    problems = []
    locs: dict[str, Loc] = {}
    for section, entries in sections:
        for text in entries:
            loc = parse_field_path(text)
            locs[text] = loc
            if loc == ("name",):
                why = "the case id names each case, expected another field"
            else:
                why = _field_problem(base_written, base_data, loc)
            at = ("sweep", section, "field" if section == "monte_carlo" else text)
            if why:
                problems.append(f"{doc.mark(at)}: sweep.{section}: {why}")
    grid = {p: v for s, entries in sections if s != "zip" for p, v in entries.items()}
    paths = [*grid, *spec.zip_]
    for a in paths:
        for b in paths:
            if a != b and locs[b][: len(locs[a])] == locs[a]:
                problems.append(
                    f"{doc.mark(('sweep', 'zip' if b in spec.zip_ else 'grid', b))}: sweep: "
                    f"{b} lies inside {a}, expected fields that do not overlap"
                )
    if problems:
        raise ScenarioError(problems)

    # axes of the product: one per grid field, one for all zip fields together
    axes: list[list[list[tuple[str, Any, int]]]] = [
        [[(p, v, i)] for i, v in enumerate(values)] for p, values in grid.items()
    ]
    if spec.zip_:
        n = len(next(iter(spec.zip_.values())))
        axes.append([[(p, vs[i], i) for p, vs in spec.zip_.items()] for i in range(n)])
    combos = [tuple(itertools.chain.from_iterable(c)) for c in itertools.product(*axes)]
    varied = tuple(p for p in paths if len(_all_values(spec)[p]) > 1)
    _check_plot_fields(doc, spec, varied)
    if spec.case_id is None:
        ids = case_ids(combos, varied)
    else:
        ids = _template_ids(doc, spec, combos, locs)
    inputs = {display_path(path): hashlib.sha256(path.read_bytes()).hexdigest()}
    inputs.update(base.input_hashes())
    return SweepPlan(
        spec=spec,
        path=path.resolve(),
        base=base_path,
        fields=tuple(paths),
        varied=varied,
        ids=tuple(ids),
        combos=tuple(combos),
        doc=doc,
        base_doc=base_doc,
        base_data=base_data,
        locs=locs,
        inputs=inputs,
    )
