"""Source of the compiled substitution kernels, generated for :mod:`ocl_sim.solve.kernels`.

One module per factor half-bandwidth ``kd``, lower level ``lo`` and row length ``k`` of the
product (0: none). Its rows are substituted in *segments*: a segment of level 0 holds rows whose
band in the factor is at most ``lo`` wide and runs a kernel unrolled for ``lo`` terms, a segment
of level 1 runs the kernel for ``kd`` (on the overlaps of a line of several tension lengths,
where two contact wires share the band, ``kd`` is twice the plain line's). The terms a kernel
of ``kd`` would add beyond a row's band are exact zeros, and the remaining ones are added in the
same order, so both give the same numbers to the bit; the narrower kernel reads and multiplies
fewer of them.

Row ``i`` of ``L y = b`` is ``y_i = b_i / L_ii − Σ_{k ≥ 2} R_{i,k} y_{i−k} − R_{i,1} y_{i−1}``
with ``R_{i,k} = L_{i,i−k} / L_ii`` (each row of the factor over its diagonal,
:class:`~ocl_sim.solve.kernel_layout.Part`) and the newest unknown's term subtracted last: the
chain of dependent operations from row to row is one multiply and one subtraction (it was a
multiply-add and a multiply with the diagonal's reciprocal applied last: the forward sweep
≈ 15 %, the backward ≈ 25 % faster, docs/benchmarks.md). The last unknowns are kept in scalar
variables, i.e. registers, so the chain does not wait on a store and a reload of the row just
written. Row ``r`` of ``Lᵀ x = y`` is the same in ``x̃_r = L_rr x_r``, with the column of ``L``
below ``r`` over the diagonals of its rows; ``x = x̃ / L_rr`` on the way out. With a product,
each row's ``b_i`` is ``Σ_j M_ij pM_j + Σ_j C_ij pC_j`` over the row of
:class:`~ocl_sim.solve.kernel_layout.RowProduct`, summed as four partial sums (``M``'s and
``C``'s terms, each in two halves, in ascending column): four short chains of multiply-adds
instead of one of twelve, which bound the forward sweep; ``M``'s and ``C``'s chains run side by
side on two-lane vectors (:func:`~ocl_sim.solve.kernel_lanes.row_sum`: the same operations in
the same order, fewer loads). The results agree with scipy's product
and LAPACK's ``dpbtrs`` to round-off; the threads and the segments do not change them (the
same operations on every row, whatever the cut).
"""

from __future__ import annotations

import hashlib
import importlib.util
from pathlib import Path

__all__ = ["DEPENDENCIES", "source"]

#: The modules whose compiled functions the fast steps' loop (``steps``, product kernels only)
#: calls: a hash of their source is written into the generated module, so that numba's cache
#: of the loop (which does not follow calls into other modules) is renewed when one changes.
DEPENDENCIES = (
    "ocl_sim.solve.kernel_lanes",
    "ocl_sim.solve.compiled_rest",
    "ocl_sim.solve.compiled_active_set",
    "ocl_sim.solve.compiled_column",
    "ocl_sim.solve.compiled_step",
    "ocl_sim.solve.compiled_record",
)

# The fast steps [i0, i1) in one call (ocl_sim.solve.compiled_loop): per step the predictor by
# one/two above, the rest of the step (compiled_rest.rest_of_step: rest_before_recurrence and
# the recurrence, here on the vectors in pairs, compiled_step.recur_pairs) and the recording
# (compiled_record.record_step), the same calls in the same order as stepper.advance and
# Recorder.record from Python. It returns at the first step the window must move for
# (lead[i] > front), whose small system needs Python (NEED_COLUMNS, the sets of the step before
# restored, its iterations not counted and the clock as before it: Python takes the step
# again) or fails, or at i1: (step reached, status, iterations, n_out, clock).
_LOOP = """
from ocl_sim.solve.compiled_record import record_step
from ocl_sim.solve.compiled_rest import recurrence_constants, rest_before_recurrence
from ocl_sim.solve.compiled_step import recur_pairs

# the compiled modules it calls: {hash}


@numba.njit(nogil=True, cache=True)
def steps(i0, i1, kern, prod, b0, b1, ground, u_rest, lead, front, state, sets, extra_all,
          consts, line_consts, store, clock, outs, F_keep, u_rec, lo_rec, rmap, live_first,
          live, rec):
    mode, p0, p1, a1, h, m, n = kern
    R0, H0, f0, C0, D0, g0, v0, y0 = p0
    R1, H1, f1, C1, D1, g1, v1, y1 = p1
    cols, mc = prod
    z, zv, za, pmc, v, Fp_out = state
    act, slk, act_keep, slk_keep = sets
    F, dz, out_dofs, out_coef = outs
    r0, r1, r2, r3, r4 = rec
    m_line, m_loc, m_lmap, m_rows, m_ptr, m_col, m_val = rmap
    c1, c4, d0, d2, with_velocity = recurrence_constants(consts)
    no_extra = np.zeros(0)
    iters = 0
    n_out = 0
    for i in range(i0, i1):
        if lead.size and lead[i] > front:
            return i, 0, iters, n_out, clock
        clock += 1
        ue = b0 if i % 2 == 0 else b1
        ue[ground] = 0.0
        out = ue[:n]
        if mode == 0:
            one(R0, H0, f0, C0, D0, g0, v0, y0, cols, mc, pmc, 0, out, 0, 0, n)
        elif mode == 1:
            two(R0, H0, f0, C0, D0, g0, v0, y0, 0, 0, 0, h, R1, H1, f1, C1, D1, g1, v1, y1,
                a1, m, h, n - h, cols, mc, pmc, out)
        else:
            one(R0, H0, f0, C0, D0, g0, v0, y0, cols, mc, pmc, 0, out, 0, 0, h)
            one(R1, H1, f1, C1, D1, g1, v1, y1, cols, mc, pmc, a1, out, m, h, n - h)
        for r in range(u_rest.size):
            ue[r] += u_rest[r]
        act_keep[:] = act
        slk_keep[:] = slk
        F[:] = 0.0
        dz[:] = 0.0
        out_dofs[:] = 0
        out_coef[:] = 0.0
        extra = extra_all[i] if extra_all.shape[0] > 0 else no_extra
        status, it, n_out, Fp, z_new, za_new = rest_before_recurrence(
            i, ue, z, zv, za, act, slk, extra, consts, line_consts, store, clock,
            F, dz, out_dofs, out_coef,
        )
        if status != 0:  # the step runs again from Python, which ticks the clock itself
            act[:] = act_keep
            slk[:] = slk_keep
            return i, status, iters, n_out, clock - 1
        recur_pairs(ue, pmc, v, c1, c4, d0, d2, with_velocity)
        iters += it
        z[:] = z_new
        za[:] = za_new
        Fp_out[:] = Fp
        F_keep[:] = F
        n_slack = 0
        for d in range(slk.size):
            if slk[d]:
                n_slack += 1
        lv = live_first if i == i0 else live
        if u_rec.size:  # the line's entries the recorder reads, from the window's
            for t in range(m_line.size):
                u_rec[m_line[t]] = ue[m_loc[t]]
            for t in range(m_rows.size):  # condensed DOFs read: their static response
                acc = 0.0
                for q in range(m_ptr[t], m_ptr[t + 1]):
                    acc += m_val[q] * ue[m_col[q]]
                u_rec[m_rows[t]] = acc
            t_dofs = r0[5]
            for q in range(t_dofs.shape[1]):  # the contact points' elements this step
                for j in range(t_dofs.shape[2]):
                    d = t_dofs[i, q, j]
                    loc = m_lmap[d] if m_lmap.size else d - lo_rec
                    if 0 <= loc < n:
                        u_rec[d] = ue[loc]
            record_step(i, u_rec, F, z, n_slack, lv, r0, r1, r2, r3, r4)
        else:
            record_step(i, ue, F, z, n_slack, lv, r0, r1, r2, r3, r4)
    return i1, 0, iters, n_out, clock
"""


def _dependencies_hash() -> str:
    """SHA-1 of the source of :data:`DEPENDENCIES` (their files as installed)."""
    h = hashlib.sha1()
    for name in DEPENDENCIES:
        spec = importlib.util.find_spec(name)
        h.update(Path(spec.origin).read_bytes())
    return h.hexdigest()


def _far(row: str, level: int, shared: bool = False) -> str:
    """``T[row, level−1]·x{level} + … + T[row, 1]·x2``: the terms beyond the newest, the
    farthest first (``x{j}`` holds the unknown ``j`` rows back, or ahead in the backward
    sweep); ``shared``: the backward sweep on the forward's rows, ``T[row + 1 + j, j]``."""
    terms = [
        f"T[{row} + {j + 1}, {j}] * x{j + 1}" if shared else f"T[{row}, {j}] * x{j + 1}"
        for j in range(level - 1, 0, -1)
    ]
    return " + ".join(terms) or "0.0"


def _shift(level: int, new: str) -> str:
    """Move the kept unknowns one row on (``x{level} = x{level−1}``, …, ``x1 = new``)."""
    return "; ".join([f"x{j} = x{j - 1}" for j in range(level, 1, -1)] + [f"x1 = {new}"])


def _sweep_forward(level: int, name: str, k: int) -> str:
    # views from the segment's first row: the indices of the loop are then provably
    # non-negative, and numba drops its checks for negative ones; the last `level`
    # unknowns are kept in registers (x1 the newest), not read back from memory
    far = _far("i", level)
    lines = [f"T = {name}[off:]", "z = y[a0:]", "iv = invd[a0:b0]"]
    lines.append("; ".join(f"x{j} = z[KD - {j}]" for j in range(1, level + 1)))
    if k:
        lines += ["cs = cols[a + a0:]", f"mcs = mc[{2 * k} * (a + a0):]"]
    lines += ["for i in range(iv.size):"]
    if k:
        # four partial sums (M's and C's terms, each in two halves): four short chains, M's
        # and C's side by side on two lanes (kernel_lanes.row_sum)
        row = ", ".join(f"cs[i, {j}]" for j in range(k))
        lines.append(f"    s = row_sum(mcs, {2 * k} * i, pmc, ({row},))")
    rhs = "s" if k else "z[KD + i]"
    lines.append(f"    v = {rhs} * iv[i] - ({far}) - T[i, 0] * x1")
    lines.append("    z[KD + i] = v")
    lines.append("    " + _shift(level, "v"))
    return "".join(f"            {line}\n" for line in lines)


def _sweep_backward(level: int, name: str, shared: bool = False) -> str:
    # shared: the forward sweep's rows serve the backward one, L[r + 1 + j, r] = R[r + 1 + j, j]
    # (one copy of the factor streamed instead of two; only for one level, the rows padded)
    far = _far("r", level, shared)
    newest = "T[r + 1, 0]" if shared else "T[r, 0]"
    lines = [
        f"T = {name}[off:]",
        "z = y[a0:]",
        "iv = invd[a0:b0]",
        "e = iv.size",
        "; ".join(f"x{j} = z[e + {j - 1}]" for j in range(1, level + 1)),
        "for r in range(e - 1, -1, -1):",
        f"    v = z[r] - ({far}) - {newest} * x1",
        "    z[r] = v",
        "    " + _shift(level, "v"),
    ]
    return "".join(f"            {line}\n" for line in lines)


def source(kd: int, lo: int, k: int) -> str:
    """The kernels' module for half-bandwidth ``kd``, lower level ``lo`` and product rows of
    ``k`` entries (``k = 0``: the plain substitution of a given right-hand side)."""
    extra = ", cols, mc, pmc, a" if k else ""
    # with a product, each thread also writes the rows it owns into out[dst : dst + count]
    # from its unknowns y[KD + src :] (in the thread, where the rows are still in its cache)
    copy = ", out, src, dst, count" if k else ""
    part = "Rlo, Rhi, fseg, Clo, Chi, bseg, invd, y"
    p0, p1 = (", ".join(f"{x}{t}" for x in part.split(", ")) for t in "01")
    tail = ", cols, mc, pmc, out" if k else ""
    two_args = f"{p0}, {'a0, s0, d0, n0, ' if k else ''}{p1}{', a1, s1, d1, n1' if k else ''}{tail}"
    call0 = p0 + (", cols, mc, pmc, a0, out, s0, d0, n0" if k else "")
    call1 = p1 + (", cols, mc, pmc, a1, out, s1, d1, n1" if k else "")
    # the backward sweep leaves x̃ = L_rr x_r (kernel_layout.Part): x = x̃ / L_rr on the way out
    out_copy = (
        "\n    for r in range(count):\n        out[dst + r] = y[KD + src + r] * invd[src + r]"
        if k
        else "\n    for r in range(invd.size):\n        y[KD + r] *= invd[r]"
    )
    return f'''"""Substitution kernels: half-bandwidth {kd}, lower level {lo}, product rows {k}
(generated: ocl_sim.solve.kernel_source)."""
import numba
import numpy as np
{"from ocl_sim.solve.kernel_lanes import row_sum" + chr(10) if k else ""}
KD = {kd}


@numba.njit(boundscheck=False, nogil=True, cache=True)
def forward(Rlo, Rhi, seg, invd, y{extra}):
    for t in range(seg.shape[0]):
        a0, b0, level, off = seg[t, 0], seg[t, 1], seg[t, 2], seg[t, 3]
        if level == 0:
{_sweep_forward(lo, "Rlo", k)}        else:
{_sweep_forward(kd, "Rhi", k)}

@numba.njit(boundscheck=False, nogil=True, cache=True)
def backward(Clo, Chi, seg, invd, y):
    for t in range(seg.shape[0] - 1, -1, -1):
        a0, b0, level, off = seg[t, 0], seg[t, 1], seg[t, 2], seg[t, 3]
        if level == 0:
{_sweep_backward(lo, "Clo")}        else:
{_sweep_backward(kd, "Chi", shared=lo == kd)}

@numba.njit(boundscheck=False, nogil=True, cache=True)
def one({part}{extra}{copy}):
    forward(Rlo, Rhi, fseg, invd, y{extra})
    backward(Clo, Chi, bseg, invd, y[KD:]){out_copy}


@numba.njit(parallel=True, nogil=True, cache=True)
def two({two_args}):
    for t in numba.prange(2):
        if t == 0:
            one({call0})
        else:
            one({call1})
''' + (_LOOP.replace("{hash}", _dependencies_hash()) if k else "")
