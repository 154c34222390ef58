"""Where a compiled time step goes: its parts timed inside the compiled loop (issue 19).

    python benchmarks/step_budget.py scenarios/annexA_id2.yaml --method window

Runs :mod:`bench_solver` (its arguments; its JSON line first) with the compiled loop of
:mod:`ocl_sim.solve.kernel_source` generated with a clock read between its parts (libc's
``clock_gettime`` through ``ctypes``, ≈ 40 ns a read, six a step; the loop compiled in a cache
folder of its own, ``$OCL_STEP_BUDGET_CACHE`` or a fresh one, so that a first run takes its
compile time), then prints one JSON line with each part's mean time per step [µs]:

* ``predictor``: the product and the banded substitution (both halves on two threads where
  the window's factor is split, :mod:`ocl_sim.solve.kernels`);
* ``u_rest``: the rest load's response added (none on the shipped lines);
* ``rest``: the pantographs' predictor, the penetrations and the small contact / slack-dropper
  system (:func:`~ocl_sim.solve.compiled_rest.rest_before_recurrence`), on one thread;
* ``recurrence``: the line's Newmark recurrence
  (:func:`~ocl_sim.solve.compiled_step.recur_pairs`), on one thread;
* ``recording``: the step's sets and forces kept, the copy of what the recorder reads and the
  recording (:func:`~ocl_sim.solve.compiled_record.record_step`), on one thread;

and ``two_core_bound_us``: ``predictor + u_rest + (rest + recurrence + recording) / 2``, the
step if every part after the predictor were shared by the two cores without cost — a lower
bound of this formulation's step on the machine, with ``realtime_bound`` = ``time_step_s /``
it (the window's moves and the run's start come on top). The JSON line of ``bench_solver``
before it includes the loop's compilation. The parts after the predictor read what the other
core wrote in it (the window's upper half): their time includes those cache lines' transfer,
and it varies with the VM's state more than the predictor's (the recurrence 6–28 µs a step on
annexA_id2 in one hour).
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from pathlib import Path

import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic

sys.path.insert(0, str(Path(__file__).resolve().parent))

PARTS = ("predictor", "u_rest", "rest", "recurrence", "recording")

_CLOCK = """
import ctypes

from step_budget import ACC_ADDR, TS_ADDR, f64, i64, set_f64, voidptr

_libc = ctypes.CDLL(None)
_clock_gettime = _libc.clock_gettime
_clock_gettime.argtypes = [ctypes.c_int, ctypes.c_void_p]
_clock_gettime.restype = ctypes.c_int


@numba.njit(nogil=True)
def _tick(k):  # the time since the last read into part k's total (k < 0: none)
    _clock_gettime(1, voidptr(TS_ADDR))  # CLOCK_MONOTONIC
    t = i64(TS_ADDR, 0) * 1e9 + i64(TS_ADDR, 1)
    if k >= 0:
        set_f64(ACC_ADDR, k, f64(ACC_ADDR, k) + (t - f64(ACC_ADDR, 7)))
        set_f64(ACC_ADDR, 8 + k, f64(ACC_ADDR, 8 + k) + 1.0)
    set_f64(ACC_ADDR, 7, t)
"""

# numba freezes a global array into the machine code as a constant; the loop's clock writes
# into this process's buffers through their addresses instead (intrinsics below)
_ACC = np.zeros(16)  # [0:5] totals [ns], [7] the last read, [8:13] counts
_TS = np.zeros(2, dtype=np.int64)  # a struct timespec
ACC_ADDR, TS_ADDR = _ACC.ctypes.data, _TS.ctypes.data


def _pointer(builder, addr, kind):
    return builder.inttoptr(addr, kind.as_pointer())


@intrinsic
def voidptr(typingctx, addr):
    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], ir.IntType(8).as_pointer())

    return types.voidptr(addr), codegen


@intrinsic
def f64(typingctx, addr, k):
    def codegen(context, builder, signature, args):
        return builder.load(builder.gep(_pointer(builder, args[0], ir.DoubleType()), [args[1]]))

    return types.float64(addr, k), codegen


@intrinsic
def set_f64(typingctx, addr, k, value):
    def codegen(context, builder, signature, args):
        at = builder.gep(_pointer(builder, args[0], ir.DoubleType()), [args[1]])
        builder.store(args[2], at)
        return context.get_dummy_value()

    return types.void(addr, k, value), codegen


@intrinsic
def i64(typingctx, addr, k):
    def codegen(context, builder, signature, args):
        return builder.load(builder.gep(_pointer(builder, args[0], ir.IntType(64)), [args[1]]))

    return types.int64(addr, k), codegen


# (anchor in the generated loop, the clock read inserted before it, or after it)
_MARKS = (
    ("        clock += 1\n", "        _tick(-1)\n", False),
    ("        for r in range(u_rest.size):\n", "        _tick(0)\n", False),
    ("        act_keep[:] = act\n", "        _tick(1)\n", False),
    ("        if status != 0:  # the step", "        _tick(2)\n", False),
    (
        "        recur_pairs(ue, pmc, v, c1, c4, d0, d2, with_velocity)\n",
        "        _tick(3)\n",
        True,
    ),
)


def _instrumented_loop(loop: str) -> str:
    """The compiled loop's source with the clock reads (fails loudly if the loop changed)."""
    for anchor, mark, after in _MARKS:
        if loop.count(anchor) != 1:
            raise SystemExit(f"step_budget: the compiled loop changed ({anchor.strip()!r})")
        loop = loop.replace(anchor, anchor + mark if after else mark + anchor)
    end = "    return i1, 0, iters, n_out, clock\n"
    if not loop.rstrip().endswith(end.strip()):
        raise SystemExit("step_budget: the compiled loop changed (its end)")
    head, tail = loop.rsplit(end, 1)
    loop = head + "        _tick(4)\n" + end + tail
    imports = "from ocl_sim.solve.compiled_record import record_step\n"
    loop = loop.replace(imports, imports + _CLOCK, 1)
    return loop.replace("cache=True", "cache=False")


def main(argv: list[str]) -> int:
    from ocl_sim.solve import kernel_source

    kernel_source._LOOP = _instrumented_loop(kernel_source._LOOP)
    sys.modules.setdefault("step_budget", sys.modules[__name__])  # what the loop imports
    # a cache folder of its own (the loop differs from the solver's): a fresh one, or the
    # one named by OCL_STEP_BUDGET_CACHE, so that repeated runs compile once
    os.environ["OCL_SIM_CACHE_DIR"] = os.environ.get("OCL_STEP_BUDGET_CACHE") or tempfile.mkdtemp(
        prefix="ocl-step-budget-"
    )

    import bench_solver

    bench_solver.main(["--json", *argv])
    acc = _ACC
    per_step = {p: acc[k] / max(acc[8 + k], 1.0) / 1e3 for k, p in enumerate(PARTS)}
    after = per_step["rest"] + per_step["recurrence"] + per_step["recording"]
    bound = per_step["predictor"] + per_step["u_rest"] + after / 2.0
    out = {k: round(v, 2) for k, v in per_step.items()}
    out["steps"] = int(acc[8])
    out["two_core_bound_us"] = round(bound, 2)
    out["realtime_bound"] = round(1e3 / bound, 2)  # 1 ms steps
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
