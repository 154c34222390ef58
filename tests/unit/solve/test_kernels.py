"""The compiled banded substitution (ocl_sim.solve.kernels) against LAPACK's ``dpbtrs``.

The time step's ``A⁻¹ b`` by the row-oriented kernels, on one chain and as two independent
halves on two threads, must agree with LAPACK to round-off on the matrices the solver
factorises: the effective matrix of an implicit step (its inverse decays: split) and a static
stiffness (its inverse does not: never split). A passage with the kernels must agree with one
without to what round-off can grow to in a few hundred steps.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
from builders import simple_line, two_mass_passage
from scipy.linalg import lapack

from ocl_sim.solve import kernels
from ocl_sim.solve.banded import BandedCholesky
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.line_system import LineSystem
from ocl_sim.solve.settings import DynamicSettings, HHTCoefficients

#: Round-off of a substitution of ~10⁴ rows relative to the solution's largest entry: a few
#: ulps per row operation, far below any physical digit.
ROUND_OFF = 1e-12
SETTINGS = DynamicSettings(1e-3, 1e6, 0.0125, 1e-4)


@pytest.fixture(scope="module")
def equilibrium():
    return solve_equilibrium(simple_line(n_spans=7, h=0.25))


@pytest.fixture(scope="module")
def line(equilibrium):
    return LineSystem.build(equilibrium.model, SETTINGS)


def _effective(line) -> sp.csr_matrix:
    return sp.csr_matrix(HHTCoefficients.hht(1e-3, 0.0).effective(line.M, line.C, line.K))


def _agreement(factor: BandedCholesky, x: np.ndarray, b: np.ndarray) -> float:
    ref, _ = lapack.dpbtrs(factor.factor, b.copy(), lower=1)
    return float(np.abs(x - ref).max() / np.abs(ref).max())


def test_the_effective_matrix_is_split_and_both_paths_agree_with_lapack(line):
    f = BandedCholesky(_effective(line))
    assert f.n >= kernels.MIN_ROWS
    b = np.random.default_rng(3).standard_normal(f.n)
    x = f.solve_inplace(b.copy())
    assert f._compiled is not None and f._compiled.split
    assert 4 * f._compiled.margin < f.n
    assert _agreement(f, x, b) <= ROUND_OFF
    one = b.copy()
    f._compiled._one(one)
    two = b.copy()
    f._compiled._two(two)
    assert _agreement(f, one, b) <= ROUND_OFF
    assert _agreement(f, two, b) <= ROUND_OFF
    # the halves on one thread, one after the other: the same arithmetic, to the bit
    f._compiled.threads = 1
    serial = f.solve_inplace(b.copy())
    f._compiled.threads = 2
    assert np.array_equal(serial, f.solve_inplace(b.copy()))


def test_a_static_stiffness_is_never_split_and_agrees_on_one_chain(line):
    f = BandedCholesky(line.K)
    assert f.split_margin() is None  # K⁻¹ does not decay: the halves are not independent
    b = np.random.default_rng(4).standard_normal(f.n)
    x = f.solve_inplace(b.copy())
    assert f._compiled is not None and not f._compiled.split
    assert _agreement(f, x, b) <= ROUND_OFF


def test_a_split_that_disagrees_with_lapack_is_not_used(line):
    f = BandedCholesky(_effective(line))
    margin = f.split_margin()
    assert margin is not None
    # a margin far too narrow for the decay: the check against LAPACK refuses the halves
    narrow = kernels.CompiledSubstitution(f._band, f.factor, 1)
    assert not narrow.split
    wide = kernels.CompiledSubstitution(f._band, f.factor, margin)
    assert wide.split


def test_off_switch_and_small_matrices_use_lapack(line, monkeypatch):
    monkeypatch.setenv("OCL_SIM_COMPILED", "0")
    f = BandedCholesky(_effective(line))
    b = np.random.default_rng(5).standard_normal(f.n)
    x = f.solve_inplace(b.copy())
    assert f._compiled is None
    assert _agreement(f, x, b) == 0.0
    monkeypatch.delenv("OCL_SIM_COMPILED")
    small = BandedCholesky(sp.csr_matrix(_effective(line)[:500, :500]))
    small.solve_inplace(np.ones(small.n))
    assert small._compiled is None


def test_an_unwritable_cache_folder_compiles_in_memory(tmp_path, monkeypatch):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder", encoding="utf-8")
    monkeypatch.setenv("OCL_SIM_CACHE_DIR", str(blocker / "sub"))
    kd = 2  # a half-bandwidth no other test compiles
    monkeypatch.delitem(kernels._modules, f"_ocl_sim_band_kd{kd}", raising=False)
    n = 600
    rng = np.random.default_rng(6)
    ab = np.zeros((kd + 1, n), order="F")
    ab[0] = 4.0 + rng.random(n)
    ab[1:] = 0.5 * (rng.random((kd, n)) - 0.5)
    cb, info = lapack.dpbtrf(ab.copy(order="F"), lower=1)
    assert info == 0
    sub = kernels.CompiledSubstitution(ab, np.asfortranarray(cb), None)
    b = rng.standard_normal(n)
    x = sub.solve_inplace(b.copy())
    ref, _ = lapack.dpbtrs(cb, b.copy(), lower=1)
    assert np.abs(x - ref).max() <= ROUND_OFF * np.abs(ref).max()
    assert not (blocker / "sub").exists()


def test_a_passage_with_the_kernels_agrees_with_one_without(equilibrium, monkeypatch):
    # the two-mass pantograph of test_blas_threads.py, 120 N, at 60 m/s
    def passage():
        return two_mass_passage(equilibrium, SETTINGS).series.contact_force_N[0]

    with_kernels = passage()
    monkeypatch.setenv("OCL_SIM_COMPILED", "0")
    without = passage()
    assert np.isfinite(with_kernels).all() and with_kernels.size > 300
    # round-off grown over 400 steps of a contact problem: still ten digits of the force
    np.testing.assert_allclose(with_kernels, without, rtol=0, atol=1e-9 * np.abs(without).max())


def _product_and_substitution(line, M, C):
    """``A⁻¹ (M pM + C pC)`` by scipy's CSR product of ``[M C]`` and the substitution, and by
    the compiled product-and-substitution, for one random right-hand side."""
    f = BandedCholesky(_effective(line))
    S = sp.hstack([M, C]).tocsr()
    S.sum_duplicates()
    n = f.n
    rng = np.random.default_rng(8)
    pM, pC = rng.standard_normal(n), rng.standard_normal(n)
    ref = S @ np.concatenate([pM, pC])
    f.solve_inplace(ref)
    product = kernels.RowProduct(S.indptr, S.indices, S.data, n)
    assert product.usable
    out = np.empty(n)
    f.compiled().solve_product(product, pM, pC, out)
    return f, product, pM, pC, ref, out


def test_the_product_and_substitution_in_one_call_is_the_two_steps(line):
    f, product, pM, pC, ref, out = _product_and_substitution(line, line.M, line.C)
    assert f.compiled().split
    # the row sums in four partial sums: scipy's product to round-off
    np.testing.assert_allclose(out, ref, rtol=0, atol=ROUND_OFF * np.abs(ref).max())
    f.compiled().threads = 1  # the halves one after the other: the same numbers to the bit
    serial = np.empty(f.n)
    f.compiled().solve_product(product, pM, pC, serial)
    assert np.array_equal(serial, out)


def test_the_product_takes_the_union_of_the_two_patterns(line):
    # C with another pattern than M (the diagonal and entries two rows apart, where M has
    # none on a line of one wire): every entry of both enters the sum
    n = line.n
    C = sp.diags([np.linspace(1.0, 2.0, n), np.full(n - 2, 0.3), np.full(n - 2, 0.3)], [0, -2, 2])
    C = C.tocsr()
    f, product, _, _, ref, out = _product_and_substitution(line, line.M, C)
    union = (abs(sp.csr_matrix(line.M)) + abs(C)).tocsr()
    union.eliminate_zeros()
    assert product.k == int(np.diff(union.indptr).max())
    np.testing.assert_allclose(out, ref, rtol=0, atol=ROUND_OFF * np.abs(ref).max())


def test_the_product_and_substitution_on_one_chain(line):
    f = BandedCholesky(_effective(line))
    S = sp.hstack([line.M, line.C]).tocsr()
    S.sum_duplicates()
    whole = kernels.CompiledSubstitution(f._band, f.factor, None)  # never split
    product = kernels.RowProduct(S.indptr, S.indices, S.data, f.n)
    rng = np.random.default_rng(9)
    pM, pC = rng.standard_normal(f.n), rng.standard_normal(f.n)
    ref = S @ np.concatenate([pM, pC])
    whole.solve_inplace(ref)
    out = np.empty(f.n)
    whole.solve_product(product, pM, pC, out)
    np.testing.assert_allclose(out, ref, rtol=0, atol=ROUND_OFF * np.abs(ref).max())


def _overlap_like_band(n: int = 6000, kd: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """An SPD band matrix (lower storage) of half-bandwidth ``kd`` only on two runs of rows
    (like the overlaps of a line of several tension lengths) and 4 elsewhere, with its factor."""
    rng = np.random.default_rng(11)
    ab = np.zeros((kd + 1, n), order="F")
    ab[0] = 8.0 + rng.random(n)
    ab[1:5] = 0.4 * (rng.random((4, n)) - 0.5)
    for a, b in ((2000, 2600), (4000, 4300)):
        ab[5:, a:b] = 0.2 * (rng.random((kd - 4, b - a)) - 0.5)
    ab[:, -kd:] = np.where(
        np.arange(kd + 1)[:, None] + np.arange(n - kd, n)[None, :] < n, ab[:, -kd:], 0
    )
    cb, info = lapack.dpbtrf(ab.copy(order="F"), lower=1)
    assert info == 0
    return ab, np.asfortranarray(cb)


def test_rows_of_a_narrower_band_run_the_narrower_kernel_with_the_same_numbers(monkeypatch):
    ab, cb = _overlap_like_band()
    kd, n = cb.shape[0] - 1, cb.shape[1]
    segmented = kernels.CompiledSubstitution(ab, cb, None)
    assert segmented.lo < kd  # the rows outside the runs go to the narrower kernel
    part = segmented.whole
    for seg, narrow in ((part.fseg, part.Rlo), (part.bseg, part.Clo)):
        assert seg[0, 0] == 0 and seg[-1, 1] == n and (seg[1:, 0] == seg[:-1, 1]).all()
        assert set(seg[:, 2].tolist()) == {0, 1}
        runs = seg[seg[:, 2] == 0]
        assert (runs[:, 1] - runs[:, 0] >= kernels.MIN_SEGMENT_ROWS).all()
        assert narrow.shape[0] == int((runs[:, 1] - runs[:, 0]).sum())
    monkeypatch.setattr(kernels, "lower_level", lambda cb: cb.shape[0] - 1)
    one_level = kernels.CompiledSubstitution(ab, cb, None)
    assert one_level.lo == kd and one_level.whole.Rlo.shape[0] == 0
    b = np.random.default_rng(12).standard_normal(n)
    x = segmented.solve_inplace(b.copy())
    # the terms the narrower kernel leaves out are exact zeros: the same numbers to the bit
    assert np.array_equal(x, one_level.solve_inplace(b.copy()))
    ref, _ = lapack.dpbtrs(cb, b.copy(), lower=1)
    assert np.abs(x - ref).max() <= ROUND_OFF * np.abs(ref).max()
    # and with the product formed in the forward sweep
    M = sp.diags([np.full(n, 2.0), np.full(n - 1, 0.5), np.full(n - 1, 0.5)], [0, -1, 1])
    S = sp.hstack([M, sp.diags(np.linspace(1.0, 3.0, n))]).tocsr()
    S.sum_duplicates()
    product = kernels.RowProduct(S.indptr, S.indices, S.data, n)
    pM, pC = np.random.default_rng(13).standard_normal((2, n))
    ref = one_level.solve_inplace(S @ np.concatenate([pM, pC]))
    assert np.array_equal(segmented.solve_product(product, pM, pC, np.empty(n)), ref)


def test_a_diagonal_matrix_is_left_to_lapack():
    # no band: the kernels (unrolled for at least one off-diagonal term) are not for it
    d = np.linspace(1.0, 2.0, 3 * kernels.MIN_ROWS)
    f = BandedCholesky(sp.diags(d).tocsr())
    b = np.random.default_rng(14).standard_normal(d.size)
    x = f.solve_inplace(b.copy())
    assert f.kd == 0 and f.compiled() is None
    np.testing.assert_allclose(x, b / d, rtol=1e-15)
