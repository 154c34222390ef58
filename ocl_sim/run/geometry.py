"""Where things are on the line: spans, the analysis section, steady arms, probes.

Plain functions of the compiled :class:`~ocl_sim.model.model.Model` (and the scenario where the
user named something): :mod:`ocl_sim.run.plan` places the train with them,
:mod:`ocl_sim.run.postprocess` cuts the results to the section and names the supports.
"""

from __future__ import annotations

import numpy as np

from ocl_sim.errors import ModelError
from ocl_sim.model.compile import catenary_layouts
from ocl_sim.model.model import Model
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "analysis_section_m",
    "label_of",
    "line_spans",
    "longest_contact_element_m",
    "probe_points",
    "support_labels",
    "support_points",
]


def line_spans(model: Model) -> list[tuple[float, float, int]]:
    """Every span of every tension length, ``(start_m, end_m, tension length index)``, sorted."""
    out = []
    for itl, tl in enumerate(model.tension_lengths):
        for a, L in zip(tl.span_start_m, tl.span_length_m, strict=True):
            out.append((float(a), float(a + L), itl))
    return sorted(out)


def analysis_section_m(model: Model, scenario: Scenario) -> tuple[float, float]:
    """Chainage of the analysis section (clauses 8, 10.2, 11.3).

    ``middle_spans``: the middle ``n`` spans of the line (distinct support chainages of all
    tension lengths), boundary supports included; ``supports``: from one named support to
    another; ``chainage``: as given.

    Returns
    -------
    start_m, end_m
    """
    sec = scenario.analysis.section
    if sec.kind == "chainage":
        return float(sec.start_m), float(sec.end_m)
    if sec.kind == "supports":

        def where(ref) -> float:
            try:
                itl = model.tension_length_index(ref.tension_length)
            except KeyError:
                raise ModelError(
                    f"analysis.section: no tension length {ref.tension_length!r}"
                ) from None
            sup = model.tension_lengths[itl].supports
            if not 1 <= ref.support <= sup.size:
                raise ModelError(
                    f"analysis.section: tension length {ref.tension_length!r} has {sup.size} "
                    f"supports, not {ref.support}"
                )
            return float(model.supports.x_m[sup[ref.support - 1]])

        a, b = where(sec.start), where(sec.end)
        if b <= a:
            raise ModelError("analysis.section: the end support lies before the start support")
        return a, b
    xs = np.unique(np.round(model.supports.x_m, 6))
    n_spans = xs.size - 1
    if sec.n_spans > n_spans:
        raise ModelError(
            f"analysis.section: {sec.n_spans} middle spans asked, the line has {n_spans}"
        )
    first = (n_spans - sec.n_spans) // 2
    return float(xs[first]), float(xs[first + sec.n_spans])


def support_labels(scenario: Scenario) -> dict[str, str]:
    """Source labels of the supports (``SupportSpec.label``, e.g. ``"M13"``) by support name.

    Names as :func:`support_points` (``"<tension length>/<support number>"``, without the
    ``"/cw2"`` suffix); supports without a label are not in the mapping.
    """
    if scenario.catenary is None:
        return {}  # a rigid rail's supports are numbered, not named
    return {
        f"{tl.name}/{i + 1}": s.label
        for tl in catenary_layouts(scenario.catenary)
        for i, s in enumerate(tl.supports)
        if s.label
    }


def label_of(name: str, labels: dict[str, str]) -> str | None:
    """The label of a support point named as :func:`support_points` (``/cw2`` ignored)."""
    base = name.rsplit("/cw", 1)[0] if "/cw" in name else name
    return labels.get(base)


def support_points(model: Model) -> list[tuple[str, int, float]]:
    """Every steady arm (intermediate support × contact wire): ``(name, wire, x_m)``.

    Names are ``"<tension length>/<support number>"`` (1-based, as Tables B.8–B.10), with
    ``"/cw2"`` for the second of twin contact wires.
    """
    sa, sup = model.steady_arms, model.supports
    out = []
    for k in range(sa.support.size):
        s = int(sa.support[k])
        tl = model.tension_lengths[int(sup.tension_length[s])].name
        wire = model.wires[int(sa.wire[k])]
        suffix = "" if not wire.contact_index else f"/cw{wire.contact_index + 1}"
        out.append((f"{tl}/{int(sup.index[s]) + 1}{suffix}", int(sa.wire[k]), float(sa.x_m[k])))
    return out


def probe_points(model: Model, scenario: Scenario) -> list[tuple[str, int, float]]:
    """The probes of ``analysis.probes`` on the (first) contact wire: ``(name, wire, x_m)``.

    Raises
    ------
    ModelError
        A probe lies on no contact wire (of its tension length, where one is named).
    """
    out = []
    for pr in scenario.analysis.probes:
        cands = [
            i
            for i, w in enumerate(model.wires)
            if w.role == "contact"
            and w.contact_index in (0, None)
            and (pr.tension_length is None or w.tension_length == pr.tension_length)
            and w.x_m[0] <= pr.x_m <= w.x_m[-1]
        ]
        if not cands:
            raise ModelError(f"analysis.probes: {pr.name!r} at {pr.x_m} m is on no contact wire")
        out.append((pr.name, cands[0], float(pr.x_m)))
    return out


def longest_contact_element_m(model: Model) -> float:
    """Longest element of the contact wires [m] (the mesh's resolution along the line)."""
    return max(float(np.max(w.element_length_m)) for w in model.wires if w.role == "contact")
