"""The one reader of the standards' tables (ocl_sim.standards.source.record)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import pytest

from ocl_sim.standards.source import lookup, record


@dataclass(frozen=True)
class _Row:
    name: str
    count: int
    value: float
    maybe: float | None
    pair: tuple[float, float]
    many: tuple[float, ...]
    bands: tuple[tuple[float, float], ...]


@dataclass(frozen=True)
class _Given:
    table: str
    extra: Mapping[str, str]


ROW = {
    "name": "A.2",
    "count": 3,
    "value": 1,
    "maybe": None,
    "pair": [1, 2],
    "many": [1, 2, 3],
    "bands": [[0, 5], [5, 20]],
}


def test_each_field_is_converted_by_its_annotation():
    row = record(_Row, ROW)
    assert row == _Row("A.2", 3, 1.0, None, (1.0, 2.0), (1.0, 2.0, 3.0), ((0, 5), (5, 20)))
    assert isinstance(row.value, float) and isinstance(row.pair[0], float)
    assert isinstance(row.bands[1][1], float)


def test_renamed_optional_and_given_fields():
    data = {k: v for k, v in ROW.items() if k not in ("maybe", "value")} | {"v": 2.5}
    row = record(_Row, data, keys={"value": "v"}, optional=("maybe",), name="given")
    assert (row.name, row.value, row.maybe) == ("given", 2.5, None)


def test_a_missing_key_is_an_error_even_for_a_nullable_field():
    data = {k: v for k, v in ROW.items() if k != "maybe"}
    with pytest.raises(KeyError, match=r"_Row\.maybe: no key 'maybe'"):
        record(_Row, data)


def test_a_pair_needs_exactly_two_values():
    with pytest.raises(ValueError, match="expected 2 values, got 3"):
        record(_Row, ROW | {"pair": [1, 2, 3]})


def test_a_field_without_a_conversion_must_be_given():
    with pytest.raises(TypeError, match="no conversion"):
        record(_Given, {"table": "B.40", "extra": {}})
    assert record(_Given, {"table": "B.40"}, extra={}).extra == {}


def test_lookup_names_the_known_keys():
    with pytest.raises(KeyError, match="unknown table 'X'; known: 'A', 'B'"):
        lookup({"A": 1, "B": 2}, "X", "table")
