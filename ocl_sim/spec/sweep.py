"""The sweep file: a base scenario and the field values that vary (``ocl sweep``, docs/sweeps.md).

```
# yaml-language-server: $schema=../../schemas/sweep.schema.json
sweep:
  name: speed-study
  base: ../annexA_id1.yaml          # relative to the sweep file
  grid:                             # Cartesian product
    operation.speed_kmh: [250, 275, 300]
  zip: {}                           # lists that vary together (all of one length)
```

Keys of ``grid`` and ``zip`` are field paths as ``ocl show`` prints them and errors name them
(:func:`ocl_sim.spec.locations.format_loc`): ``operation.speed_kmh``,
``operation.train[1].distance_m``, ``catenary.dropper_tables["B.11"].lengths_m``. This module
only describes the file; whether a path exists in the base scenario and whether every case is a
valid scenario is checked by :func:`ocl_sim.batch.plan.load_sweep`.
"""

import json
import re
from typing import Annotated, Any

from pydantic import AfterValidator, Field, field_validator, model_validator

from ocl_sim.results.pantograph_results import PantographResult
from ocl_sim.spec.base import StrictModel

__all__ = [
    "METRICS",
    "FieldPath",
    "MonteCarloSpec",
    "SweepFile",
    "SweepSpec",
    "parse_field_path",
    "template_fields",
]

_TOKEN = re.compile(
    r"""(?P<name>[A-Za-z_][A-Za-z0-9_]*)      # a field name
      | \[(?P<index>\d+)\]                    # a list item
      | \[(?P<key>"(?:[^"\\]|\\.)*")\]        # a quoted mapping key
      | (?P<dot>\.)""",
    re.VERBOSE,
)


def parse_field_path(text: str) -> tuple[str | int, ...]:
    """Parse ``a.b[2].c`` or ``x["B.11"].y`` into a location tuple (``('a', 'b', 2, 'c')``).

    Raises
    ------
    ValueError
        If ``text`` is not a field path.
    """
    loc: list[str | int] = []
    pos = 0
    expect_name = True  # at the start and after a dot a plain name must follow
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            raise ValueError(
                f"{text!r} is not a field path (at character {pos + 1}), expected names "
                'joined by dots, list items as name[0], keys as name["B.11"]'
            )
        if m.group("name") is not None:
            if not expect_name:
                raise ValueError(f"{text!r}: a dot is missing before {m.group('name')!r}")
            loc.append(m.group("name"))
            expect_name = False
        elif m.group("dot") is not None:
            if expect_name:
                raise ValueError(f"{text!r}: a field name is missing (at character {pos + 1})")
            expect_name = True
        elif not loc or expect_name:
            raise ValueError(f"{text!r}: a field name must come before [...]")
        elif m.group("index") is not None:
            loc.append(int(m.group("index")))
        else:
            loc.append(json.loads(m.group("key")))
        pos = m.end()
    if not loc or expect_name:
        raise ValueError(f"{text!r} is not a field path, expected e.g. operation.speed_kmh")
    return tuple(loc)


_BRACED = re.compile(r"\{([^{}]*)\}")


def template_fields(template: str) -> list[str]:
    """The field paths braced in a case-id template, in order
    (``"P{operation.speed_kmh}_{catenary.layout.span_length_m}"`` → both paths).

    Raises
    ------
    ValueError
        If a brace is unmatched, a pair of braces is empty or holds no field path.
    """
    fields = []
    for m in _BRACED.finditer(template):
        text = m.group(1).strip()
        if not text:
            raise ValueError(f"empty braces at character {m.start() + 1}, expected {{field.path}}")
        parse_field_path(text)
        fields.append(text)
    rest = _BRACED.sub("", template)
    if "{" in rest or "}" in rest:
        raise ValueError("an unmatched brace, expected {field.path} pairs")
    if not fields:
        raise ValueError("no {field.path}, expected the fields that tell the cases apart")
    return fields


def _check_template(text: str) -> str:
    template_fields(text)
    return text


def _check_path(text: str) -> str:
    parse_field_path(text)
    return text


def _check_distinct(values: list[Any]) -> list[Any]:
    seen: set[str] = set()  # a set: a list of 90,000 values is checked in linear time
    for i, v in enumerate(values):
        s = json.dumps(v, sort_keys=True)
        if s in seen:
            raise ValueError(f"value {i + 1} ({s}) is given twice, expected distinct values")
        seen.add(s)
    return values


def _check_metric(name: str) -> str:
    if name not in METRICS:
        raise ValueError(f"unknown metric {name!r}, expected one of {', '.join(METRICS)}")
    return name


#: Fields of a pantograph's results that are no column of ``summary.csv``: identity, lists and
#: tables, a location, and the mean displacement of the lowest stage.
_NOT_METRICS = frozenset(
    {
        "index",
        "name",
        "contact_point_range_per_span_mm",
        "uplift_at_supports",
        "bands",
        "histogram",
        "n_samples",
        "mean_lowest_stage_mm",
        "max_contact_point_upward_x_m",
        "spans",
        "sections",
    }
)
#: The per-pantograph numbers of ``summary.json`` that ``summary.csv`` lists as ``p<i>.<name>``:
#: fields of :class:`~ocl_sim.results.pantograph_results.PantographResult`, in their order.
METRICS = tuple(k for k in PantographResult.model_fields if k not in _NOT_METRICS)

#: A field path of the scenario language (see :func:`parse_field_path`).
FieldPath = Annotated[str, Field(min_length=1, max_length=300), AfterValidator(_check_path)]
#: A case-id template: text with braced field paths (see :func:`template_fields`).
CaseIdTemplate = Annotated[
    str, Field(min_length=1, max_length=300), AfterValidator(_check_template)
]
#: The values one field takes (at least one, all distinct).
Values = Annotated[list[Any], Field(min_length=1), AfterValidator(_check_distinct)]
#: The values of one zip field (at least one); a value may repeat where another field of the
#: group tells the rows apart (a track shared by several lines).
ZipValues = Annotated[list[Any], Field(min_length=1)]


class MonteCarloSpec(StrictModel):
    """Random samples: one more axis of the product, the field ``field`` taking the seeds
    ``first, first + 1, …, first + n − 1`` (docs/sweeps.md, "Monte Carlo")."""

    n: Annotated[int, Field(ge=2, le=10_000)]
    """Number of samples."""
    field: FieldPath = "catenary.defects.seed"
    """The seed's field path (default: the seed of the line's geometric defects)."""
    first: Annotated[int, Field(ge=0)] = 1
    """The first seed."""


class SweepSpec(StrictModel):
    """A study: one base scenario and the values its fields take."""

    name: Annotated[str, Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.\-]*$", max_length=100)]
    """Name of the study; results go to ``OUT/<name>/``."""
    description: str | None = None
    base: Annotated[str, Field(min_length=1)]
    """The base scenario file, relative to the sweep file."""
    grid: dict[FieldPath, Values] = {}
    """Field path → values; the cases are the Cartesian product of the lists."""
    zip_: Annotated[dict[FieldPath, ZipValues], Field(alias="zip")] = {}
    """Field path → values; lists of equal length that vary together (one more axis of the
    product). A list may repeat a value; the rows (the i-th value of every list) must differ."""
    plots: Annotated[list[Annotated[str, AfterValidator(_check_metric)]], Field(min_length=1)] = [
        "std_N",
        "mean_N",
        "max_N",
        "min_N",
        "contact_point_range_mm",
        "max_uplift_support_mm",
    ]
    """Per-pantograph metrics of ``summary.json`` plotted in ``index.html`` against the first
    varied field."""
    case_id: CaseIdTemplate | None = None
    """Template of the case ids, e.g. ``"P{operation.train[0].pantograph}_{operation.speed_kmh}"``:
    each braced field path (a grid or zip field) replaced by the case's value; without it the
    ids name the varied fields (docs/sweeps.md)."""
    plot_x: FieldPath | None = None
    """The varied field on the horizontal axis of the plots of ``index.html`` (numbers only);
    default the first varied field whose values are numbers."""
    plot_panels: Annotated[list[FieldPath], AfterValidator(_check_distinct)] = []
    """Varied fields that split each metric plot into panels, one per combination of their
    values; the other varied fields make the lines of a panel."""
    monte_carlo: MonteCarloSpec | None = None
    """Seeds as one more axis of the product; ``index.html`` then shows the distribution of
    each metric over them."""
    samples: FieldPath | None = None
    """A varied field whose values are random samples (e.g. a grid over
    ``catenary.defects.seed``): ``index.html`` shows the distribution of each metric over them,
    per combination of the other varied fields, and the worst sample of each check. Default:
    ``monte_carlo.field`` where ``monte_carlo`` is given."""

    @property
    def sample_field(self) -> str | None:
        """The field of the random samples (``samples``, else ``monte_carlo.field``), or None."""
        if self.samples is not None:
            return self.samples
        return None if self.monte_carlo is None else self.monte_carlo.field

    @field_validator("zip_")
    @classmethod
    def _one_length(cls, value: dict[str, list[Any]]) -> dict[str, list[Any]]:
        if len({len(v) for v in value.values()}) > 1:
            raise ValueError(
                "lists of lengths "
                + ", ".join(f"{k}: {len(v)}" for k, v in value.items())
                + "; expected lists of one length that vary together"
            )
        seen: dict[str, int] = {}
        for i, row in enumerate(zip(*value.values(), strict=True)):
            key = json.dumps(row, sort_keys=True)
            if key in seen:
                raise ValueError(
                    f"values {seen[key] + 1} and {i + 1} are the same in every list "
                    f"({', '.join(value)}), expected rows that differ in at least one field"
                )
            seen[key] = i
        return value

    @model_validator(mode="after")
    def _once(self) -> "SweepSpec":
        both = set(self.grid) & set(self.zip_)
        if both:
            raise ValueError(f"{sorted(both)[0]} is in both grid and zip, expected it in one")
        mc = self.monte_carlo
        if mc is not None and mc.field in set(self.grid) | set(self.zip_):
            raise ValueError(
                f"monte_carlo.field {mc.field} is also in grid or zip, expected it in one place"
            )
        if mc is not None and self.samples is not None and self.samples != mc.field:
            raise ValueError(
                f"samples is {self.samples}, monte_carlo.field {mc.field}: expected one field "
                "of random samples (leave samples out with monte_carlo)"
            )
        return self


class SweepFile(StrictModel):
    """The root of a sweep file."""

    sweep: SweepSpec
