"""Property tests: randomly mutated scenarios load cleanly or fail with ScenarioError lines only."""

import math
import re
from pathlib import Path

import yaml
from builders import SCENARIOS
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.errors import ScenarioError
from ocl_sim.spec.files import resolved_dict

BASES = [load_scenario(p).scenario for p in sorted(SCENARIOS.glob("annexA_id*.yaml"))]
LINE = re.compile(r"^[^:]+:\d+:\d+: (\S+|\S*\[\".*\"\]\S*): .+$")

junk = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**12), max_value=10**12),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=8),
    st.lists(st.integers(min_value=-3, max_value=3), max_size=3),
    st.dictionaries(st.text(max_size=4), st.integers(), max_size=2),
    st.just(math.nan),
    st.just(-1.0),
    st.just(0),
)


def _paths(data, prefix=()):
    yield prefix
    if isinstance(data, dict):
        for key, value in data.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(data, list):
        for i, value in enumerate(data):
            yield from _paths(value, (*prefix, i))


def _set(data, path, action, value):
    parent = data
    for part in path[:-1]:
        parent = parent[part]
    key = path[-1]
    if action == "delete":
        del parent[key]
    elif action == "unknown" and isinstance(parent, dict):
        parent[f"{key}_typo"] = value
    else:
        parent[key] = value


def _check(path: Path) -> None:
    try:
        load_scenario(path)
    except ScenarioError as exc:
        assert exc.messages and all(LINE.match(m) for m in exc.messages), exc.messages


@settings(
    max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    base=st.sampled_from(BASES),
    pick=st.integers(min_value=0, max_value=10**6),
    action=st.sampled_from(["replace", "delete", "unknown"]),
    value=junk,
)
def test_mutated_values_never_crash(tmp_path_factory, base, pick, action, value):
    data = resolved_dict(base)
    paths = [p for p in _paths(data) if p]
    path = paths[pick % len(paths)]
    if action == "delete" and isinstance(path[-1], int):
        action = "replace"
    _set(data, path, action, value)
    target = tmp_path_factory.mktemp("fuzz") / "case.yaml"
    target.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
    _check(target)


@settings(
    max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    base=st.sampled_from(BASES),
    position=st.integers(min_value=0, max_value=10**6),
    length=st.integers(min_value=0, max_value=5),
    insert=st.text(
        alphabet=st.sampled_from(list(":-[]{}#&*!|>'\"%@` \n\t0123456789abc")), max_size=4
    ),
)
def test_mutated_text_never_crashes(tmp_path_factory, base, position, length, insert):
    text = yaml.safe_dump(resolved_dict(base), sort_keys=False, allow_unicode=True)
    i = position % (len(text) + 1)
    mutated = text[:i] + insert + text[i + length :]
    target = tmp_path_factory.mktemp("fuzz") / "case.yaml"
    target.write_text(mutated)
    _check(target)
