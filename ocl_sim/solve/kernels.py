"""Compiled banded substitution: the time step's ``A⁻¹ b`` on one or two cores (numba).

LAPACK's ``dpbtrs`` substitutes a banded Cholesky factor column by column; each row waits for
the division and the updates of the row before it, ≈ 16 ns per row and sweep on the project's
2-core VM whatever the half-bandwidth (docs/benchmarks.md, "The floor of a step"). The kernels
here are row-oriented and unrolled for the factor's half-bandwidth ``kd``: row ``i`` of
``L y = b`` is ``y_i = b_i / L_ii − Σ_{k ≥ 2} R_{i,k} y_{i−k} − R_{i,1} y_{i−1}`` with the rows
of the factor kept over their diagonal (``R_{i,k} = L_{i,i−k} / L_ii``) and the term of the
newest unknown subtracted last, so the chain of dependent operations from row to row is one
multiply and one subtraction (the backward sweep likewise, in ``L_rr x_r``;
:mod:`ocl_sim.solve.kernel_source`).
Rows whose band is narrower than ``kd`` over long runs (all but the overlaps of a line of
several tension lengths, where two wires share the band) run a kernel unrolled for the
narrower width :func:`lower_level`: the terms it leaves out are exact zeros, so the numbers are
the same to the bit, and it reads half the coefficients (:mod:`ocl_sim.solve.kernel_source`,
which generates the kernels' source).

**Two halves on two cores.** A column of the inverse of the *effective* matrix of an implicit
step decays geometrically away from the diagonal (the mass term dominates,
:mod:`ocl_sim.solve.banded`). The rows ``[0, h)`` of ``A x = b`` therefore follow to round-off
from the diagonal block ``A[0 : h + m]`` alone and the rows ``[h, n)`` from ``A[h − m : n]``,
once the margin ``m`` is wider than the distance over which such a column falls below
:data:`~ocl_sim.solve.banded.WINDOW_TOLERANCE` of its peak: two independent substitutions, run
on two threads. :class:`CompiledSubstitution` measures that distance on the factor at the split,
checks the split solution against LAPACK's on a random right-hand side once, and otherwise
substitutes on one chain (a static stiffness, whose inverse does not decay, is never split).

**The product in the same pass.** In the fast scheme the right-hand side is ``M p_M + C p_C``
(:mod:`ocl_sim.solve.stepper`); :meth:`CompiledSubstitution.solve_product` forms each row of
it inside the forward substitution, from the rows of :class:`RowProduct` (as four partial
sums: short chains, ``M``'s and ``C``'s side by side on two-lane vectors,
:mod:`ocl_sim.solve.kernel_lanes`, from the coefficients and the vectors stored in pairs): the
product is shared by the two threads and the right-hand side is never written out and read
back. The kernels agree with scipy's product and LAPACK's substitution to
round-off; the threads and the segments change no number.

The kernels' source is generated for each ``kd`` (and row length) and compiled on first
use; where the cache folder (``$OCL_SIM_CACHE_DIR``, else ``~/.cache/ocl-sim``) is writable,
numba keeps the machine code there, so later processes load it (≈ 0.6 s with numba's start,
against ≈ 3 s to compile). ``OCL_SIM_COMPILED=0`` turns the kernels off (LAPACK and scipy's
product throughout; results agree to round-off).
The threads are :func:`threads`: at most 2, at most ``numba.get_num_threads()`` (worker
processes of a batch get ``NUMBA_NUM_THREADS=1``: there the cores go to the processes), and one
thread at a time per process launches the two-thread kernel. Where it cannot, the two halves
run one after the other: the same arithmetic, so a result does not depend on the threads.
"""

from __future__ import annotations

import importlib.util
import os
import sys
import threading
from pathlib import Path
from types import ModuleType

import numba
import numpy as np
from numpy.typing import NDArray
from scipy.linalg import lapack

from ocl_sim.solve import kernel_source
from ocl_sim.solve.kernel_layout import (
    MIN_SEGMENT_ROWS,
    Part,
    RowProduct,
    lower_level,
)

__all__ = [
    "MIN_SEGMENT_ROWS",
    "CompiledSubstitution",
    "RowProduct",
    "available",
    "lower_level",
    "threads",
]

FloatArray = NDArray[np.float64]

#: Rows below which the kernels are not used (the compilation would not pay).
MIN_ROWS = 2000
#: Relative agreement with LAPACK demanded of a split substitution before it is used.
SPLIT_CHECK_TOLERANCE = 1e-12

_lock = threading.Lock()
_modules: dict[str, ModuleType] = {}
_launch = threading.Lock()
#: Values of ``OCL_SIM_COMPILED`` that turn the kernels off.
OFF = ("0", "false", "no", "off")


def available() -> bool:
    """Whether the compiled kernels are used: unless ``OCL_SIM_COMPILED`` is one of :data:`OFF`."""
    return os.environ.get("OCL_SIM_COMPILED", "1").strip().lower() not in OFF


def threads() -> int:
    """Threads a substitution may use: 1 or 2 (see the module docstring)."""
    return max(1, min(2, int(numba.get_num_threads())))


def _cache_dir() -> Path:
    base = os.environ.get("OCL_SIM_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"),
        "ocl-sim",
    )
    return Path(base) / f"kernels-numba-{numba.__version__}"


def _kernels(kd: int, lo: int, k: int = 0) -> ModuleType:
    """The compiled kernels for half-bandwidth ``kd``, lower level ``lo`` and product rows of
    ``k`` entries (0: none; :mod:`ocl_sim.solve.kernel_source`), generated and memoised."""
    name = f"_ocl_sim_band_kd{kd}_lo{lo}_k{k}"
    mod = _modules.get(name)  # the step asks every time: no source generated for a hit
    return mod if mod is not None else _module(name, kernel_source.source(kd, lo, k))


def _module(name: str, src: str) -> ModuleType:
    """The generated module ``name`` of source ``src``: written to the cache folder and
    imported (numba keeps its machine code there), or compiled in memory where the folder is
    not writable."""
    with _lock:
        mod = _modules.get(name)
        if mod is not None:
            return mod
        path = _cache_dir() / f"{name}.py"
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            if not path.is_file() or path.read_text(encoding="utf-8") != src:
                tmp = path.with_suffix(f".{os.getpid()}.tmp")
                tmp.write_text(src, encoding="utf-8")
                os.replace(tmp, path)  # atomic: a concurrent process reads all or nothing
            spec = importlib.util.spec_from_file_location(name, path)
            mod = importlib.util.module_from_spec(spec)
            sys.modules[name] = mod  # numba's cache finds the module by name
            spec.loader.exec_module(mod)
        except OSError:  # no writable cache folder: compile in memory, every process
            mod = ModuleType(name)
            sys.modules[name] = mod
            exec(compile(src.replace("cache=True", "cache=False"), name, "exec"), mod.__dict__)  # noqa: S102
        _modules[name] = mod
        return mod


class CompiledSubstitution:
    """``x = A⁻¹ b`` for a banded SPD ``A`` by the compiled kernels, on one or two threads.

    Parameters
    ----------
    ab
        ``A`` in LAPACK's lower band storage (``ab[d, j] = A[j + d, j]``), shape ``(kd + 1, n)``.
    factor
        Its Cholesky factor in the same storage (``dpbtrf``).
    split_margin
        Rows each half extends beyond the split: the one-sided width over which a column of
        ``A⁻¹`` at the split is above the tolerance, plus the half-bandwidth (``None``: never
        split, e.g. a static stiffness).
    lo
        The narrower kernel's width (None: :func:`~ocl_sim.solve.kernel_layout.lower_level`);
        any width gives the same numbers, only the time and the kernels compiled differ.
    """

    def __init__(
        self, ab: FloatArray, factor: FloatArray, split_margin: int | None, lo: int | None = None
    ) -> None:
        kd, n = factor.shape[0] - 1, factor.shape[1]
        self.kd, self.n = kd, n
        self.lo = lower_level(factor) if lo is None else min(max(lo, 1), kd)
        self.kernels = _kernels(kd, self.lo)
        self._factor = factor
        self._whole: Part | None = None
        self.parts: tuple[Part, Part] | None = None
        self.half = n // 2
        self.margin = split_margin
        self.threads = threads()
        if split_margin is not None and 4 * split_margin < n:
            h, m = self.half, split_margin
            blocks = []
            for a, b in ((0, h + m), (h - m, n)):
                cb, info = lapack.dpbtrf(np.asfortranarray(ab[:, a:b]), lower=1)
                if info != 0:
                    break
                blocks.append(Part(cb, kd, self.lo))
            if len(blocks) == 2:
                self.parts = (blocks[0], blocks[1])
                if not self._split_agrees(factor):
                    self.parts = None

    @property
    def whole(self) -> Part:
        """The whole factor in the kernels' layout (built on first use: not needed where the
        substitution is split)."""
        if self._whole is None:
            self._whole = Part(self._factor, self.kd, self.lo)
        return self._whole

    @property
    def split(self) -> bool:
        """Whether the two-thread substitution is available for this matrix."""
        return self.parts is not None

    def _split_agrees(self, factor: FloatArray) -> bool:
        b = np.random.default_rng(0).standard_normal(self.n)
        ref, _ = lapack.dpbtrs(factor, b, lower=1)
        x = b.copy()
        self._two(x)
        scale = float(np.abs(ref).max()) or 1.0
        return bool(np.abs(x - ref).max() <= SPLIT_CHECK_TOLERANCE * scale)

    def _one(self, b: FloatArray) -> None:
        kd, n, w = self.kd, self.n, self.whole
        w.y[kd : kd + n] = b
        self.kernels.one(*w.args)
        b[:] = w.y[kd : kd + n]

    def _parallel(self) -> bool:
        """Whether this call may run the two halves on two threads (else one after the other:
        the same arithmetic, so the results do not depend on the threads)."""
        return self.threads >= 2 and _launch.acquire(blocking=False)

    def launch(self) -> bool:
        """Take the two-thread launch for a run of calls (:mod:`ocl_sim.solve.compiled_loop`):
        True where this thread may run the halves on two threads until :meth:`release`."""
        return self._parallel()

    @staticmethod
    def release() -> None:
        """Give back the launch taken by :meth:`launch`."""
        _launch.release()

    def product_module(self, k: int) -> ModuleType:
        """The generated kernels of this factor for product rows of ``k`` entries (their loop
        ``steps`` runs the fast steps, :mod:`ocl_sim.solve.compiled_loop`)."""
        return _kernels(self.kd, self.lo, k)

    def _two(self, b: FloatArray) -> None:
        kd, n, h, m = self.kd, self.n, self.half, self.margin
        p0, p1 = self.parts
        p0.y[kd : kd + h + m] = b[: h + m]
        p1.y[kd : kd + n - h + m] = b[h - m :]
        if self._parallel():
            try:
                self.kernels.two(*p0.args, *p1.args)
            finally:
                _launch.release()
        else:
            self.kernels.one(*p0.args)
            self.kernels.one(*p1.args)
        b[:h] = p0.y[kd : kd + h]
        b[h:] = p1.y[kd + m : kd + m + n - h]

    def solve_inplace(self, b: FloatArray) -> FloatArray:
        """``A⁻¹ b`` overwriting the contiguous 1-D ``b`` (returned)."""
        if self.parts is not None:
            self._two(b)
        else:
            self._one(b)
        return b

    def solve_product(self, product: RowProduct, pM: FloatArray, pC: FloatArray, out: FloatArray):
        """``out = A⁻¹ (M pM + C pC)`` (:class:`RowProduct`): each thread forms the rows of
        the right-hand side its half needs as it substitutes them, and writes the rows it owns
        into ``out`` (contiguous, length ``n``) itself. Scipy's product followed by
        :meth:`solve_inplace` to round-off (the product's terms summed in four partial sums,
        :mod:`ocl_sim.solve.kernel_source`)."""
        mod = _kernels(self.kd, self.lo, product.k)
        n, h, m = self.n, self.half, self.margin
        pmc = np.empty(2 * n)  # the vectors in pairs (pM_j, pC_j), as the kernels read them
        pmc[0::2] = pM
        pmc[1::2] = pC
        ell = product.cols, product.mc, pmc
        if self.parts is None:
            mod.one(*self.whole.args, *ell, 0, out, 0, 0, n)
            return out
        p0, p1 = self.parts
        if self._parallel():
            try:
                mod.two(*p0.args, 0, 0, 0, h, *p1.args, h - m, m, h, n - h, *ell, out)
            finally:
                _launch.release()
        else:
            mod.one(*p0.args, *ell, 0, out, 0, 0, h)
            mod.one(*p1.args, *ell, h - m, out, m, h, n - h)
        return out
