"""What the time loop keeps of each step, and the time histories made of it at the end.

:class:`Recorder` stores, per step, the pair forces, the pantographs' displacements, the
contact wires' height at the contact points and the displacement of the recorded points
(supports and probes of the contact wire); :meth:`Recorder.series` turns them into a
:class:`~ocl_sim.results.timeseries.TimeSeries` (per pantograph: the sum over the wires it
touches, and the force-weighted contact-point height).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from ocl_sim.errors import SolverError
from ocl_sim.model.model import Model
from ocl_sim.results.timeseries import TimeSeries
from ocl_sim.solve.contact import ContactTrack, contact_wires
from ocl_sim.solve.line_system import LineSystem, PantographStack
from ocl_sim.solve.settings import PantographInput

__all__ = ["Point", "Recorder"]

#: A recorded point: ``(name, wire index, x_m)``.
Point = tuple[str, int, float]


def _rows(line: LineSystem, points: Sequence[Point]):
    if not points:
        return np.zeros((0, 4), dtype=np.intp), np.zeros((0, 4))
    ds, Ns = zip(*(line.point_rows(wi, [x]) for _, wi, x in points), strict=True)
    return np.concatenate(ds), np.concatenate(Ns)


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
    ) -> None:
        self.track = track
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
        self.sup = np.zeros((n_steps + 1, sup_dofs.shape[0]))
        self.prb = np.zeros((n_steps + 1, self.prb_dofs.shape[0]))
        self.n_slack = np.zeros(n_steps + 1, dtype=np.intp)

    def record(self, i: int, ue: NDArray, F_pairs: NDArray, z_now: NDArray, n_slack: int) -> None:
        """Step ``i``: line displacement ``ue`` (solver numbering, with the ground entry)."""
        track = self.track
        self.F[i] = F_pairs
        self.z[i] = z_now
        self.wire[i] = track.static_height_m[i] + np.einsum(
            "qk,qk->q", track.shape[i], ue[track.dofs[i]]
        )
        if self.sup_nodal:
            self.sup[i] = ue[self.sup_idx]
        elif self.sup_dofs.size:
            self.sup[i] = np.einsum("sk,sk->s", self.sup_N, ue[self.sup_dofs])
        if self.prb_dofs.size:
            self.prb[i] = np.einsum("sk,sk->s", self.prb_N, ue[self.prb_dofs])
        self.n_slack[i] = n_slack

    def series(
        self,
        model: Model,
        pantographs: Sequence[PantographInput],
        pant: PantographStack,
        H_ref: NDArray[np.float64],
        t: NDArray[np.float64],
        xs: NDArray[np.float64],
    ) -> TimeSeries:
        """The time histories; ``H_ref`` the absolute head heights at the static start.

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
            support_displacement_m=self.sup.T.copy(),
            probe_names=tuple(s[0] for s in pr),
            probe_x_m=np.array([s[2] for s in pr], dtype=float),
            probe_displacement_m=self.prb.T.copy(),
        )
