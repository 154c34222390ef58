"""A time step's recording in one compiled call (numba).

:meth:`ocl_sim.solve.recording.Recorder.record` stores, each step, the pairs' contact forces,
the pantographs' displacements, the contact wire's height at each contact point, the supports'
and probes' displacements, the number of slack droppers, the section's dropper elongations and
the section's envelope of the contact wire (9.3). From Python that is about ten numpy calls of
a few microseconds each, about a tenth of a fast step (docs/benchmarks.md, "The recording
compiled"); :func:`record_step` makes them one.

The same values as the numpy path: copies, differences ``ue[a] − ue[b]`` and the envelope's
comparisons do not round. The weighted sums at the contact points and probes (``Σ_k N_k
ue[d_k]``) are added here term after term, where numpy's ``einsum`` adds the even and the odd
terms apart: they agree to round-off (a recorded height, never fed back into the step).
"""

from __future__ import annotations

import numba

from ocl_sim.solve.compiled_step import _envelope, _put_differences

__all__ = ["record_step"]


@numba.njit(cache=True, nogil=True)
def record_step(  # pragma: no cover - compiled
    i, ue, F_pairs, z_now, n_slack, live, pairs, supports, probes, droppers, env,
):  # fmt: skip
    """Step ``i`` of the recording (see the module docstring).

    Parameters
    ----------
    i, ue, F_pairs, z_now, n_slack
        The step, the line's displacement (solver numbering, the ground entry last), the pairs'
        forces, the pantographs' displacements and the number of slack droppers.
    live
        The section's contact-wire nodes whose envelope is updated this step.
    pairs
        ``(F, z, wire, n_slack_all, static_height, dofs, shape)``: the records and the contact
        track.
    supports, droppers
        ``(data, first_step, order, first_sorted, end_sorted, ia, ib)`` of a
        :class:`~ocl_sim.solve.history.WindowedRows` and the DOFs whose difference it keeps
        (``ib`` the ground for the supports).
    probes
        ``(prb, dofs, N)``: the probes' record and their weights.
    env
        ``(node_idx, w_min, w_max, step_min)``: the section's envelope.
    """
    F, z, wire, n_slack_all, static_height, dofs, shape = pairs
    for q in range(F_pairs.size):
        F[i, q] = F_pairs[q]
    for j in range(z_now.size):
        z[i, j] = z_now[j]
    n_q, k = dofs.shape[1], dofs.shape[2]
    for q in range(n_q):
        s = 0.0
        for j in range(k):
            s += shape[i, q, j] * ue[dofs[i, q, j]]
        wire[i, q] = static_height[i, q] + s
    data, first_step, order, first_sorted, end_sorted, ia, ib = supports
    _put_differences(data, first_step, order, first_sorted, end_sorted, i, ue, ia, ib)
    prb, p_dofs, p_N = probes
    for r in range(p_dofs.shape[0]):
        s = 0.0
        for j in range(p_dofs.shape[1]):
            s += p_N[r, j] * ue[p_dofs[r, j]]
        prb[i, r] = s
    n_slack_all[i] = n_slack
    data, first_step, order, first_sorted, end_sorted, ia, ib = droppers
    _put_differences(data, first_step, order, first_sorted, end_sorted, i, ue, ia, ib)
    node_idx, w_min, w_max, step_min = env
    _envelope(ue, node_idx, live, w_min, w_max, step_min, i)
