"""A row of the product ``M p_M + C p_C`` on two-lane vectors (numba intrinsic).

The forward sweep of the compiled substitution (:mod:`ocl_sim.solve.kernel_source`) forms each
row's right-hand side ``b_i = Σ_j M_ij pM_j + Σ_j C_ij pC_j`` as four partial sums — ``M``'s
terms and ``C``'s, each in two halves of the row, in ascending column — and then
``b_i = (sm0 + sm1) + (sc0 + sc1)``. Each ``M`` term has a ``C`` term on the same column, and
the two sums run side by side: with the coefficients stored in pairs ``(M_ij, C_ij)``
(:attr:`~ocl_sim.solve.kernel_layout.RowProduct.mc`) and the vectors in pairs ``(pM_j, pC_j)``,
a term of both is one two-lane load of each and one two-lane multiply, and a partial sum of
both is one chain of two-lane additions. The lanes are IEEE operations of their own, in the
same order as the scalar sums: the same numbers to the bit, with half the multiplications
and fewer loads (the forward sweep is bound by its loads: 38 per row of six terms as scalars,
26 here; docs/benchmarks.md "The product on two lanes").

Numba has no vector types, so :func:`row_sum` is an intrinsic that writes the LLVM IR itself
(``<2 x double>`` loads, ``fmul`` and ``fadd``; unaligned loads, legal on every target LLVM
compiles for). Only compiled callers use it.
"""

from __future__ import annotations

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.core.errors import TypingError
from numba.extending import intrinsic

__all__ = ["recur_two", "row_sum"]


def _require_vectors(caller: str, **arrays) -> None:
    """Raise numba's TypingError unless each of ``arrays`` (numba types) is a contiguous 1-D
    float64 array: the intrinsics address their entries from the data pointer alone."""
    for name, arr in arrays.items():
        if not (
            isinstance(arr, types.Array)
            and arr.ndim == 1
            and arr.layout == "C"
            and arr.dtype == types.float64
        ):
            raise TypingError(f"{caller}: {name} must be a contiguous 1-D float64 array")


@intrinsic
def row_sum(typingctx, mc, base, pmc, cols):
    """``(sm0 + sm1) + (sc0 + sc1)`` of one row (see the module docstring).

    Parameters
    ----------
    mc
        The rows' coefficients in pairs, flat (1-D, contiguous): the row's ``j``-th pair
        ``(M_ij, C_ij)`` at ``mc[base + 2 j]``, ``mc[base + 2 j + 1]``.
    base
        Where the row's pairs start in ``mc``.
    pmc
        ``(pM_c, pC_c)`` at ``pmc[2 c]``, ``pmc[2 c + 1]`` (1-D, contiguous).
    cols
        The row's ``k`` columns, a tuple of integers; the first ``(k + 1) // 2`` terms are the
        first half of each sum, the others the second (an empty half adds ``0.0``).
    """
    _require_vectors("row_sum", mc=mc, pmc=pmc)
    if not isinstance(base, types.Integer):
        raise TypingError("row_sum: base must be an integer")
    if not (
        isinstance(cols, types.UniTuple) and isinstance(cols.dtype, types.Integer) and len(cols) > 0
    ):
        raise TypingError("row_sum: cols must be a non-empty tuple of integers")
    k = len(cols)
    sig = types.float64(mc, base, pmc, cols)

    def codegen(context, builder, signature, args):
        mc_v, base_v, pmc_v, cols_v = args
        i64 = ir.IntType(64)
        pair = ir.VectorType(ir.DoubleType(), 2)
        coef = context.make_array(signature.args[0])(context, builder, mc_v).data
        vec = context.make_array(signature.args[2])(context, builder, pmc_v).data
        base_i = context.cast(builder, base_v, signature.args[1], types.int64)
        col_type = signature.args[3].dtype

        def load(ptr, index):
            at = builder.gep(ptr, [index])
            return builder.load(builder.bitcast(at, pair.as_pointer()), align=8)

        terms = []
        for j in range(k):
            c = context.cast(builder, builder.extract_value(cols_v, j), col_type, types.int64)
            m = load(coef, builder.add(base_i, ir.Constant(i64, 2 * j)))
            p = load(vec, builder.mul(c, ir.Constant(i64, 2)))
            terms.append(builder.fmul(m, p))
        half = (k + 1) // 2
        zero = cgutils.get_null_value(pair)

        def chain(part):  # left to right, as the scalar sum a + b + c = (a + b) + c
            if not part:
                return zero
            acc = part[0]
            for t in part[1:]:
                acc = builder.fadd(acc, t)
            return acc

        lanes = builder.fadd(chain(terms[:half]), chain(terms[half:]))
        lane_m = builder.extract_element(lanes, ir.Constant(ir.IntType(32), 0))
        lane_c = builder.extract_element(lanes, ir.Constant(ir.IntType(32), 1))
        return builder.fadd(lane_m, lane_c)

    return sig, codegen


@intrinsic
def recur_two(typingctx, pmc, j, u, c1, c4, d2):
    """The Newmark recurrence of entries ``j`` and ``j + 1`` of the vectors in pairs
    (``pmc[2 j : 2 j + 4] = (pM_j, pC_j, pM_{j+1}, pC_{j+1})``), in place, on four lanes:
    ``pM ← (−pM − c1 pC) + c4 u``, ``pC ← −pC + d2 u`` — the operations of
    :func:`~ocl_sim.solve.compiled_step.recur` per entry, so the same numbers. A loop over
    pairs stored this way does not vectorise by itself (its lanes alternate), so the recurrence
    would take twice as long as on separate vectors.

    Parameters
    ----------
    pmc
        The vectors in pairs (1-D, contiguous float64), at least ``2 j + 4`` entries.
    j
        The first of the two entries.
    u
        The displacements (1-D, contiguous float64), at least ``j + 2`` entries.
    c1, c4, d2
        ``1/(β Δt)``, ``4/(β Δt²)``, ``2 γ/(β Δt)``.
    """
    _require_vectors("recur_two", pmc=pmc, u=u)
    if not isinstance(j, types.Integer):
        raise TypingError("recur_two: j must be an integer")
    sig = types.void(pmc, j, u, types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):
        pmc_v, j_v, u_v, c1_v, c4_v, d2_v = args
        i32, i64 = ir.IntType(32), ir.IntType(64)
        quad, pair = ir.VectorType(ir.DoubleType(), 4), ir.VectorType(ir.DoubleType(), 2)
        data = context.make_array(signature.args[0])(context, builder, pmc_v).data
        udata = context.make_array(signature.args[2])(context, builder, u_v).data
        j64 = context.cast(builder, j_v, signature.args[1], types.int64)
        at = builder.bitcast(builder.gep(data, [builder.mul(j64, ir.Constant(i64, 2))]),
                             quad.as_pointer())  # fmt: skip
        p = builder.load(at, align=8)
        x = builder.load(builder.bitcast(builder.gep(udata, [j64]), pair.as_pointer()), align=8)

        def lanes(*values):
            vec = ir.Constant(quad, None)
            for t, value in enumerate(values):
                vec = builder.insert_element(vec, value, ir.Constant(i32, t))
            return vec

        def shuffle(a, b, mask):
            return builder.shuffle_vector(a, b, ir.Constant(ir.VectorType(i32, 4), mask))

        xx = shuffle(x, ir.Constant(pair, None), [0, 0, 1, 1])  # (u_j, u_j, u_j+1, u_j+1)
        pcs = shuffle(p, ir.Constant(quad, None), [1, 1, 3, 3])  # each entry's pC twice
        neg = builder.fneg(p)
        m_lanes = builder.fsub(neg, builder.fmul(lanes(c1_v, c1_v, c1_v, c1_v), pcs))
        kept = shuffle(m_lanes, neg, [0, 5, 2, 7])  # (−pM − c1 pC, −pC, …)
        new = builder.fadd(kept, builder.fmul(lanes(c4_v, d2_v, c4_v, d2_v), xx))
        builder.store(new, at, align=8)
        return context.get_dummy_value()

    return sig, codegen
