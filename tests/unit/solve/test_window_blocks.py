"""A window's band and row product cut from the whole line's (ocl_sim.solve.window_blocks) are
those of the window's own sub-matrices, to the bit."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
import scipy.sparse as sp

from ocl_sim.solve.banded import lower_band
from ocl_sim.solve.kernel_layout import RowProduct
from ocl_sim.solve.settings import HHTCoefficients
from ocl_sim.solve.window_blocks import LineBlocks

COEF = HHTCoefficients.hht(1e-3, 0.0)


def _own(M, C, K, lo, hi, zone):
    """The window's band and product from its own sub-matrices, as the window did before."""
    Mw, Cw, Kw = (sp.csr_matrix(A[lo:hi, lo:hi]) for A in (M, C, K))
    if np.any(zone):
        Cw = sp.csr_matrix(Cw + sp.diags(zone))
    S = sp.hstack([Mw, Cw]).tocsr()
    S.sum_duplicates()
    return lower_band(COEF.effective(Mw, Cw, Kw)), RowProduct(S.indptr, S.indices, S.data, hi - lo)


def _sums(p: RowProduct, pM, pC):
    """Each row's sum in the kernels' order: ``M``'s terms, then ``C``'s, place by place."""
    s = np.zeros(p.n)
    for j in range(p.k):
        s = s + p.dM[:, j] * pM[p.cols[:, j]]
    for j in range(p.k):
        s = s + p.dC[:, j] * pC[p.cols[:, j]]
    return s


def _line(n: int = 400, wide=(150, 190)):
    """A line-like SPD system: a beam's pattern (rows coupling the neighbours within 3 DOFs),
    wider (within 7) on the rows ``wide`` as on a line's overlap."""
    rng = np.random.default_rng(3)
    rows, cols = [], []
    for i in range(n):
        reach = 7 if wide[0] <= i < wide[1] else 3
        for j in range(max(0, i - reach), i + 1):
            rows += [i, j]
            cols += [j, i]
    pattern = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    pattern.data[:] = 1.0

    def spd(scale: float) -> sp.csr_matrix:
        A = pattern.copy()
        A.data = rng.uniform(-0.1, 0.1, A.data.size) * scale
        A = (A + A.T) * 0.5
        return sp.csr_matrix(A + sp.diags(np.full(n, 2.0 * scale)))

    return SimpleNamespace(M=spd(1.0), C=spd(0.3), K=spd(5e4), n=n)


@pytest.mark.parametrize(
    "lo, hi, zoned",
    [(0, 400, False), (0, 140, True), (20, 140, True), (100, 300, True), (195, 400, True)],
)
def test_a_window_cut_from_the_line_is_its_own_band_and_product(lo, hi, zoned):
    line = _line()
    blocks = LineBlocks.build(COEF, line)
    zone = np.zeros(hi - lo)
    if zoned:  # absorbing zones at both ends, as from sponge_damping_per_s · m
        depth = np.linspace(0.0, 1.0, 30) ** 2
        zone[:30], zone[-30:] = 3.3 * depth[::-1], 3.3 * depth
    ab_own, p_own = _own(line.M, line.C, line.K, lo, hi, zone)
    ab = blocks.window_band(lo, hi, zone)
    # the band as wide as the window's own (3 beside the wider rows, 7 across them)
    assert ab.shape == ab_own.shape and ab.flags.f_contiguous
    assert np.array_equal(ab, ab_own)
    p = blocks.window_product(lo, hi, zone)
    rng = np.random.default_rng(4)
    pM, pC = rng.standard_normal(hi - lo), rng.standard_normal(hi - lo)
    assert p.k >= p_own.k and p.cols.dtype == p_own.cols.dtype
    assert np.array_equal(_sums(p, pM, pC), _sums(p_own, pM, pC))
    # and the same sums as scipy's product of the window's own [M C] within round-off
    S = sp.hstack([line.M[lo:hi, lo:hi], line.C[lo:hi, lo:hi] + sp.diags(zone)]).tocsr()
    ref = S @ np.concatenate([pM, pC])
    np.testing.assert_allclose(_sums(p, pM, pC), ref, rtol=0, atol=1e-13 * np.abs(ref).max())


def test_the_band_is_narrow_away_from_the_wide_rows():
    blocks = LineBlocks.build(COEF, _line())
    assert blocks.band.shape[0] == 8
    assert blocks.window_band(0, 140, np.zeros(140)).shape[0] == 4
    assert blocks.window_band(140, 200, np.zeros(60)).shape[0] == 8


def test_hht_has_no_blocks():
    # HHT-α's right-hand side has K: the window builds its own system
    assert LineBlocks.build(HHTCoefficients.hht(1e-3, -0.1), _line()) is None


def test_a_row_without_its_diagonal_is_refused():
    M = sp.csr_matrix(np.array([[0.0, 1.0], [1.0, 2.0]]))
    S = sp.hstack([M, M]).tocsr()
    S.sum_duplicates()
    product = RowProduct(S.indptr, S.indices, S.data, 2)
    with pytest.raises(ValueError, match="diagonal"):
        product.rows(0, 2, np.ones(2))
