"""``solver.method: window`` (ocl_sim.solve.window, docs/dynamic.md "The window method").

* A window that always holds the whole line, moved on every few metres, is the direct method:
  the state it carries from one window to the next loses nothing (the same numbers to the bit).
* Its convergence in its own parameters: a family of windows scaled by ``s`` (every length
  times ``s``, the damping over ``s``: the same total attenuation over a gentler zone)
  approaches the direct method's contact force as ``s`` grows (measured: rms departure over
  σ 0.25, 0.061, 0.0027 at s = 1/8, 1/4, 1/2 of the default window on a 24-span line).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml
from builders import short_scenario_text

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.run.prepare import prepare, simulate_scenario
from ocl_sim.solve.settings import WindowSettings
from ocl_sim.spec.scenario import Scenario

#: Scales of the default window (1 850 m for one pantograph): 231, 462 and 925 m.
SCALES = (0.125, 0.25, 0.5)


def _scenario(tmp_path: Path, n_spans: int, train: list[float]) -> Scenario:
    text = short_scenario_text("window", static=False).replace(
        "uniform: {n_spans: 10}", f"uniform: {{n_spans: {n_spans}}}"
    )
    data = yaml.safe_load(text)
    force = data["operation"]["train"][0]["force"]
    data["operation"]["train"] = [
        {"pantograph": "AC", "distance_m": d, "force": force} for d in train
    ]
    path = tmp_path / "window.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return load_scenario(path).scenario


def _run(sc: Scenario, **overrides):
    prep = prepare(sc, **overrides)
    return simulate_scenario(prep), prep


@pytest.mark.parametrize("hht_alpha", [0.0, -0.1])
def test_a_window_holding_the_whole_line_is_the_direct_method_to_the_bit(
    tmp_path, hht_alpha: float
) -> None:
    """Newmark carries the state in the predictor vectors, HHT-α in u, v, a: both lose nothing."""
    sc = _scenario(tmp_path, 16, [0.0, 65.0])
    direct, _ = _run(sc, method="direct", hht_alpha=hht_alpha)
    whole = WindowSettings(ahead_m=1e4, behind_m=1e4, sponge_m=0.0, chunk_m=5.0)
    win, _ = _run(sc, method="window", window=whole, hht_alpha=hht_alpha)
    assert win.windows > 20  # it moved on, and carried the state every time
    a, b = direct.series, win.series
    assert np.array_equal(a.contact_force_N, b.contact_force_N)
    assert np.array_equal(a.support_displacement_m, b.support_displacement_m)
    assert np.array_equal(a.dropper_force_N, b.dropper_force_N)


@pytest.mark.parametrize("n_spans", [24])
def test_the_window_converges_to_the_direct_method_as_it_grows(tmp_path, n_spans: int) -> None:
    sc = _scenario(tmp_path, n_spans, [0.0])
    direct, prep = _run(sc, method="direct")
    sel = _in_section(direct, prep)
    F_ref = direct.series.contact_force_N[0, sel]
    errors = []
    for s in SCALES:
        win, _ = _run(sc, method="window", window=_scaled(s))
        assert win.windows > 1
        F = win.series.contact_force_N[0, sel]
        errors.append(float(np.sqrt(np.mean((F - F_ref) ** 2)) / F_ref.std()))
    assert errors[0] > errors[1] > errors[2], errors
    # |σ(F) − σ(F_ref)| ≤ rms(F − F_ref): the largest window is within issue 19's 0.5 % of σ
    assert errors[2] < 0.005, errors


def test_condensed_zones_converge_to_the_window_they_condense(tmp_path) -> None:
    """Condensing the zones deep inside onto every n-th bare node (``condense_every``) departs
    from the same window uncondensed by less than issue 19's 0.5 % of σ, and less the fewer
    nodes it condenses (n = 8, 4, 2; n = 1 is the window itself, to the bit:
    ``tests/unit/solve/test_compiled_loop.py``)."""
    sc = _scenario(tmp_path, 24, [0.0])
    base = _scaled(SCALES[-1])
    ref, prep = _run(sc, method="window", window=base)
    sel = _in_section(ref, prep)
    F_ref = ref.series.contact_force_N[0, sel]
    errors = []
    for n in (8, 4, 2):
        win, _ = _run(sc, method="window", window=replace(base, condense_every=n))
        F = win.series.contact_force_N[0, sel]
        errors.append(float(np.sqrt(np.mean((F - F_ref) ** 2)) / F_ref.std()))
    assert errors[0] >= errors[1] >= errors[2] > 0.0, errors
    assert errors[0] < 0.005, errors


def _scaled(s: float) -> WindowSettings:
    """The default window scaled by ``s``: every length times ``s``, the damping over ``s``."""
    d = WindowSettings()
    return WindowSettings(
        ahead_m=d.ahead_m * s,
        behind_m=d.behind_m * s,
        sponge_m=d.sponge_m * s,
        sponge_damping_per_s=d.sponge_damping_per_s / s,
        chunk_m=d.chunk_m * s,
        condense_every=1,
    )


def _in_section(sim, prep) -> np.ndarray:
    a, b = prep.plan.section_m
    x = sim.series.contact_x_m[0]
    return (x >= a) & (x <= b)
