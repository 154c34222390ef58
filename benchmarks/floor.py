"""Floors of one time step at the reference discretisation (issue 19): what a step costs at least.

Prints one JSON line for a scenario's line (default ``scenarios/annexA_id2.yaml``) with

1. ``modes_below``: the number of modes of the linear line (droppers taut, the static
   tension's stiffness) below each cut-off frequency, by a Sturm count
   (:func:`ocl_sim.solve.modes.modes_below`), and
   ``modal_basis_MB``: what a basis of that many modes takes on every DOF of the line
   (``n × N × 8`` bytes), the memory a modal superposition of the whole line would hold;
2. ``substitution_ns_per_row``: LAPACK's banded back-substitution (``dpbtrs``, forward and
   back) of the line's factor per row and sweep, median of 300, and ``substitution_ms`` for
   the step's DOFs;
3. ``bytes_per_step_MB``: what one time step streams at the least — the factor twice (forward
   and back), ``[M C]`` once in CSR, eight passes over a line vector (``[pM; pC]`` read, the
   predictor written, the Newmark recurrence reading three and writing two) — and
   ``read_GB_s``: the machine's read bandwidth for a working set of that size (``numpy``'s
   sum over a buffer of that many bytes, median of 200); their ratio ``memory_floor_ms`` is a
   lower bound of a step's linear algebra however it is compiled, and
   ``realtime_bound`` = ``time_step_s / memory_floor`` the real-time factor it allows (the
   contact, the droppers, the recording and Python's share come on top);
4. with ``--compiled``: the same substitution on the step's DOFs by the solver's compiled
   kernels (:mod:`ocl_sim.solve.kernels`), on one chain and as its two independent halves on
   two threads and on one (:func:`compiled_substitution_ms`), and the whole predictor of a
   fast step as the solver runs it, the product ``M pM + C pC`` formed in the forward sweep
   (:func:`compiled_predictor_ms`; through ``solve_product``, which also puts ``pM`` and
   ``pC`` into pairs for the kernels in each call, one pass the compiled loop does not make),
   with ``predictor_realtime_bound`` = ``time_step_s / predictor_ms``: the real-time factor
   the step could reach if nothing else in it cost.

Usage: ``python benchmarks/floor.py [SCENARIO] [--method direct|window] [--cutoffs-Hz 20 50
100] [--compiled]``. The figures and what they mean for issue 19 are in docs/benchmarks.md
("The floor of a step").
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace

import numpy as np
import scipy.sparse as sp
from scipy.linalg import lapack


def read_bandwidth_GB_s(n_bytes: int, repeats: int = 200) -> float:
    """Median read rate of ``numpy.sum`` over a buffer of ``n_bytes`` [GB/s]."""
    a = np.random.default_rng(0).standard_normal(max(n_bytes // 8, 1))
    a.sum()
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        a.sum()
        times.append(time.perf_counter() - t)
    return a.nbytes / float(np.median(times)) / 1e9


def compiled_substitution_ms(A, repeats: int = 500) -> dict[str, float]:
    """The substitution of ``A x = b`` by the solver's compiled kernels
    (:class:`ocl_sim.solve.kernels.CompiledSubstitution`), median [ms]: on one chain over all
    rows, and as its two independent halves on two threads (and one after the other on one);
    each checked against LAPACK's ``dpbtrs`` (1e-12 of the solution's largest entry)."""
    from ocl_sim.solve.banded import BandedCholesky
    from ocl_sim.solve.kernels import CompiledSubstitution

    factor = BandedCholesky(A)
    sub = CompiledSubstitution(factor._band, factor.factor, factor.split_margin())
    b = np.random.default_rng(0).standard_normal(factor.n)
    ref, _ = lapack.dpbtrs(factor.factor, b.copy(), lower=1)

    def halves(threads: int):
        def solve(x: np.ndarray) -> None:
            sub.threads = threads
            sub._two(x)

        return solve

    runs = {"one_chain_ms": sub._one}
    if sub.split:
        runs |= {"two_threads_ms": halves(2), "halves_one_thread_ms": halves(1)}
    out = {"split_margin_rows": sub.margin if sub.split else None}
    for name, solve in runs.items():
        x = b.copy()
        solve(x)
        if np.abs(x - ref).max() > 1e-12 * np.abs(ref).max():
            raise RuntimeError(f"{name}: the compiled substitution disagrees with dpbtrs")
        times = []
        for _ in range(repeats):
            x = b.copy()
            t = time.perf_counter()
            solve(x)
            times.append(time.perf_counter() - t)
        out[name] = round(float(np.median(times)) * 1e3, 4)
    return out


def compiled_predictor_ms(A, M, C, repeats: int = 500) -> dict[str, float]:
    """The whole predictor of a fast step as the solver runs it: ``A⁻¹ (M pM + C pC)``, the
    product formed inside the forward sweep, both halves on two threads
    (:meth:`ocl_sim.solve.kernels.CompiledSubstitution.solve_product`), median [ms]; checked
    against scipy's product and LAPACK's ``dpbtrs`` (1e-12 of the solution's largest entry)."""
    from ocl_sim.solve.banded import BandedCholesky
    from ocl_sim.solve.kernels import CompiledSubstitution, RowProduct

    factor = BandedCholesky(A)
    sub = CompiledSubstitution(factor._band, factor.factor, factor.split_margin())
    n = factor.n
    S = sp.hstack([M, C]).tocsr()
    S.sum_duplicates()
    S.sort_indices()
    product = RowProduct(S.indptr, S.indices, S.data, n)
    rng = np.random.default_rng(1)
    pM, pC = rng.standard_normal(n), rng.standard_normal(n)
    ref, _ = lapack.dpbtrs(factor.factor, S @ np.concatenate([pM, pC]), lower=1)
    out = np.empty(n)
    sub.solve_product(product, pM, pC, out)
    if np.abs(out - ref).max() > 1e-12 * np.abs(ref).max():
        raise RuntimeError("the compiled predictor disagrees with scipy's product and dpbtrs")
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        sub.solve_product(product, pM, pC, out)
        times.append(time.perf_counter() - t)
    return {
        "predictor_ms": round(float(np.median(times)) * 1e3, 4),
        "predictor_min_ms": round(float(np.min(times)) * 1e3, 4),
        "predictor_ns_per_row": round(float(np.median(times)) / n * 1e9, 2),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="scenarios/annexA_id2.yaml")
    parser.add_argument("--method", choices=("direct", "window"), default=None)
    parser.add_argument("--cutoffs-Hz", type=float, nargs="+", default=[20.0, 50.0, 100.0])
    parser.add_argument("--compiled", action="store_true", help="numba kernel too")
    args = parser.parse_args(argv)

    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.run.prepare import prepare, simulate_scenario
    from ocl_sim.solve.line_system import LineSystem, chainage_of_dofs
    from ocl_sim.solve.modes import modes_below
    from ocl_sim.solve.window import window_range

    sc = load_scenario(args.scenario).scenario
    method = args.method or sc.solver.method
    # the whole line's factor (the direct method's): its substitution per row is the window's
    sc = sc.model_copy(update={"solver": sc.solver.model_copy(update={"method": "direct"})})
    prep = prepare(sc)
    prep.plan = replace(prep.plan, duration_s=0.05)
    sim = simulate_scenario(prep, keep_system=True)
    factor = sim.factor
    line = LineSystem.build(prep.equilibrium.model, prep.settings)
    n_line = line.n
    n, lo, hi = n_line, 0, n_line
    if method == "window":  # the DOFs of a window in the middle of the line
        x = chainage_of_dofs(prep.equilibrium.model)[line.perm]
        spread = max(p.distance_m for p in sc.operation.train)
        mid = 0.5 * (x[0] + x[-1])
        lo, hi, _ = window_range(x, mid - spread, mid, prep.settings.window)
        n = hi - lo

    model = prep.equilibrium.model
    modes = {f"{f:g}": modes_below(model, f) for f in args.cutoffs_Hz}
    basis_MB = {f: round(n_line * m * 8 / 1e6, 1) for f, m in modes.items()}

    rng = np.random.default_rng(0)
    b = rng.standard_normal(factor.n)
    times = []
    for _ in range(300):  # LAPACK's substitution (the solver's own may be compiled)
        x = b.copy()
        t = time.perf_counter()
        lapack.dpbtrs(factor.factor, x, lower=1, overwrite_b=1)
        times.append(time.perf_counter() - t)
    solve_s = float(np.median(times))

    # [M C] of the DOFs a step works on (the window's: the line's per DOF, scaled)
    nnz_S = int(round((line.M.nnz + line.C.nnz) * n / n_line))
    bytes_step = 2 * (factor.kd + 1) * n * 8 + nnz_S * 12 + (n + 1) * 4 + 8 * n * 8
    bw = read_bandwidth_GB_s(bytes_step)
    floor_ms = bytes_step / (bw * 1e9) * 1e3
    dt = prep.settings.time_step_s
    out = {
        "scenario": sc.name,
        "method": method,
        "line_dofs": n_line,
        "step_dofs": n,
        "bandwidth": factor.kd,
        "modes_below": modes,
        "modal_basis_MB": basis_MB,
        "substitution_ns_per_row": round(solve_s / (2 * factor.n) * 1e9, 2),
        "substitution_ms": round(solve_s * n / factor.n * 1e3, 4),
        "bytes_per_step_MB": round(bytes_step / 1e6, 2),
        "read_GB_s": round(bw, 2),
        "memory_floor_ms": round(floor_ms, 4),
        "realtime_bound": round(dt * 1e3 / floor_ms, 2),
        "substitution_realtime_bound": round(dt / (solve_s * n / factor.n), 2),
    }
    if args.compiled:
        from ocl_sim.solve.settings import HHTCoefficients

        coef = HHTCoefficients.hht(dt, prep.settings.hht_alpha)
        A = sp.csr_matrix(coef.effective(line.M, line.C, line.K))
        out["compiled"] = compiled_substitution_ms(sp.csr_matrix(A[lo:hi, lo:hi]))
        pred = compiled_predictor_ms(
            sp.csr_matrix(A[lo:hi, lo:hi]),
            sp.csr_matrix(line.M[lo:hi, lo:hi]),
            sp.csr_matrix(line.C[lo:hi, lo:hi]),
        )
        pred["predictor_realtime_bound"] = round(dt * 1e3 / pred["predictor_ms"], 2)
        out["compiled"] |= pred
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
