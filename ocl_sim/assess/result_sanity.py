"""Result sanity after a run: results outside what the model can represent (docs/results.md).

:func:`result_sanity_reasons` is used by the run's summary: a run with a reason — an uplift at a
support larger than the system height there, contact lost for longer than the clause-9
statistics can describe, a clause-9 value that is not finite — has the verdict
``"untrustworthy"``, never ``"pass"`` (exit status 3).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

__all__ = ["CONTACT_LOSS_BOUND_PCT", "result_sanity_reasons"]

#: Contact loss above which a run's results are untrustworthy [%]: ``100·Φ(−1)`` = 15.87 %, the
#: share a normally distributed force spends below ``F_m − σ`` (see :func:`result_sanity_reasons`).
CONTACT_LOSS_BOUND_PCT = 100.0 * 0.5 * math.erfc(1.0 / math.sqrt(2.0))


def _support_heights_m(model) -> dict[str, float]:
    sup = model.supports
    names = [tl.name for tl in model.tension_lengths]
    if model.form_finding == "elastic_supports":
        return {}  # a rigid rail: no messenger above it, no system height to exceed
    return {
        f"{names[int(sup.tension_length[s])]}/{int(sup.index[s]) + 1}": float(
            sup.mw_height_m[s] - sup.cw_height_m[s]
        )
        for s in range(sup.x_m.size)
    }


def result_sanity_reasons(results: Sequence[dict[str, Any]], model) -> list[str]:
    """Why the results of a run cannot be trusted (empty when they can).

    Two bounds that no meaningful result crosses:

    a. **Uplift at a support above the system height there** (3.26, 9.3): the contact wire at
       the steady arm would stand above the messenger's support point — it would have hit the
       cantilever; the model's wires pass through each other and report it anyway
       (system height: messenger minus contact-wire height of the support in the model).
    b. **Contact loss above** :data:`CONTACT_LOSS_BOUND_PCT` (15.9 %; 3.11, 9.2): the clause-9
       statistics describe the contact force by its mean and σ (with F_m ± 3σ as the
       statistical extremes). A force that is zero for longer than a normally distributed one
       spends below ``F_m − σ`` (``Φ(−1)``) is no longer such a signal: the pantograph is in
       flight for a sixth of the time, outside what its lumped in-contact model (6.2.2, A.3) was
       identified for, and F_m and σ describe the flight phases instead of the interaction.
       Tables A.6–A.8 expect 0 %. The contact loss is that of the filtered force
       (``contact_loss_pct``, the one the checks compare, 9.1): the unfiltered force of the
       penalty contact also drops to zero in chatter above 20 Hz (up to 2.4 % in the shipped
       cases, 32 % at 0.87 c), outside the frequency range of interest.

    Non-finite clause-9 values (mean or σ NaN) are a reason too.

    Parameters
    ----------
    results
        Per-pantograph results of :func:`ocl_sim.run.postprocess.postprocess`.
    model
        The model that was run (support heights).

    Returns
    -------
    list of str
        One line per reason.
    """
    heights = _support_heights_m(model)
    out = []
    for r in results:
        p = r.get("index")
        for key in ("mean_N", "std_N"):
            v = r.get(key)
            if v is None or not math.isfinite(float(v)):
                out.append(f"pantograph {p}: {key} is not a finite number")
        worst = None
        for u in r.get("uplift_at_supports", []):
            name = str(u.get("support", ""))
            base = name.rsplit("/cw", 1)[0] if "/cw" in name else name
            h = heights.get(base)
            up = float(u.get("uplift_mm", math.nan)) / 1e3
            if h is not None and math.isfinite(up) and up > h:
                if worst is None or up - h > worst[0] - worst[1]:
                    worst = (up, h, name, float(u.get("x_m", math.nan)))
        if worst is not None:
            up, h, name, x = worst
            out.append(
                f"pantograph {p}: uplift {1e3 * up:.0f} mm at support {name} ({x:.1f} m) is "
                f"larger than the system height there ({1e3 * h:.0f} mm): the contact wire "
                "would stand above the messenger's support, which no real line allows"
            )
        loss = float(r.get("contact_loss_pct", 0.0) or 0.0)
        if loss > CONTACT_LOSS_BOUND_PCT:
            out.append(
                f"pantograph {p}: contact lost {loss:.1f} % of the time, above "
                f"{CONTACT_LOSS_BOUND_PCT:.1f} % (the share below F_m - sigma of a normally "
                "distributed force): the clause-9 statistics then describe flight, not the "
                "interaction"
            )
    return out
