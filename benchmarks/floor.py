"""Floors of one time step at the reference discretisation (issue 19): what a step costs at least.

Prints one JSON line for a scenario's line (default ``scenarios/annexA_id2.yaml``) with

1. ``modes_below``: the number of modes of the linear line (droppers taut, the static
   tension's stiffness) below each cut-off frequency, by a Sturm count
   (:func:`ocl_sim.solve.modes.modes_below`), and
   ``modal_basis_MB``: what a basis of that many modes takes on every DOF of the line
   (``n × N × 8`` bytes), the memory a modal superposition of the whole line would hold;
2. ``substitution_ns_per_row``: the banded back-substitution of the run's factor (LAPACK
   ``dpbtrs``, forward and back) per row and sweep, median of 300;
3. ``bytes_per_step_MB``: what one time step streams at the least — the factor twice (forward
   and back), ``[M C]`` once in CSR, eight passes over a line vector (``[pM; pC]`` read, the
   predictor written, the Newmark recurrence reading three and writing two) — and
   ``read_GB_s``: the machine's read bandwidth for a working set of that size (``numpy``'s
   sum over a buffer of that many bytes, median of 200); their ratio ``memory_floor_ms`` is a
   lower bound of a step's linear algebra however it is compiled, and
   ``realtime_bound`` = ``time_step_s / memory_floor`` the real-time factor it allows (the
   contact, the droppers, the recording and Python's share come on top);
4. with ``--compiled`` (needs numba, not a dependency of ocl-sim): the same substitution on
   the step's DOFs by compiled kernels, on one chain and as two independent halves on two
   threads (:func:`compiled_substitution_ms`): what a compiled step could substitute in.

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


def _band_factor(A) -> np.ndarray:
    """LAPACK lower band Cholesky factor of a sparse SPD matrix numbered by chainage."""
    from scipy.linalg import lapack

    coo = sp.coo_matrix(A)
    low = coo.row >= coo.col
    kd = int(np.max(coo.row[low] - coo.col[low]))
    ab = np.zeros((kd + 1, A.shape[0]), order="F")
    np.add.at(ab, (coo.row[low] - coo.col[low], coo.col[low]), coo.data[low])
    cb, info = lapack.dpbtrf(ab, lower=1)
    if info != 0:
        raise RuntimeError("the effective matrix is not positive definite")
    return np.asfortranarray(cb)


def compiled_substitution_ms(A, margin: int = 256, repeats: int = 500) -> dict[str, float]:
    """The substitution of ``A x = b`` by compiled kernels (numba), median [ms]: one chain
    over all rows, and two halves on two threads.

    The kernels are row-oriented, unrolled for the half-bandwidth, with the reciprocal
    diagonal and the recurrence's last term added last. The halves are independent solves
    of the diagonal blocks ``A[0 : h + margin]`` and ``A[h − margin : n]``, each kept on its
    own half: exact to round-off because a column of the inverse of the effective matrix
    decays geometrically (the mass term dominates, :mod:`ocl_sim.solve.banded`) — checked
    here against LAPACK's ``dpbtrs`` (1e-12 of the solution's largest entry).
    """
    import numba
    from scipy.linalg import lapack

    cb = _band_factor(A)
    kd, n = cb.shape[0] - 1, cb.shape[1]
    far_f = " + ".join(f"R[i, {k}] * y[p - {k + 1}]" for k in range(kd - 1, 0, -1)) or "0.0"
    far_b = " + ".join(f"cb[{k}, j] * y[j + {k}]" for k in range(kd, 1, -1)) or "0.0"
    src = f"""
def fwd(R, invd, y):
    for i in range(invd.size):
        p = {kd} + i
        y[p] = (y[p] - ({far_f}) - R[i, 0] * y[p - 1]) * invd[i]

def bwd(cb, invd, y):
    for j in range(invd.size - 1, -1, -1):
        y[j] = (y[j] - ({far_b}) - cb[1, j] * y[j + 1]) * invd[j]
"""
    space: dict = {}
    exec(src, space)  # noqa: S102 - the kernel's text is generated above, for this kd
    fwd = numba.njit(boundscheck=False, nogil=True)(space["fwd"])
    bwd = numba.njit(boundscheck=False, nogil=True)(space["bwd"])

    def part(a: int, b: int):
        c = _band_factor(A[a:b, a:b])
        if c.shape[0] < kd + 1:
            c = np.asfortranarray(np.vstack([c, np.zeros((kd + 1 - c.shape[0], c.shape[1]))]))
        m = b - a
        R = np.zeros((m, kd))  # R[i, k] = L[i, i − 1 − k]
        for k in range(kd):
            R[k + 1 :, k] = c[k + 1 : k + 2, : m - k - 1].ravel()
        return R, 1.0 / c[0], c, np.zeros(m + 2 * kd)

    @numba.njit(parallel=True, nogil=True)
    def two(R0, i0, c0, y0, R1, i1, c1, y1):
        for t in numba.prange(2):
            if t == 0:
                fwd(R0, i0, y0)
                bwd(c0, i0, y0[kd:])
            else:
                fwd(R1, i1, y1)
                bwd(c1, i1, y1[kd:])

    whole = part(0, n)
    h = n // 2
    p0, p1 = part(0, h + margin), part(h - margin, n)

    def one_chain(x: np.ndarray) -> None:
        R, invd, c, y = whole
        y[kd : kd + n] = x
        fwd(R, invd, y)
        bwd(c, invd, y[kd:])
        x[:] = y[kd : kd + n]

    def two_threads(x: np.ndarray) -> None:
        p0[3][kd : kd + h + margin] = x[: h + margin]
        p1[3][kd : kd + n - h + margin] = x[h - margin :]
        two(*p0, *p1)
        x[:h] = p0[3][kd : kd + h]
        x[h:] = p1[3][kd + margin : kd + margin + n - h]

    b = np.random.default_rng(0).standard_normal(n)
    ref, _ = lapack.dpbtrs(cb, b.copy(), lower=1)
    out = {}
    for name, solve in (("one_chain_ms", one_chain), ("two_threads_ms", two_threads)):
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
    for _ in range(300):
        x = b.copy()
        t = time.perf_counter()
        factor.solve_inplace(x)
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
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
