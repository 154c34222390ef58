"""Cross-field rules of the scenario language, beyond what each field's type can say.

Each rule returns ``(location, message)`` pairs so that errors point at the offending field.
The rules here check consistency (references exist, positions lie inside spans, spans add up);
they compute nothing that the model needs. A consistent scenario is then checked for physical
plausibility (:mod:`ocl_sim.assess.plausibility`: speed, time step, forces, memory), with the same
located messages, by :mod:`ocl_sim.assess.inputs` — the spec never computes.
"""

from collections.abc import Iterator

from ocl_sim.spec.catenary import CatenarySpec, DropperTableSpec
from ocl_sim.spec.defects import defects_problems
from ocl_sim.spec.locations import Loc
from ocl_sim.spec.scenario import Scenario

#: Table values are exact decimals; sums that should match agree to float rounding.
_EXACT_M = 1e-6

Problem = tuple[Loc, str]


def _positions(table: DropperTableSpec) -> list[float]:
    if table.positions_m is not None:
        return list(table.positions_m)
    out, x = [], 0.0
    for s in table.spacings_m[:-1]:
        x += s
        out.append(x)
    return out


def _table_in_span(
    table: DropperTableSpec, length_m: float, loc: Loc, tname: str
) -> Iterator[Problem]:
    if table.spacings_m is not None:
        total = sum(table.spacings_m)
        if abs(total - length_m) > _EXACT_M:
            yield (
                (*loc, "spacings_m"),
                f"dropper table {tname}: spacings add up to {total:.3f} m, "
                f"expected the span length {length_m:g} m",
            )
    for i, x in enumerate(_positions(table)):
        if not 0.0 < x < length_m:
            yield (
                (*loc, "positions_m", i),
                f"dropper table {tname}: dropper at {x:g} m lies outside the span, "
                f"expected 0 < x < {length_m:g} m",
            )


def _table_needs(cat: CatenarySpec, table: DropperTableSpec, loc: Loc, name: str):
    if (
        cat.form_finding == "design_heights"
        and table.presag_mm is None
        and (table.cw_heights_m is None)
    ):
        yield (
            loc,
            f"dropper table {name}: form_finding design_heights needs presag_mm or cw_heights_m",
        )
    if cat.form_finding == "dropper_lengths" and table.lengths_m is None:
        yield (loc, f"dropper table {name}: form_finding dropper_lengths needs lengths_m")
    d = cat.dropper
    if (
        table.stiffness_tension_N_m is None
        and d.stiffness_tension_N_m is None
        and (d.youngs_modulus_kN_mm2 is None or d.cross_section_mm2 is None)
    ):
        yield (
            loc,
            f"dropper table {name}: no dropper stiffness in tension, expected "
            "stiffness_tension_N_m here or in catenary.dropper (or its youngs_modulus_kN_mm2 "
            "and cross_section_mm2)",
        )
    if table.contact_wire is not None and 2 in table.contact_wire and cat.wires.contact.count < 2:
        yield (
            (*loc, "contact_wire"),
            f"dropper table {name}: contact wire 2 needs catenary.wires.contact.count: 2",
        )
    if table.upper_wire is not None and "stitch" in table.upper_wire and cat.wires.stitch is None:
        yield (
            (*loc, "upper_wire"),
            f"dropper table {name}: a stitch dropper needs catenary.wires.stitch",
        )


def catenary_problems(cat: CatenarySpec, base: Loc = ("catenary",)) -> Iterator[Problem]:
    """Check the catenary's internal consistency.

    Degenerate layouts are located errors too: no tension length at all, and an intermediate
    support whose messenger is not above its contact wire (a system height of zero or less:
    the wires would cross there, 7.2 "encumbrance at the supports"; at the anchors, the first
    and last support, both wires may end at one point).
    """
    if cat.uniform is None and not cat.tension_lengths:
        yield (
            (*base, "tension_lengths"),
            "no tension length, expected at least one (or a uniform layout)",
        )
        return
    if cat.uniform is not None:
        u = cat.uniform
        loc = (*base, "uniform", "droppers")
        yield from _table_in_span(u.droppers, u.span_length_m, loc, "uniform")
        yield from _table_needs(cat, u.droppers, loc, "uniform")
        if u.stitch_length_m is not None and cat.wires.stitch is None:
            yield ((*base, "uniform", "stitch_length_m"), "stitch wires need catenary.wires.stitch")
        if u.droppers.upper_wire is not None and "stitch" in u.droppers.upper_wire:
            half = (u.stitch_length_m or 0.0) / 2.0
            for i, (x, w) in enumerate(
                zip(_positions(u.droppers), u.droppers.upper_wire, strict=True)
            ):
                if w == "stitch" and not (x < half or x > u.span_length_m - half):
                    yield (
                        (*loc, "upper_wire", i),
                        f"stitch dropper at {x:g} m is not under a "
                        f"stitch wire (half length {half:g} m), expected it within reach",
                    )
        return
    for name, table in cat.dropper_tables.items():
        yield from _table_needs(cat, table, (*base, "dropper_tables", name), name)
    names: set[str] = set()
    for t, tl in enumerate(cat.tension_lengths):
        tloc = (*base, "tension_lengths", t)
        if tl.name in names:
            yield ((*tloc, "name"), f"duplicate tension length name {tl.name!r}, expected unique")
        names.add(tl.name)
        if tl.layout is not None:
            yield from _layout_problems(cat, tl.layout, (*tloc, "layout"))
            continue
        for s in range(1, len(tl.supports)):
            if tl.supports[s].x_m <= tl.supports[s - 1].x_m:
                yield ((*tloc, "supports", s, "x_m"), "support chainages must increase strictly")
        for s, sup in enumerate(tl.supports[1:-1], start=1):  # anchors may join the wires
            if sup.mw_height_m <= sup.cw_height_m:
                yield (
                    (*tloc, "supports", s, "mw_height_m"),
                    f"messenger height {sup.mw_height_m:g} m is not above the contact-wire "
                    f"height {sup.cw_height_m:g} m, expected a positive system height",
                )
        for s, span in enumerate(tl.spans):
            sloc = (*tloc, "spans", s)
            if s + 1 < len(tl.supports):
                gap = tl.supports[s + 1].x_m - tl.supports[s].x_m
                if abs(gap - span.length_m) > _EXACT_M:
                    yield (
                        (*sloc, "length_m"),
                        f"span length {span.length_m:g} m, but its "
                        f"supports are {gap:.3f} m apart, expected equal",
                    )
            if span.droppers is None:
                continue
            table = cat.dropper_tables.get(span.droppers)
            if table is None:
                known = ", ".join(sorted(cat.dropper_tables)) or "none defined"
                yield (
                    (*sloc, "droppers"),
                    f"unknown dropper table {span.droppers!r}, expected one of: {known}",
                )
                continue
            yield from _table_in_span(table, span.length_m, (*sloc, "droppers"), span.droppers)
            if table.upper_wire is not None:
                left, right = tl.supports[s], tl.supports[s + 1]
                reach_left = left.stitch_after_m or 0.0
                reach_right = span.length_m - (right.stitch_before_m or 0.0)
                for i, (x, w) in enumerate(zip(_positions(table), table.upper_wire, strict=True)):
                    if w == "stitch" and not (x < reach_left or x > reach_right):
                        yield (
                            (*sloc, "droppers"),
                            f"dropper table {span.droppers}: stitch "
                            f"dropper {i + 1} at {x:g} m is not under a stitch wire of this "
                            "span's supports, expected it within their stitch lengths",
                        )


def _layout_problems(cat: CatenarySpec, layout, loc: Loc) -> Iterator[Problem]:
    """A generated tension length: its dropper table exists and fits every span length."""
    if layout.droppers is None:
        return
    table = cat.dropper_tables.get(layout.droppers)
    if table is None:
        known = ", ".join(sorted(cat.dropper_tables)) or "none defined"
        yield (
            (*loc, "droppers"),
            f"unknown dropper table {layout.droppers!r}, expected one of: {known}",
        )
        return
    for length in sorted(set(layout.span_list_m)):
        yield from _table_in_span(table, length, (*loc, "droppers"), layout.droppers)
    if table.upper_wire is not None and "stitch" in table.upper_wire:
        yield (
            (*loc, "droppers"),
            f"dropper table {layout.droppers}: a layout has no stitch wires, expected "
            "messenger droppers (or supports and spans written out)",
        )


def line_extent_m(cat: CatenarySpec) -> tuple[float, float]:
    """Chainage of the first and last support of the whole line [m]."""
    if cat.uniform is not None:
        return 0.0, cat.uniform.span_length_m * cat.uniform.n_spans
    starts = [tl.support_x_m(1) for tl in cat.tension_lengths]
    ends = [tl.support_x_m(tl.n_supports) for tl in cat.tension_lengths]
    return min(starts), max(ends)


def scenario_problems(sc: Scenario) -> list[Problem]:
    """Every cross-field problem of a scenario, in document order.

    Consistency only: the physical plausibility of a consistent scenario (speed against the wave
    speed, time step against the frequency range, filter and speed, contact forces, memory) needs
    computed quantities and is judged one stage later, by
    :func:`ocl_sim.assess.inputs.validate_document`.
    """
    cat = sc.catenary
    if cat is None:
        problems: list[Problem] = []
        lo = sc.rigid_rail.sections[0].start_m
        hi = sc.rigid_rail.sections[-1].end_m
    else:
        problems = list(catenary_problems(cat))
        problems += defects_problems(cat.defects, cat.form_finding, ("catenary", "defects"))
        if cat.uniform is None and not cat.tension_lengths:
            return problems  # no line: nothing below can be checked
        lo, hi = line_extent_m(cat)
    for i, p in enumerate(sc.operation.train):
        if p.pantograph not in sc.pantographs:
            known = ", ".join(sorted(sc.pantographs))
            problems.append(
                (
                    ("operation", "train", i, "pantograph"),
                    f"unknown pantograph model {p.pantograph!r}, expected one of: {known}",
                )
            )
    train_length = sc.operation.train[-1].distance_m
    if train_length >= hi - lo:
        problems.append(
            (
                ("operation", "train"),
                f"the train ({train_length:g} m between first "
                f"and last pantograph) is longer than the line ({hi - lo:g} m)",
            )
        )
    start = sc.operation.start_chainage_m
    if start is not None and not (lo + train_length <= start <= hi):
        problems.append(
            (
                ("operation", "start_chainage_m"),
                f"start {start:g} m puts pantographs "
                f"off the line, expected {lo + train_length:g} to {hi:g} m",
            )
        )
    section = sc.analysis.section
    sloc = ("analysis", "section")
    if section.kind == "chainage":
        if not (lo <= section.start_m and section.end_m <= hi):
            problems.append(
                (
                    sloc,
                    f"section {section.start_m:g}–{section.end_m:g} m is not "
                    f"inside the line, expected within {lo:g}–{hi:g} m",
                )
            )
    elif cat is None:
        problems.append(
            (
                (*sloc, "kind"),
                "a rigid rail's analysis section is given by chainage, expected kind: chainage",
            )
        )
    elif section.kind == "middle_spans":
        if cat.uniform is None:
            problems.append(
                (
                    (*sloc, "kind"),
                    "middle_spans needs a uniform catenary layout, expected chainage or supports",
                )
            )
        elif section.n_spans > cat.uniform.n_spans - 2:
            problems.append(
                (
                    (*sloc, "n_spans"),
                    f"{section.n_spans} spans leave no span at the "
                    f"ends of a {cat.uniform.n_spans}-span line, expected at most "
                    f"{cat.uniform.n_spans - 2}",
                )
            )
    else:
        tls = {tl.name: tl for tl in cat.tension_lengths or []}
        xs = []
        for end in ("start", "end"):
            ref = getattr(section, end)
            tl = tls.get(ref.tension_length)
            if tl is None:
                problems.append(
                    (
                        (*sloc, end, "tension_length"),
                        f"unknown tension length "
                        f"{ref.tension_length!r}, expected one of: {', '.join(tls)}",
                    )
                )
            elif ref.support > tl.n_supports:
                problems.append(
                    (
                        (*sloc, end, "support"),
                        f"tension length {tl.name} has "
                        f"{tl.n_supports} supports, got support {ref.support}",
                    )
                )
            else:
                xs.append(tl.support_x_m(ref.support))
        if len(xs) == 2 and xs[1] <= xs[0]:
            problems.append((sloc, "the section's end support must lie after its start support"))
    static = sc.validation.static
    if static is not None and cat is None:
        problems.append(
            (
                ("validation", "static"),
                "the static validation of 7.3 does not apply to a rigid rail (IEC 63453 7.1: "
                "only the contact force is validated), expected no validation.static",
            )
        )
    elif static is not None:
        if static.table.startswith("A.") and cat.uniform is None:
            problems.append(
                (
                    ("validation", "static", "table"),
                    f"Table {static.table} belongs "
                    "to a uniform Annex A line, expected a uniform catenary layout",
                )
            )
        tls = {tl.name: tl for tl in cat.tension_lengths or []}
        for j, ref in enumerate(static.spans):
            tl = tls.get(ref.tension_length)
            if tl is None or ref.span > tl.n_spans:
                problems.append(
                    (
                        ("validation", "static", "spans", j),
                        f"no span {ref.span} in tension length {ref.tension_length!r}",
                    )
                )
    if sc.solver.integrator != "hht" and sc.solver.hht_alpha != 0.0:
        problems.append((("solver", "hht_alpha"), "hht_alpha is only used with integrator: hht"))
    return problems
