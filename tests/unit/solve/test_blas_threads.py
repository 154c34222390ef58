"""The solver's time loop runs with one BLAS thread (``ocl_sim.solve.dynamic._time_loop``):
its vectors and banded back-substitutions are too small to share, and on a busy machine the
threads' waiting made each step six times slower (docs/benchmarks.md, issue 19). The limit holds
inside the loop only and is lifted after it."""

import numpy as np
from builders import simple_line
from threadpoolctl import threadpool_info

from ocl_sim.solve.dynamic import simulate
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.settings import DynamicSettings, PantographInput


def _blas_threads() -> list[int]:
    return [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]


def test_the_time_loop_runs_with_one_blas_thread_and_restores_the_pool_after():
    before = _blas_threads()
    eq = solve_equilibrium(simple_line(n_spans=5, h=0.5))
    seen: list[list[int]] = []

    def monitor(i, *_):
        if i in (1, 50):
            seen.append(_blas_threads())

    pant = PantographInput(
        "p",
        np.diag([7.5, 15.0]),
        np.diag([45.0, 100.0]),
        np.array([[7000.0, -7000.0], [-7000.0, 7160.0]]),
        120.0,
        60.0,
    )
    simulate(
        eq.model,
        eq.dropper_reference_tension_N,
        eq.w_m,
        [pant],
        50.0,
        0.1,
        DynamicSettings(1e-3, 1e6, 0.0125, 1e-4),
        monitor=monitor,
    )
    assert seen and all(threads and set(threads) == {1} for threads in seen), seen
    assert _blas_threads() == before
