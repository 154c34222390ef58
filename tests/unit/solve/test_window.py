"""The window's geometry: its DOF range and the absorbing zones (ocl_sim.solve.window)."""

from __future__ import annotations

import numpy as np
import pytest

from ocl_sim.solve.settings import WindowSettings
from ocl_sim.solve.window import sponge_damping_per_s, window_range


def test_the_damping_grows_with_the_square_of_the_depth_into_each_zone():
    x = np.linspace(0.0, 1000.0, 1001)
    s = sponge_damping_per_s(x, (0.0, 1000.0), 100.0, 4.0)
    assert s[0] == 4.0 and s[-1] == 4.0
    assert s[50] == pytest.approx(4.0 * 0.25) and s[950] == pytest.approx(4.0 * 0.25)
    assert not s[100:901].any()
    # an end at the line's own end has no zone; no zone at all without a length or damping
    assert not sponge_damping_per_s(x, (None, 1000.0), 100.0, 4.0)[:900].any()
    assert not sponge_damping_per_s(x, (0.0, 1000.0), 0.0, 4.0).any()
    assert not sponge_damping_per_s(x, (0.0, 1000.0), 100.0, 0.0).any()


def test_the_window_spans_the_train_with_its_margins_and_zones():
    x = np.repeat(np.arange(0.0, 5000.0, 0.5), 4)  # 4 DOFs per chainage, sorted
    ws = WindowSettings(ahead_m=400.0, behind_m=200.0, sponge_m=300.0, chunk_m=50.0)
    lo, hi, ends = window_range(x, 2000.0, 2200.0, ws)
    assert x[lo] == 2000.0 - 500.0 and x[lo - 1] < 1500.0
    assert x[hi - 1] == 2200.0 + 750.0 and x[hi] > 2950.0
    assert ends == (1500.0, 2950.0)
    # reaching the line's ends: clipped, and no absorbing zone there
    lo, hi, ends = window_range(x, 100.0, 4900.0, ws)
    assert (lo, hi) == (0, x.size) and ends == (None, None)


def test_window_lengths_must_be_positive():
    with pytest.raises(ValueError):
        WindowSettings(ahead_m=0.0)
    with pytest.raises(ValueError):
        WindowSettings(sponge_damping_per_s=-1.0)


def test_the_envelope_over_the_moving_part_is_the_envelope_over_every_node(tmp_path):
    from builders import short_scenario_text

    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.run.prepare import prepare
    from ocl_sim.solve.line_system import LineSystem
    from ocl_sim.solve.recording import SectionRecord

    path = tmp_path / "s.yaml"
    path.write_text(short_scenario_text("s", static=False), encoding="utf-8")
    prep = prepare(load_scenario(path).scenario)
    line = LineSystem.build(prep.equilibrium.model, prep.settings)
    section = (0.0, 1e9)
    every, part = (SectionRecord(line, section, 40) for _ in range(2))
    rng = np.random.default_rng(0)
    u = np.zeros(line.n + 1)
    u[: line.n] = rng.standard_normal(line.n)
    every.record(0, u)
    part.record(0, u)
    n = line.n
    # the window moves on three times; outside it the values change only when it moves
    for i, (lo, hi) in enumerate(
        [(0, n // 2)] * 5 + [(n // 4, 3 * n // 4)] * 5 + [(n // 2, n)] * 5
    ):
        if i % 5 == 0:
            part.moving_part(lo, hi)
            u[:lo] = rng.standard_normal(lo) * 0.5  # what the window left (held from now on)
        u[lo:hi] = rng.standard_normal(hi - lo)
        every.record(i + 1, u)
        part.record(i + 1, u)
    assert every.node_idx.size > 100
    assert np.array_equal(every.w_min, part.w_min)
    assert np.array_equal(every.w_max, part.w_max)
    assert np.array_equal(every.step_min, part.step_min)


def test_a_window_smaller_than_the_measured_one_gets_an_advisory():
    from ocl_sim.assess.discretisation import window_advisories

    assert window_advisories("window", WindowSettings()) == ()
    assert window_advisories("direct", WindowSettings(ahead_m=10.0)) == ()
    (line,) = window_advisories("window", WindowSettings(ahead_m=100.0, sponge_damping_per_s=1.0))
    assert "ahead_m 100 < 400" in line and "sponge_damping_per_s x sponge_m 600" in line
    assert "behind_m" not in line and "solver.method direct" in line
    # longer and stronger than the defaults: nothing to say
    assert window_advisories("window", WindowSettings(behind_m=500.0, sponge_m=900.0)) == ()
    # the zones condensed as measured, or not at all: nothing to say; coarser or nearer the
    # zone's inner edge: an advisory
    for every in (1, 4, 8):
        assert window_advisories("window", WindowSettings(condense_every=every)) == ()
    (line,) = window_advisories("window", WindowSettings(condense_every=16, condense_from=0.1))
    assert "condense_every 16 > 8" in line and "condense_from 0.1 < 0.3" in line
    with pytest.raises(ValueError, match="condense_every"):
        WindowSettings(condense_every=0)


def test_the_scenario_s_window_defaults_are_the_solver_s():
    from dataclasses import asdict

    from ocl_sim.spec.solver import WindowSpec

    assert WindowSpec().model_dump() == asdict(WindowSettings())
