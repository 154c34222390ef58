"""Static condensation of runs of bare wire nodes (ocl_sim.solve.zone_condensation): statically
exact, a rigid translation kept, the mass kept, and the diagonal terms' update consistent."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
from builders import simple_line

from ocl_sim.solve import zone_condensation as zc
from ocl_sim.solve.banded import lower_band
from ocl_sim.solve.condensed_blocks import (
    diagonal_update_local,
    effective_updates,
    reduced_band,
    reduced_product,
    run_places,
)
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.line_system import LineSystem
from ocl_sim.solve.settings import DynamicSettings
from ocl_sim.solve.window_condensed import _T

SETTINGS = DynamicSettings(1e-3, 1e6, 0.0125, 1e-4)
#: Round-off of a solve with the taut stiffness: its condition number (≈ 10⁶ on this line)
#: times the machine epsilon (2.2·10⁻¹⁶), with a factor 50 for the sums.
SOLVE_RTOL = 50 * 1e6 * np.finfo(float).eps


@pytest.fixture(scope="module")
def line() -> LineSystem:
    return LineSystem.build(solve_equilibrium(simple_line(n_spans=4, h=0.25)).model, SETTINGS)


def _reduced(A: sp.spmatrix, line: LineSystem, runs: zc.Runs, U) -> tuple[np.ndarray, np.ndarray]:
    """``Tᵀ A T`` on the kept DOFs (dense; for the tests) and the kept solver indices."""
    slave = np.zeros(line.n, dtype=bool)
    for S in runs.slaves:
        slave[S.ravel()] = True
    keep = np.flatnonzero(~slave)
    red = np.full(line.n, -1)
    red[keep] = np.arange(keep.size)
    Ar = A.toarray()[np.ix_(keep, keep)]
    for Mst, Ug in zip(runs.masters, U, strict=True):
        for m, u in zip(Mst, Ug, strict=True):
            Ar[np.ix_(red[m], red[m])] += u
    return Ar, keep


def _w_dofs(line: LineSystem) -> np.ndarray:
    idx = np.concatenate([line.index[w.dof_w] for w in line.model.wires])
    return idx[idx != line.ground]


def test_no_runs_when_every_node_is_kept(line):
    assert zc.runs(line, 1).count == 0
    with pytest.raises(ValueError, match="at least 1"):
        zc.runs(line, 0)


def test_runs_hold_bare_nodes_only_and_leave_every_nth(line):
    runs = zc.runs(line, 4)
    bare = zc.bare_dofs(line)
    assert runs.count > 0
    for S, Mst in zip(runs.slaves, runs.masters, strict=True):
        assert bare[S].all()
        assert S.shape[1] <= 2 * 3  # at most three nodes between two kept ones
        assert not np.isin(Mst, S).any()
    dropper_ends = np.r_[line.dropper_upper, line.dropper_lower]
    all_slaves = np.concatenate([S.ravel() for S in runs.slaves])
    assert not np.isin(dropper_ends, all_slaves).any()


def test_condensation_is_statically_exact(line):
    """For loads on the kept DOFs, the reduced stiffness gives the full system's displacement
    there, and ``X u_m`` on the condensed DOFs."""
    runs = zc.runs(line, 4)
    Kr, keep = _reduced(line.K, line, runs, zc.run_updates(line.K, runs))
    f = np.zeros(line.n)
    f[keep] = np.random.default_rng(0).standard_normal(keep.size)
    u = sp.linalg.spsolve(line.K.tocsc(), f)
    ur = np.linalg.solve(Kr, f[keep])
    np.testing.assert_allclose(ur, u[keep], rtol=0, atol=SOLVE_RTOL * abs(u).max())
    red = np.full(line.n, -1)
    red[keep] = np.arange(keep.size)
    for S, Mst, X in zip(runs.slaves, runs.masters, runs.X, strict=True):
        us = np.einsum("rsj,rj->rs", X, ur[red[Mst]])
        np.testing.assert_allclose(us, u[S], rtol=0, atol=SOLVE_RTOL * abs(u).max())


def test_a_rigid_translation_and_the_mass_are_kept(line):
    """A bare run has no spring to the ground: its masters moved by 1 move it by 1 (its
    rotations 0), so the reduced mass of a unit vertical translation is the line's."""
    runs = zc.runs(line, 4)
    for X in runs.X:
        moved = X @ np.array([1.0, 0.0, 1.0, 0.0])
        np.testing.assert_allclose(moved[:, 0::2], 1.0, rtol=0, atol=1e-9)
        np.testing.assert_allclose(moved[:, 1::2], 0.0, rtol=0, atol=1e-9)
    e = np.zeros(line.n)
    e[_w_dofs(line)] = 1.0
    Mr, keep = _reduced(line.M, line, runs, zc.run_updates(line.M, runs))
    full = e @ (line.M @ e)
    np.testing.assert_allclose(e[keep] @ Mr @ e[keep], full, rtol=1e-9)


def test_a_diagonal_term_updates_as_the_general_case(line):
    """An absorbing zone's damping (a diagonal, per window) updates as any matrix does."""
    runs = zc.runs(line, 4)
    cond = zc.condense(runs, zc.line_updates(line, runs), 0, line.n, np.ones(line.n, bool))
    d = np.random.default_rng(1).uniform(0.0, 2.0, line.n)
    general = zc.run_updates(sp.diags(d), runs)
    assert cond.keep.size == line.n - sum(S.size for S in runs.slaves)
    for a, b in zip(diagonal_update_local(d, cond), general, strict=True):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=0)


@pytest.fixture(scope="module")
def stitched() -> LineSystem:
    """The stitched line of annexA_id4: wires that share DOFs at their joints, longer rows."""
    from pathlib import Path

    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.run.prepare import prepare

    root = Path(__file__).resolve().parents[3]
    prep = prepare(load_scenario(root / "scenarios" / "annexA_id4.yaml").scenario)
    return LineSystem.build(prep.equilibrium.model, prep.settings)


@pytest.fixture(scope="module", params=["simple", "stitched"])
def window_case(request, line):
    """A window inside a line with an absorbing zone at each end, its deep parts condensed."""
    from ocl_sim.solve.settings import HHTCoefficients
    from ocl_sim.solve.window_blocks import LineBlocks

    ln = line if request.param == "simple" else request.getfixturevalue("stitched")
    coef = HHTCoefficients.hht(1e-3, 0.0)
    blocks = LineBlocks.build(coef, ln)
    lo, hi = (40, ln.n - 60) if request.param == "simple" else (3000, 23000)
    n = hi - lo
    x = np.linspace(0.0, 1.0, n)
    sigma = 3.0 * (np.clip((0.3 - x) / 0.3, 0, 1) ** 2 + np.clip((x - 0.7) / 0.3, 0, 1) ** 2)
    zone = sigma * ln.M.diagonal()[lo:hi]
    runs = zc.runs(ln, 4)
    cond = zc.condense(runs, zc.line_updates(ln, runs), lo, hi, sigma > 0.3)
    return ln, coef, blocks, lo, hi, zone, cond


def test_a_windows_reduced_band_is_its_condensed_effective_matrix(window_case):
    line, coef, blocks, lo, hi, zone, cond = window_case
    assert 0 < cond.keep.size < hi - lo
    weights = (coef.c0, coef.w * coef.d0, coef.w)
    ups = effective_updates(cond, zone, weights)
    band = reduced_band(blocks.window_band(lo, hi, zone), cond, ups)
    M, K = (sp.csr_matrix(A[lo:hi, lo:hi]) for A in (line.M, line.K))
    C = sp.csr_matrix(line.C[lo:hi, lo:hi]) + sp.diags(zone)
    T = _T(cond)
    ref = lower_band(T.T @ (weights[0] * M + weights[1] * C + weights[2] * K) @ T)
    assert band.shape[0] - 1 <= 2 * (blocks.band.shape[0] - 1)  # the band stays narrow
    kd = max(band.shape[0], ref.shape[0])
    got, want = np.zeros((kd, band.shape[1])), np.zeros((kd, band.shape[1]))
    got[: band.shape[0]], want[: ref.shape[0]] = band, ref
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * abs(want).max())


def test_a_windows_reduced_rows_are_its_condensed_product(window_case):
    """On the stitched line a joint of two wires bounds runs of both: the rows add both."""
    line, _, blocks, lo, hi, zone, cond = window_case
    ups = effective_updates(cond, zone, blocks.coef)
    places = run_places(blocks.product, zc.runs(line, 4))
    prod = reduced_product(places, lo, hi, zone, cond, ups)
    M = sp.csr_matrix(line.M[lo:hi, lo:hi])
    C = sp.csr_matrix(line.C[lo:hi, lo:hi]) + sp.diags(zone)
    T = _T(cond)
    rng = np.random.default_rng(2)
    pM, pC = rng.standard_normal((2, cond.keep.size))
    ref = T.T @ (M @ (T @ pM)) + T.T @ (C @ (T @ pC))
    got = (prod.dM * pM[prod.cols]).sum(axis=1) + (prod.dC * pC[prod.cols]).sum(axis=1)
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12 * abs(ref).max())
    assert prod.k == blocks.product.k  # the rows keep their length
