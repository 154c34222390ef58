"""The compiled small system of a step (ocl_sim.solve.compiled_active_set) against the Python one.

Both solve the same dense system of contact forces and slack-dropper corrections and update
the same trial sets; they add the terms in other orders (loops against BLAS / LAPACK), so they
must agree to round-off of a system of a few unknowns — and give the same sets, iteration for
iteration — on steps that need several iterations, slack droppers, new columns of ``A⁻¹`` and
the cycling guard.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from ocl_sim.errors import SolverError
from ocl_sim.solve import active_set, compiled_active_set
from ocl_sim.solve.active_set import ActiveSet
from ocl_sim.solve.banded import BandedCholesky, ColumnCache

#: Round-off of a dense solve of a few unknowns with entries of ``A⁻¹`` (condition ≲ 10³):
#: relative to the largest force or displacement, far below any physical digit.
ROUND_OFF = 1e-12

N = 600


@pytest.fixture(scope="module")
def factor() -> BandedCholesky:
    # a mass-dominated effective matrix like a wire's at 1 ms (≈ 10⁶ N/m on the diagonal):
    # its inverse decays within a few rows
    rng = np.random.default_rng(0)
    off1, off2 = -0.4 * rng.random(N - 1), -0.2 * rng.random(N - 2)
    diags = [off2, off1, 2.5 + rng.random(N), off1, off2]
    return BandedCholesky(sp.csr_matrix(1e6 * sp.diags(diags, [-2, -1, 0, 1, 2])))


def _case(factor: BandedCholesky, seed: int, kc_d_ratio: float = 0.1):
    """An active set on ``factor`` with 40 droppers and 6 contact pairs of 2 pantographs, the
    predictor pushing some pairs into contact, and the inputs of one dynamic step."""
    rng = np.random.default_rng(seed)
    q, k, n_d = 6, 4, 40
    start = rng.integers(10, N - 20, q)
    dofs = (start[:, None] + np.arange(k)[None, :]).astype(np.intp)
    dofs[0, 3] = N  # a shape entry on the ground (a fixed DOF)
    shape = rng.random((q, k))
    shape /= shape.sum(axis=1, keepdims=True)
    low = rng.integers(0, N - 10, n_d).astype(np.intp)
    low[:q] = dofs[:, 1]  # droppers hung at the contacts: lifted there, they may go slack
    up = low + 7
    R = 20.0 + 30.0 * rng.random(n_d)
    R[:q] = 0.2 + 0.3 * rng.random(q)  # light droppers at the contacts
    kt = np.full(n_d, 1e5)
    cache = ColumnCache(factor, capacity=256)
    aset = ActiveSet(cache, N, up, low, R, kt, kc_d_ratio * kt, 5e4, 1.0)
    u = np.zeros(N + 1)
    u[:N] = 1e-4 * rng.standard_normal(N)
    offset = 4e-3 * rng.standard_normal(q)  # penetrations at the predictor [m]
    pair_pant = np.repeat(np.arange(2, dtype=np.intp), 3)
    Hc = np.array([[2e-4, 1e-5], [1e-5, 3e-4]])
    valid = np.ones(q, dtype=bool)
    valid[5] = False
    return aset, dict(
        u_lin=u,
        valid=valid,
        dofs=dofs,
        shape=shape,
        offset=offset,
        pair_pant=pair_pant,
        active=np.zeros(q, dtype=bool),
        slack=np.zeros(0, dtype=np.intp),
        head_compliance=Hc,
        head_force=None,
    )


def _solve(factor, seed, compiled: bool, monkeypatch, **changes):
    monkeypatch.setattr(active_set, "_use_compiled", lambda: compiled)
    aset, kw = _case(factor, seed)
    kw.update(changes)
    kw["u_lin"] = kw["u_lin"].copy()
    out = aset.solve(**kw)
    return aset, out


@pytest.mark.parametrize("seed", range(12))
def test_the_compiled_system_is_the_python_one_to_round_off(factor, seed, monkeypatch):
    a_py, (u_py, F_py, act_py, slk_py, dz_py, d_py, c_py) = _solve(factor, seed, False, monkeypatch)
    a_nb, (u_nb, F_nb, act_nb, slk_nb, dz_nb, d_nb, c_nb) = _solve(factor, seed, True, monkeypatch)
    assert a_nb.iterations == a_py.iterations
    np.testing.assert_array_equal(act_nb, act_py)
    np.testing.assert_array_equal(slk_nb, slk_py)
    np.testing.assert_array_equal(d_nb, d_py)
    scale_F = max(np.abs(F_py).max(), 1.0)
    np.testing.assert_allclose(F_nb, F_py, rtol=0, atol=ROUND_OFF * scale_F)
    np.testing.assert_allclose(u_nb, u_py, rtol=0, atol=ROUND_OFF * np.abs(u_py).max())
    scale_dz = max(np.abs(dz_py).max(), 1e-9)
    np.testing.assert_allclose(dz_nb, dz_py, rtol=0, atol=ROUND_OFF * scale_dz)
    np.testing.assert_allclose(c_nb, c_py, rtol=0, atol=ROUND_OFF * max(np.abs(c_py).max(), 1.0))
    assert a_nb.cache.computed == a_py.cache.computed  # the same columns, filled between calls


def test_the_cases_exercise_contacts_slack_droppers_and_iterations(factor, monkeypatch):
    # what the comparison above covers (else it could pass on trivial steps)
    results = [_solve(factor, seed, True, monkeypatch) for seed in range(12)]
    assert any(out[2].sum() >= 2 for _, out in results)
    assert any(out[3].size >= 1 for _, out in results)
    assert any(a.iterations >= 3 for a, _ in results)


@pytest.mark.parametrize("seed", range(6))
def test_the_cycling_guard_changes_one_item_at_a_time_to_the_same_set(factor, seed, monkeypatch):
    # the compiled iteration called directly with half the allowed iterations already taken:
    # from a start far from the solution (every valid pair in contact, every dropper slack)
    # only the most violated item changes per iteration, and it ends in the same set
    aset, ref = _solve(factor, seed, True, monkeypatch)
    a2, kw = _case(factor, seed)
    cache = a2.cache
    needed = np.unique(np.r_[kw["dofs"].ravel(), a2.up, a2.low])
    cache.slots(needed[needed < N])
    n_q, n_d = kw["valid"].size, a2.R.size
    act, slk = kw["valid"].copy(), np.ones(n_d, dtype=bool)
    F, dz = np.zeros(n_q), np.zeros(2)
    out_dofs, out_coef = np.zeros(200, dtype=np.intp), np.zeros(200)
    u = kw["u_lin"]
    status, it, n_out = compiled_active_set.solve_dynamic(
        u, u[kw["dofs"]], kw["valid"], kw["dofs"], kw["shape"], kw["offset"], kw["pair_pant"], 2,
        act, slk, kw["head_compliance"], cache.store, cache.clock, a2.compiled_constants(100),
        51, F, dz, out_dofs, out_coef,
    )  # fmt: skip
    assert status == compiled_active_set.CONVERGED
    np.testing.assert_array_equal(act, ref[2])
    np.testing.assert_array_equal(np.flatnonzero(slk), ref[3])
    changes = int((act != kw["valid"]).sum() + (n_d - ref[3].size))
    assert it == changes + 1  # one item per iteration, then the consistent one
    np.testing.assert_allclose(F, ref[1], rtol=0, atol=ROUND_OFF * np.abs(ref[1]).max())


def test_a_step_that_starts_from_the_converged_set_takes_one_iteration(factor, monkeypatch):
    aset, out = _solve(factor, 3, True, monkeypatch)
    again, out2 = _solve(factor, 3, True, monkeypatch, active=out[2].copy(), slack=out[3].copy())
    assert again.iterations == 1
    np.testing.assert_allclose(out2[1], out[1], rtol=0, atol=ROUND_OFF * np.abs(out[1]).max())


def test_a_singular_system_is_a_clear_error(factor, monkeypatch):
    # no compliance at all: two pairs on the ground only, rigid contact (1/kc = 0)
    monkeypatch.setattr(active_set, "_use_compiled", lambda: True)
    aset, kw = _case(factor, 1)
    aset.kc = np.inf
    kw["dofs"] = np.full_like(kw["dofs"], N)
    kw["offset"] = np.full(kw["offset"].size, 1e-3)
    kw["head_compliance"] = np.zeros((2, 2))
    with pytest.raises(SolverError, match="singular"):
        aset.solve(**kw)


def test_columns_wider_than_the_slots_go_through_python_and_agree(factor, monkeypatch):
    # slots of 4 entries: every column is wider, the compiled call hands the set back, the
    # cache grows its store from Python, and the result is the Python path's
    results = {}
    for compiled in (False, True):
        monkeypatch.setattr(active_set, "_use_compiled", lambda c=compiled: c)
        aset, kw = _case(factor, 4)
        aset.cache = ColumnCache(factor, capacity=256, half_width=2)
        assert aset.cache.width == 4
        kw["u_lin"] = kw["u_lin"].copy()
        results[compiled] = (aset.solve(**kw), aset.cache.width)
    (py, w_py), (nb, w_nb) = results[False], results[True]
    assert w_nb == w_py == N  # grown to the full width, as from Python
    np.testing.assert_array_equal(nb[2], py[2])
    np.testing.assert_allclose(nb[1], py[1], rtol=0, atol=ROUND_OFF * np.abs(py[1]).max())
