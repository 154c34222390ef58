"""The fast steps of a passage in compiled chunks: one call per chunk instead of three per step.

A fast step from Python (:func:`ocl_sim.solve.stepper.advance` and
:meth:`ocl_sim.solve.recording.Recorder.record`) is three compiled calls — the predictor
(:meth:`~ocl_sim.solve.kernels.CompiledSubstitution.solve_product`), the rest of the step
(:func:`~ocl_sim.solve.compiled_rest.rest_of_step`) and the recording
(:func:`~ocl_sim.solve.compiled_record.record_step`) — and the Python around them: numba checks
and unboxes some seventy arrays per step, and the small buffers are allocated anew. The loop
``steps`` of the generated kernel module (:mod:`ocl_sim.solve.kernel_source`) makes the same
three calls in the same order for a chunk of steps, so the numbers are the same to the bit
(``tests/unit/solve/test_compiled_loop.py``). A chunk ends at the next progress checkpoint of
the time loop, where the window must move, or at a step whose small system needs Python (a
column wider than the cache's slots) or fails: that step then runs from Python, as before.

Used where the whole step is compiled — average acceleration, the kernels on, no chain
elements (:attr:`~ocl_sim.solve.step_state.StepConstants.rest`), supports on nodes — and no
monitor reads the state each step (the apparent-mass rig).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ocl_sim.solve.recording import Recorder
from ocl_sim.solve.step_state import StepConstants, StepState

__all__ = ["CompiledLoop", "record_map"]

_NO_ROWS = np.zeros(0)
_NO_EXTRA = np.zeros((0, 0))
_NO_INT = np.zeros(0, dtype=np.intp)
_NO_MAP = (_NO_INT,) * 6 + (_NO_ROWS,)  # no window: the steps record from their own vector


def record_map(read: NDArray[np.intp], lo: int, hi: int, reduction=None) -> tuple:
    """What the compiled steps of the window ``[lo, hi)`` copy into the line's vector the
    recorder reads, each step: of the solver indices ``read`` it reads
    (:meth:`~ocl_sim.solve.recording.Recorder.read_indices`) those in the window, from their
    place in the window's vector, and the contact points' elements (local: ``lmap`` of a
    condensed window's :class:`~ocl_sim.solve.window_condensed.Reduction`, else minus
    ``lo``); a condensed DOF read from its static response. Not the whole window: the
    recorder reads 1 606 of annexA_id2's 26 806 solver indices (the section's nodes and
    dropper ends, the supports), a window holds 12 000 to 19 000 of them.

    ``(line indices, their local ones, lmap, condensed rows, their X's indptr, indices,
    data)``; ``lmap`` empty for a window not condensed.
    """
    read = np.asarray(read, dtype=np.intp)
    inside = read[(read >= lo) & (read < hi)]
    if reduction is None:
        return (inside, inside - lo, _NO_INT, _NO_INT, _NO_INT, _NO_INT, _NO_ROWS)
    local = reduction.lmap[inside]
    kept = local < reduction.keep.size
    return (inside[kept], local[kept], reduction.lmap.astype(np.intp), *reduction.compiled_arrays())


class CompiledLoop:
    """The compiled chunks of the fast steps of one :class:`StepConstants` (a run, or one
    window of the window method) and its :class:`Recorder`.

    Parameters
    ----------
    c, rec
        The run's constants and recorder; :meth:`build` says whether they allow it.
    """

    def __init__(self, c: StepConstants, rec: Recorder) -> None:
        cs, prod = c.compiled, c.product
        self.c, self.rec, self.cs = c, rec, cs
        self.mod = cs.product_module(prod.k)
        n = c.n
        if cs.parts is None:
            args = cs.whole.args
            self.split, self.kern = False, (args, args, 0, n, 0, n)
        else:
            h, m = cs.half, cs.margin
            self.split, self.kern = True, (cs.parts[0].args, cs.parts[1].args, h - m, h, m, n)
        self.prod = (prod.cols, prod.mc)
        # the predictor's vectors in pairs (pM_j, pC_j), as the kernels read them
        # (kernel_lanes) and the steps recur them (compiled_step.recur_pairs); s.pM and s.pC
        # copied in and out through the two strided views
        self.pmc = np.zeros((n, 2))
        self.pM, self.pC = self.pmc[:, 0], self.pmc[:, 1]
        self.u_rest = _NO_ROWS if c.u_rest is None else c.u_rest
        self.extra = _NO_EXTRA if c.head_extra is None else np.ascontiguousarray(c.head_extra)
        n_q, n_d = c.pair_pant.size, c.aset.R.size
        cap = n_q * c.dofs_all.shape[2] + 2 * n_d
        self.F, self.F_keep, self.dz = np.zeros(n_q), np.zeros(n_q), np.zeros(c.n_p)
        self.out_dofs, self.out_coef = np.zeros(cap, dtype=np.intp), np.zeros(cap)
        self.act, self.act_keep = np.zeros(n_q, dtype=np.bool_), np.zeros(n_q, dtype=np.bool_)
        self.slk, self.slk_keep = np.zeros(n_d, dtype=np.bool_), np.zeros(n_d, dtype=np.bool_)
        n_z = c.pant.n
        self.z, self.za, self.Fp = np.zeros(n_z), np.zeros(n_z), np.zeros(c.n_p)

    @classmethod
    def build(cls, c: StepConstants, rec: Recorder) -> CompiledLoop | None:
        """The loop for ``c`` and ``rec``, or None where a step is not compiled whole."""
        if c.rest is None or c.product is None or c.compiled is None or rec.packed is None:
            return None
        return cls(c, rec)

    def run(
        self,
        s: StepState,
        i0: int,
        i1: int,
        lead: NDArray[np.float64] | None = None,
        front_m: float = np.inf,
        u_rec: NDArray[np.float64] | None = None,
        lo_rec: int = 0,
        rmap: tuple | None = None,
    ) -> tuple[int, int]:
        """Steps ``i0 … i1 − 1`` from the state ``s`` (updated in place to the last step
        taken); ``lead``/``front_m``: stop before the first step whose leading contact point is
        beyond ``front_m`` (the window's move); ``u_rec``: the whole line's vector the recorder
        reads, the window's part at ``lo_rec``, what it reads copied as :func:`record_map`
        ``rmap`` says (None: the whole window's part). Returns the first step not
        taken and the status of the small system there (0 where the chunk ended or the window
        must move)."""
        c, cs = self.c, self.cs
        if u_rec is not None and rmap is None:  # no map given: the whole window copied
            rmap = record_map(np.arange(lo_rec, lo_rec + c.n), lo_rec, lo_rec + c.n)
        self.z[:] = s.z
        self.za[:] = s.za
        self.act[:] = s.active
        self.slk[:] = False
        self.slk[s.slack] = True
        self.Fp[:] = s.prev_Fp
        self.pM[:] = s.pM
        self.pC[:] = s.pC
        first, rest = self.rec.section.live_sets()
        mode, acquired = 0, False
        if self.split:
            acquired = cs.launch()
            mode = 1 if acquired else 2
        try:
            i, status, iters, n_out, clock = self.mod.steps(
                i0, i1, (mode, *self.kern), self.prod, s.buffers[0], s.buffers[1], c.ground,
                self.u_rest, _NO_ROWS if lead is None else lead, front_m,
                (self.z, s.zv, self.za, self.pmc.reshape(-1), s.v, self.Fp),
                (self.act, self.slk, self.act_keep, self.slk_keep), self.extra, *c.rest,
                c.cache.store, c.cache.clock, (self.F, self.dz, self.out_dofs, self.out_coef),
                self.F_keep, _NO_ROWS if u_rec is None else u_rec, lo_rec,
                _NO_MAP if rmap is None else rmap, first, rest,
                self.rec.packed,
            )  # fmt: skip
        finally:
            if acquired:
                cs.release()
        s.pM[:] = self.pM  # the last step's recurrence (untouched where no step was taken)
        s.pC[:] = self.pC
        c.aset.iterations += iters
        c.cache.clock = clock
        if i > i0:
            self.rec.section.live_used()
            u_full = s.buffers[(i - 1) % 2]
            s.u_full, s.u = u_full, u_full[: c.n]
            s.F = self.F_keep.copy()
            s.active = self.act.copy()
            s.slack = np.flatnonzero(self.slk)
            s.prev_Fp = self.Fp.copy()
            s.z, s.za = self.z.copy(), self.za.copy()
            if status == 0:  # else the Python step that follows sets them
                s.prev_dofs = self.out_dofs[:n_out].copy()
                s.prev_coef = self.out_coef[:n_out].copy()
        return i, status
