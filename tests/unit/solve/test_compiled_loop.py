"""The fast steps in compiled chunks (ocl_sim.solve.compiled_loop) against the same steps one
by one from Python: the same calls in the same order, so the same numbers to the bit — on the
whole line, on a moving window, and where some steps need Python (columns wider than the
column cache's slots)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from builders import simple_line, two_mass_passage

from ocl_sim.solve import compiled_loop, dynamic, kernels, time_loop, window
from ocl_sim.solve.banded import BandedCholesky, ColumnCache
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.settings import DynamicSettings, WindowSettings

SETTINGS = DynamicSettings(1e-3, 1e6, 0.0125, 1e-4)
WINDOW = dataclasses.replace(
    SETTINGS,
    method="window",
    window=WindowSettings(
        ahead_m=60.0, behind_m=40.0, sponge_m=60.0, chunk_m=10.0, condense_every=1
    ),
)
#: The same window with its zones condensed deep inside (ocl_sim.solve.window_condensed).
CONDENSED = dataclasses.replace(
    WINDOW, window=dataclasses.replace(WINDOW.window, condense_every=4, condense_from=0.3)
)


@pytest.fixture(scope="module")
def equilibrium():
    return solve_equilibrium(simple_line(n_spans=9, h=0.25))


def _passage(equilibrium, monkeypatch, settings, compiled: bool, duration_s: float = 0.4):
    """The passage and how many steps ran from Python and in compiled chunks."""
    counts = {"python": 0, "chunks": 0}
    advance, run = time_loop.advance, compiled_loop.CompiledLoop.run

    def python_step(*args):
        counts["python"] += 1
        return advance(*args)

    def chunk(self, *args, **kwargs):
        counts["chunks"] += 1
        return run(self, *args, **kwargs)

    monkeypatch.setattr(time_loop, "advance", python_step)
    monkeypatch.setattr(compiled_loop.CompiledLoop, "run", chunk)
    if not compiled:
        monkeypatch.setattr(compiled_loop.CompiledLoop, "build", classmethod(lambda *a: None))
    sim = two_mass_passage(equilibrium, settings, duration_s)
    monkeypatch.undo()
    counts["columns"], counts["iterations"] = sim.columns_computed, sim.active_set_iterations
    return sim.series, counts


def _assert_same(a, b) -> None:
    for f in dataclasses.fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if isinstance(x, np.ndarray):
            np.testing.assert_array_equal(x, y, err_msg=f.name)
        elif isinstance(x, tuple) and x and isinstance(x[0], np.ndarray):
            for xi, yi in zip(x, y, strict=True):
                np.testing.assert_array_equal(xi, yi, err_msg=f.name)


@pytest.mark.parametrize(
    "settings", [SETTINGS, WINDOW, CONDENSED], ids=["direct", "window", "condensed"]
)
@pytest.mark.parametrize("kernel", ["two threads", "halves on one", "whole"])
def test_compiled_chunks_are_the_python_steps_to_the_bit(
    equilibrium, monkeypatch, settings, kernel
):
    """The predictor's three modes: the two halves on two threads, one after the other (the
    launch lock held elsewhere), the whole factor on one chain (no split)."""

    def passage(compiled: bool):
        if kernel == "whole":
            monkeypatch.setattr(BandedCholesky, "split_margin", lambda self: None)
        if kernel != "halves on one":
            return _passage(equilibrium, monkeypatch, settings, compiled)
        with kernels._launch:
            return _passage(equilibrium, monkeypatch, settings, compiled)

    fast, counts = passage(True)
    plain, plain_counts = passage(False)
    assert counts["python"] == 0 and counts["chunks"] >= 100  # every step compiled
    assert plain_counts["python"] == plain.time_s.size - 1 and plain_counts["chunks"] == 0
    assert (plain.contact_force_N[0] > 0).mean() > 0.9  # a passage in contact
    _assert_same(fast, plain)
    assert (counts["columns"], counts["iterations"]) == (
        plain_counts["columns"],
        plain_counts["iterations"],
    )


def test_window_moves_between_chunks(equilibrium, monkeypatch):
    moves = []
    move = window.WindowRun.move

    def counted(self, *args):
        moves.append(1)
        return move(self, *args)

    monkeypatch.setattr(window.WindowRun, "move", counted)
    _passage(equilibrium, monkeypatch, WINDOW, compiled=True)
    assert len(moves) >= 2  # 24 m travelled, 10-m chunks


def test_steps_that_need_python_run_from_python(equilibrium, monkeypatch):
    """Slots narrower than the columns: the small system hands its step back (NEED_COLUMNS),
    the chunk stops before it, the step runs from Python, the next chunk goes on."""
    caches = []

    def narrow(*args, **kwargs):
        caches.append(ColumnCache(*args, half_width=4, **kwargs))
        return caches[-1]

    def passage(compiled: bool):
        caches.clear()
        monkeypatch.setattr(dynamic, "ColumnCache", narrow)
        series, counts = _passage(equilibrium, monkeypatch, SETTINGS, compiled, duration_s=0.2)
        counts["clock"] = caches[-1].clock  # the column cache's LRU clock: one tick a step
        return series, counts

    fast, counts = passage(True)
    plain, plain_counts = passage(False)
    assert counts["clock"] == plain_counts["clock"]
    n_steps = plain.time_s.size - 1
    assert 0 < counts["python"] < n_steps and counts["chunks"] > counts["python"]
    _assert_same(fast, plain)
    # a step handed back is taken once: the same columns computed, the same iterations counted
    assert (counts["columns"], counts["iterations"]) == (
        plain_counts["columns"],
        plain_counts["iterations"],
    )


def test_windows_cut_from_the_line_are_the_windows_own_systems_to_the_bit(equilibrium, monkeypatch):
    """The window's moves cut its band and row product from the line's
    (:mod:`ocl_sim.solve.window_blocks`): the same passage as from each window's own
    sub-matrices (the blocks off), with its absorbing zones."""
    cut, cut_counts = _passage(equilibrium, monkeypatch, WINDOW, True)
    built = window.WindowRun.__init__

    def own_systems(self, *args, **kwargs):
        built(self, *args, **kwargs)
        self.blocks = None

    monkeypatch.setattr(window.WindowRun, "__init__", own_systems)
    own, own_counts = _passage(equilibrium, monkeypatch, WINDOW, True)
    assert cut_counts["chunks"] > 1  # the window moved
    _assert_same(cut, own)
    assert cut_counts == own_counts


def test_fast_windows_cut_no_sub_matrices(equilibrium, monkeypatch):
    """On the fast path a window's ``M``, ``C``, ``K`` are never cut (their band and rows come
    from the line's blocks); with the blocks off each window cuts its three."""
    calls = {"n": 0}
    cut = window._submatrix

    def counted(*args):
        calls["n"] += 1
        return cut(*args)

    monkeypatch.setattr(window, "_submatrix", counted)
    _, counts = _passage(equilibrium, monkeypatch, WINDOW, True)
    assert counts["chunks"] > 1 and calls["n"] == 0
    built = window.WindowRun.__init__

    def own_systems(self, *args, **kwargs):
        built(self, *args, **kwargs)
        self.blocks = None

    monkeypatch.setattr(window, "_submatrix", counted)
    monkeypatch.setattr(window.WindowRun, "__init__", own_systems)
    _passage(equilibrium, monkeypatch, WINDOW, True)
    assert calls["n"] > 0 and calls["n"] % 3 == 0


def test_condensed_windows_are_smaller_and_condense_nothing_at_one(equilibrium, monkeypatch):
    """The condensed passage runs on smaller windows and differs from the uncondensed one;
    ``condense_every`` 1 runs the uncondensed window, as a zone too shallow to condense does."""
    sizes = []
    opened = window.WindowRun.open

    def sized(self, *args):
        win = opened(self, *args)
        sizes.append((win.n, win.hi - win.lo, win.reduction is not None))
        return win

    monkeypatch.setattr(window.WindowRun, "open", sized)
    condensed, _ = _passage(equilibrium, monkeypatch, CONDENSED, True)
    assert any(r and n < full for n, full, r in sizes)
    plain, _ = _passage(equilibrium, monkeypatch, WINDOW, True)
    assert not np.array_equal(condensed.contact_force_N, plain.contact_force_N)
    shallow = dataclasses.replace(
        WINDOW, window=dataclasses.replace(WINDOW.window, condense_every=4, condense_from=0.999)
    )
    none, _ = _passage(equilibrium, monkeypatch, shallow, True)
    _assert_same(plain, none)
