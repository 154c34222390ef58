"""What the time loop keeps of each step, and the time histories made of it at the end.

:class:`Recorder` stores, per step, the pair forces, the pantographs' displacements, the
contact wires' height at the contact points and the displacement of the recorded points
(supports and probes of the contact wire); :meth:`Recorder.series` turns them into a
:class:`~ocl_sim.results.timeseries.TimeSeries` (per pantograph: the sum over the wires it
touches, and the force-weighted contact-point height). Over the analysis section it also keeps
the force of every dropper and steady arm at every step (the loads of a fatigue check) and the
envelope of the contact wire's displacement at every node (9.3: the lowest point is
"calculated during the simulation run"), see :class:`SectionRecord`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import NDArray

from ocl_sim.errors import SolverError
from ocl_sim.model.model import Model
from ocl_sim.results.timeseries import TimeSeries
from ocl_sim.solve import kernels
from ocl_sim.solve.compiled_record import record_step
from ocl_sim.solve.compiled_step import envelope, put_differences
from ocl_sim.solve.contact import ContactTrack, contact_wires
from ocl_sim.solve.history import WindowedRows, history_windows
from ocl_sim.solve.line_system import LineSystem, PantographStack
from ocl_sim.solve.settings import PantographInput

__all__ = ["Point", "Recorder", "SectionRecord", "dropper_force_N"]

#: A recorded point: ``(name, wire index, x_m)``.
Point = tuple[str, int, float]


def _rows(line: LineSystem, points: Sequence[Point]):
    if not points:
        return np.zeros((0, 4), dtype=np.intp), np.zeros((0, 4))
    ds, Ns = zip(*(line.point_rows(wi, [x]) for _, wi, x in points), strict=True)
    return np.concatenate(ds), np.concatenate(Ns)


def dropper_force_N(
    tension_N: NDArray[np.float64],
    stiffness_tension_N_m: NDArray[np.float64],
    stiffness_compression_N_m: NDArray[np.float64],
    elongation_m: NDArray[np.float64],
) -> NDArray[np.float64]:
    """Axial force of droppers from their elongation: the bilinear law of the solver.

    ``T = R + k_t·Δ`` while ``T ≥ 0`` (taut), ``(k_c/k_t)·T`` below (slack: the compression
    stiffness ``k_c`` of Table A.1 / A.2), tension positive; ``Δ`` is the upper minus the lower
    end's displacement from rest (:class:`~ocl_sim.solve.active_set.ActiveSet` uses the same law).

    Parameters
    ----------
    tension_N, stiffness_tension_N_m, stiffness_compression_N_m
        Static tension ``R`` [N] and the stiffnesses [N/m] of each dropper, shape ``(n_d,)``.
    elongation_m
        ``Δ`` [m], shape ``(n_d, n_t)``.

    Returns
    -------
    ndarray
        Force [N], shape ``(n_d, n_t)``.
    """
    R, kt, kc = (
        np.asarray(a, dtype=float)[:, None]
        for a in (tension_N, stiffness_tension_N_m, stiffness_compression_N_m)
    )
    T = R + kt * np.asarray(elongation_m, dtype=float)
    return np.where(T >= 0.0, T, (kc / kt) * T)


class SectionRecord:
    """What the time loop keeps of the analysis section beyond the recorded points.

    * the elongation of every dropper whose chainage lies in the section;
    * per node of the contact wires in the section, the lowest and highest displacement from
      rest and the step of the lowest (unfiltered: an envelope, not a history).
    """

    def __init__(
        self,
        line: LineSystem,
        section_m: tuple[float, float] | None,
        n_steps: int,
        record_droppers: bool = True,
        windows: Callable[[NDArray[np.float64]], tuple[NDArray[np.intp], int]] | None = None,
    ):
        model = line.model
        lo, hi = section_m if section_m is not None else (np.inf, -np.inf)
        self.section_m = (float(lo), float(hi))
        d = model.droppers
        self.droppers = np.flatnonzero((d.x_m >= lo - 1e-9) & (d.x_m <= hi + 1e-9))
        if not record_droppers:
            self.droppers = self.droppers[:0]
        self.d_up = line.dropper_upper[self.droppers]
        self.d_low = line.dropper_lower[self.droppers]
        x_d = d.x_m[self.droppers].astype(float)
        first, n_cols = (
            windows(x_d) if windows else (np.zeros(x_d.size, dtype=np.intp), n_steps + 1)
        )
        self.elongation = WindowedRows(first, n_cols, n_steps)
        idx, x, wire = [], [], []
        for j in contact_wires(model):
            w = model.wires[j]
            keep = (w.x_m >= lo - 1e-9) & (w.x_m <= hi + 1e-9)
            idx.append(line.index[w.dof_w[keep]])
            x.append(w.x_m[keep])
            wire.append(np.full(int(keep.sum()), j, dtype=np.intp))
        self.node_idx = np.concatenate(idx) if idx else np.zeros(0, dtype=np.intp)
        self.node_x_m = np.concatenate(x) if x else np.zeros(0)
        self.node_wire = np.concatenate(wire) if wire else np.zeros(0, dtype=np.intp)
        self.w_min = np.full(self.node_idx.size, np.inf)
        self.w_max = np.full(self.node_idx.size, -np.inf)
        self.step_min = np.zeros(self.node_idx.size, dtype=np.intp)
        self._live: NDArray[np.intp] | None = None  # None: every node each step
        self._all = np.arange(self.node_idx.size, dtype=np.intp)
        self._whole_next = True
        self._compiled = kernels.available()

    def moving_part(self, lo: int, hi: int) -> None:
        """From the next step on, only the solver indices ``[lo, hi)`` move (a window,
        ``ocl_sim.solve.window``): the envelope is updated there each step, and everywhere once,
        at the next step, for the nodes that changed when the window moved (they keep that
        value until it moves again: the same envelope as updating every node each step)."""
        self._live = np.flatnonzero((self.node_idx >= lo) & (self.node_idx < hi))
        self._whole_next = True

    def live_nodes(self) -> NDArray[np.intp]:
        """The nodes whose envelope this step updates (every node at the first step and after
        a window's move, else the moving part; :meth:`moving_part`), for the compiled record."""
        whole = self._whole_next or self._live is None
        self._whole_next = False
        return self._all if whole else self._live

    def live_sets(self) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
        """The nodes whose envelope the next step updates and those of the steps after it (the
        compiled loop, :mod:`ocl_sim.solve.compiled_loop`; :meth:`live_used` once a step is
        taken)."""
        rest = self._all if self._live is None else self._live
        return (self._all if self._whole_next else rest), rest

    def live_used(self) -> None:
        """A step of the compiled loop has updated the envelope (:meth:`live_sets`)."""
        self._whole_next = False

    def compiled_arrays(self) -> tuple[tuple, tuple]:
        """The droppers' windowed histories and the envelope's arrays, for
        :func:`~ocl_sim.solve.compiled_record.record_step`."""
        el = self.elongation
        droppers = (
            el.data, el.first_step, el.order, el.first_sorted, el.end_sorted, self.d_up,
            self.d_low,
        )  # fmt: skip
        return droppers, (self.node_idx, self.w_min, self.w_max, self.step_min)

    def _envelope(self, i: int, ue: NDArray) -> None:
        live = None if self._whole_next else self._live
        self._whole_next = False
        if live is None:
            w = ue[self.node_idx]
            lower = w < self.w_min
            self.w_min[lower] = w[lower]
            self.step_min[lower] = i
            np.maximum(self.w_max, w, out=self.w_max)
            return
        if self._compiled:
            envelope(ue, self.node_idx, live, self.w_min, self.w_max, self.step_min, i)
            return
        w = ue[self.node_idx[live]]
        lower = w < self.w_min[live]
        at = live[lower]
        self.w_min[at] = w[lower]
        self.step_min[at] = i
        self.w_max[live] = np.maximum(self.w_max[live], w)

    def record(self, i: int, ue: NDArray) -> None:
        """Step ``i``: ``ue`` in solver numbering with the ground entry (0 for fixed DOFs)."""
        el = self.elongation
        if self.droppers.size and el.whole:
            np.subtract(ue[self.d_up], ue[self.d_low], out=el.data[:, i])
        elif self.droppers.size and self._compiled:
            put_differences(el, i, ue, self.d_up, self.d_low)
        elif self.droppers.size:
            rows = el.rows_at(i)
            el.put(i, rows, ue[self.d_up[rows]] - ue[self.d_low[rows]])
        if self.node_idx.size:
            self._envelope(i, ue)


class Recorder:
    """The recorded quantities of every step ``0 … n_steps``."""

    def __init__(
        self,
        line: LineSystem,
        track: ContactTrack,
        n_z: int,
        n_steps: int,
        support_points: Sequence[Point],
        probes: Sequence[Point],
        section_m: tuple[float, float] | None = None,
        record_droppers: bool = True,
        history: tuple[float | None, int] = (None, 0),
    ) -> None:
        """``history``: ``(half_width_m, margin_steps)`` of the supports' and droppers' windows
        (:func:`history_windows`; ``analysis.history_window_m``), ``None``: whole records."""
        self.track = track

        def windows(x_m: NDArray[np.float64]) -> tuple[NDArray[np.intp], int]:
            return history_windows(x_m, track.x_m, *history)

        self.section = SectionRecord(line, section_m, n_steps, record_droppers, windows)
        self.support_points = list(support_points)
        self.probes = list(probes)
        sup_dofs, sup_N = _rows(line, self.support_points)
        self.prb_dofs, self.prb_N = _rows(line, self.probes)
        # points on nodes (every support is one) are read directly: weight 1 on one w DOF
        k_max = np.argmax(np.abs(sup_N), axis=1) if sup_N.size else np.zeros(0, dtype=np.intp)
        unit = np.zeros_like(sup_N)
        unit[np.arange(k_max.size), k_max] = 1.0
        self.sup_nodal = bool(sup_N.size) and bool(np.abs(sup_N - unit).max() < 1e-12)
        self.sup_idx = sup_dofs[np.arange(k_max.size), k_max]
        self.sup_dofs, self.sup_N = sup_dofs, sup_N
        n_q = track.n_pairs
        self.F = np.zeros((n_steps + 1, n_q))
        self.z = np.zeros((n_steps + 1, n_z))
        self.wire = np.full((n_steps + 1, n_q), np.nan)
        # support by step (the layout of TimeSeries.support_displacement_m), each support over
        # its window (analysis.history_window_m): whole histories of a whole-line section grow
        # as length x duration; they are kept once, not copied
        x_s = np.array([p[2] for p in self.support_points], dtype=float)
        self.sup = WindowedRows(*windows(x_s), n_steps)
        self.prb = np.zeros((n_steps + 1, self.prb_dofs.shape[0]))
        self.n_slack = np.zeros(n_steps + 1, dtype=np.intp)
        self._ground_idx = np.full(self.sup_idx.size, line.ground, dtype=np.intp)  # ue = 0 there
        self._compiled = kernels.available()
        # one compiled call per step (supports on nodes, as every support is one)
        #: the arrays of :func:`~ocl_sim.solve.compiled_record.record_step` (None: from numpy)
        self.packed: tuple | None = None
        if self._compiled and (self.sup_nodal or not self.sup_dofs.size):
            sup = self.sup
            droppers, env = self.section.compiled_arrays()
            self.packed = (
                (self.F, self.z, self.wire, self.n_slack, track.static_height_m, track.dofs,
                 track.shape),
                (sup.data, sup.first_step, sup.order, sup.first_sorted, sup.end_sorted,
                 self.sup_idx, self._ground_idx),
                (self.prb, self.prb_dofs, self.prb_N),
                droppers,
                env,
            )  # fmt: skip

    def read_indices(self) -> NDArray[np.intp]:
        """The solver indices :meth:`record` reads beyond the contact points' (the section's
        nodes, dropper ends, supports, probes)."""
        s, sup, prb = self.section, self.sup_dofs.ravel(), self.prb_dofs.ravel()
        return np.unique(np.concatenate([s.node_idx, s.d_up, s.d_low, sup, prb]).astype(np.intp))

    def record(self, i: int, ue: NDArray, F_pairs: NDArray, z_now: NDArray, n_slack: int) -> None:
        """Step ``i``: line displacement ``ue`` (solver numbering, with the ground entry)."""
        if self.packed is not None:
            record_step(i, ue, F_pairs, z_now, n_slack, self.section.live_nodes(), *self.packed)
            return
        track = self.track
        self.F[i] = F_pairs
        self.z[i] = z_now
        self.wire[i] = track.static_height_m[i] + np.einsum(
            "qk,qk->q", track.shape[i], ue[track.dofs[i]]
        )
        sup = self.sup
        if sup.whole and self.sup_nodal:
            sup.data[:, i] = ue[self.sup_idx]
        elif sup.whole and self.sup_dofs.size:
            sup.data[:, i] = np.einsum("sk,sk->s", self.sup_N, ue[self.sup_dofs])
        elif self.sup_dofs.size and self.sup_nodal and self._compiled:
            put_differences(sup, i, ue, self.sup_idx, self._ground_idx)
        elif self.sup_dofs.size:
            rows = sup.rows_at(i)
            if self.sup_nodal:
                sup.put(i, rows, ue[self.sup_idx[rows]])
            else:
                sup.put(i, rows, np.einsum("sk,sk->s", self.sup_N[rows], ue[self.sup_dofs[rows]]))
        if self.prb_dofs.size:
            self.prb[i] = np.einsum("sk,sk->s", self.prb_N, ue[self.prb_dofs])
        self.n_slack[i] = n_slack
        self.section.record(i, ue)

    def series(
        self,
        model: Model,
        pantographs: Sequence[PantographInput],
        pant: PantographStack,
        H_ref: NDArray[np.float64],
        t: NDArray[np.float64],
        xs: NDArray[np.float64],
        dropper_tension_N: NDArray[np.float64],
        steady_arm_force_N: NDArray[np.float64] | None = None,
    ) -> TimeSeries:
        """The time histories; ``H_ref`` the absolute head heights at the static start.

        ``dropper_tension_N``: the static tension of every dropper (forces of the section's
        droppers, :func:`dropper_force_N`); ``steady_arm_force_N``: the vertical force of every
        steady arm at rest (upwards positive, ``Equilibrium.steady_arm_force_N``), to which the
        registration stiffness adds ``−k·w`` (the arm's force histories of the section; none
        without it).

        Raises
        ------
        SolverError
            If a force or a pantograph displacement is NaN.
        """
        out_F, out_z = self.F, self.z
        if not (np.isfinite(out_F).all() and np.isfinite(out_z).all()):
            raise SolverError(
                "the solution contains NaN; reduce solver.time_step_s or the contact stiffness"
            )
        n_steps = out_F.shape[0] - 1
        n_p = len(pantographs)
        n_w = len(self.track.wires)
        Fq = out_F.reshape(n_steps + 1, n_p, n_w)
        wire_h = self.wire.reshape(n_steps + 1, n_p, n_w)
        head_h = H_ref[None, :] + out_z[:, pant.heads]
        Fsum = Fq.sum(axis=2)
        with np.errstate(invalid="ignore", divide="ignore"):
            weighted = np.nansum(Fq * np.nan_to_num(wire_h), axis=2) / Fsum
        contact_h = np.where(Fsum > 0.0, weighted, head_h)
        rest_q = self.track.static_height_m.reshape(n_steps + 1, n_p, n_w)
        with np.errstate(invalid="ignore", divide="ignore"):
            rest_w = np.nansum(Fq * np.nan_to_num(rest_q), axis=2) / Fsum
            rest_any = np.nanmean(np.where(np.isfinite(rest_q), rest_q, np.nan), axis=2)
        rest_h = np.where(Fsum > 0.0, rest_w, rest_any)
        sp_, pr = self.support_points, self.probes
        return TimeSeries(
            time_s=t,
            pantograph_names=tuple(p.name for p in pantographs),
            contact_x_m=xs.T.copy(),
            contact_force_N=Fsum.T.copy(),
            contact_force_wire_N=np.transpose(Fq, (1, 2, 0)).copy(),
            contact_wire_names=tuple(model.wires[j].name for j in contact_wires(model)),
            contact_point_height_m=contact_h.T.copy(),
            head_height_m=head_h.T.copy(),
            pantograph_displacement_m=tuple(
                out_z[:, o : o + p.n_dof].T.copy()
                for p, o in zip(pantographs, pant.offsets[:-1], strict=True)
            ),
            support_names=tuple(s[0] for s in sp_),
            support_x_m=np.array([s[2] for s in sp_], dtype=float),
            support_displacement_m=self.sup.data,
            support_first_step=self.sup.first_step,
            probe_names=tuple(s[0] for s in pr),
            probe_x_m=np.array([s[2] for s in pr], dtype=float),
            probe_displacement_m=self.prb.T.copy(),
            contact_point_rest_height_m=rest_h.T.copy(),
            **self._section_series(model, t, dropper_tension_N, steady_arm_force_N),
        )

    def _section_series(self, model: Model, t, R, V0) -> dict:
        sec, d = self.section, model.droppers
        sel = sec.droppers
        names = [model.tension_lengths[int(d.tension_length[i])].name for i in sel]
        out = {
            "dropper_names": tuple(
                f"{tl}/{int(d.span[i]) + 1}/{int(d.index[i])}"
                + (f"/cw{int(d.cw[i]) + 1}" if d.cw[i] else "")
                for tl, i in zip(names, sel, strict=True)
            ),
            "dropper_x_m": d.x_m[sel].astype(float),
            "dropper_force_N": dropper_force_N(
                np.asarray(R, dtype=float)[sel],
                d.stiffness_tension_N_m[sel],
                d.stiffness_compression_N_m[sel],
                sec.elongation.data,
            ),
            "dropper_first_step": sec.elongation.first_step,
            "envelope_x_m": sec.node_x_m.copy(),
            "envelope_wire": tuple(model.wires[int(j)].name for j in sec.node_wire),
            "envelope_min_m": np.where(np.isfinite(sec.w_min), sec.w_min, np.nan),
            "envelope_max_m": np.where(np.isfinite(sec.w_max), sec.w_max, np.nan),
            "envelope_min_time_s": t[sec.step_min].astype(float),
        }
        sa = model.steady_arms
        sup_x = np.array([p[2] for p in self.support_points], dtype=float)
        arms = sup_x.size == sa.x_m.size and np.allclose(sup_x, sa.x_m)
        if V0 is not None and arms:
            lo, hi = sec.section_m
            keep = np.flatnonzero((sa.x_m >= lo - 1e-9) & (sa.x_m <= hi + 1e-9))
            force = self.sup.data[keep]  # V0 − k·w, in place: one array the size of the histories
            force *= -sa.stiffness_N_m[keep, None]
            force += np.asarray(V0, dtype=float)[keep, None]
            out |= {
                "steady_arm_names": tuple(self.support_points[k][0] for k in keep),
                "steady_arm_x_m": sa.x_m[keep].astype(float),
                "steady_arm_force_N": force,
                "steady_arm_first_step": self.sup.first_step[keep],
            }
        return out
