"""Gradient zones given span by span (source 003 §4.3, Table 4.3, eq. (4.3)): support heights,
and the dropper lengths of the gradient spans from the ``design_heights`` form finding."""

from pathlib import Path

import numpy as np
import pytest

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.model.compile import compile_model
from ocl_sim.model.layout import layout_heights_m
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.spec.layout import TensionLengthLayoutSpec

#: Table 4.3 of source 003: half a gradient zone, 55 m spans (span gradients [‰]).
TABLE_4_3 = [-0.5, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -0.5]
#: Its "CW height (m)" row at supports 1–9 as printed (rounded to the mm).
TABLE_4_3_CW_M = [4.700, 4.673, 4.618, 4.563, 4.508, 4.453, 4.398, 4.343, 4.315]

SPAN_M = 55.0
FIRST = 3  # the zone's first span
N_SPANS = 2 + len(TABLE_4_3) + 2
POSITIONS_M = [4.50, 10.25, 16.0, 21.75, 27.50, 33.25, 39.00, 44.75, 50.50]  # Table A.2
PRESAG_MM = [0, 24, 41, 52, 55, 52, 41, 24, 0]


def test_support_heights_are_those_of_table_4_3():
    layout = TensionLengthLayoutSpec(
        spans={"length_m": SPAN_M, "count": 9},
        contact_wire_height_m=4.7,
        encumbrance_m=1.4,
        gradient_zones=[{"first_span": 1, "span_gradients_permille": TABLE_4_3 + [0.0]}],
    )
    heights = layout_heights_m(layout)
    cw = [h for h, _ in heights]
    # the table prints the heights rounded to the mm: agreement within half a mm
    assert cw[:9] == pytest.approx(TABLE_4_3_CW_M, abs=0.5e-3)
    assert cw[9] == pytest.approx(cw[8], abs=1e-12)  # the bridge span (0 ‰) stays level
    # ratio 1 (default): the system height falls with the contact wire, eq. (4.3)
    for cw_m, mw_m in heights:
        assert mw_m - cw_m == pytest.approx(1.4 + (cw_m - 4.7), abs=1e-12)


def test_ratio_zero_keeps_the_system_height_as_the_simple_form():
    zone = {"first_span": 2, "span_gradients_permille": [2.5, 2.5, 2.5]}
    graded = TensionLengthLayoutSpec(
        span_lengths_m=[50.0, 40.0, 40.0, 60.0, 50.0],
        contact_wire_height_m=5.3,
        encumbrance_m=1.2,
        gradient_zones=[{**zone, "system_height_change_ratio": 0.0}],
    )
    simple = TensionLengthLayoutSpec.model_validate(
        {
            **graded.model_dump(exclude={"gradient_zones"}),
            "gradient": {"permille": 2.5, "first_span": 2, "last_span": 4},
        }
    )
    assert layout_heights_m(graded) == layout_heights_m(simple)


def scenario_text(zone: str, dropper_mass_kg_m: float) -> str:
    table = f"""    gz:
      positions_m: {POSITIONS_M}
      presag_mm: {PRESAG_MM}
"""
    return f"""name: gradient_zone_test
catenary:
  include: ocl:catenaries/annexA_ac_simple
  uniform: null
  dropper: {{stiffness_tension_N_m: 200000, mass_per_length_kg_m: {dropper_mass_kg_m}}}
  dropper_tables:
{table}  tension_lengths:
    - name: T
      layout:
        spans: {{length_m: {SPAN_M}, count: {N_SPANS}}}
        contact_wire_height_m: 4.7
        encumbrance_m: 1.4
        droppers: gz
{zone}pantographs:
  AC: {{include: ocl:pantographs/annexA_ac}}
operation:
  speed_kmh: 225
  train:
    - {{pantograph: AC, distance_m: 0, force: {{kind: mean, mean_contact_force_N: 110}}}}
solver: {{include: ocl:solver/default}}
analysis:
  section:
    kind: supports
    start: {{tension_length: T, support: 2}}
    end: {{tension_length: T, support: {N_SPANS}}}
"""


ZONE = f"""        gradient_zones:
          - first_span: {FIRST}
            span_gradients_permille: {TABLE_4_3}
"""


def dropper_lengths(tmp_path: Path, name: str, text: str):
    path = tmp_path / name
    path.write_text(text)
    model = compile_model(load_scenario(path).scenario)
    eq = solve_equilibrium(model)
    d = model.droppers
    return np.asarray(d.x_m), np.asarray(d.span), np.asarray(eq.dropper_length_m)


def eq_4_3_reduction_m(span: int, position_m: float) -> float:
    """Eq. (4.3)'s term ``h_r[Σ_{k<j} g_k + g_j p_i/L_j]`` with ``h_r = L/1000`` per ‰ (the
    contact wire's fall over a 1 ‰ span): the contact wire's height change at the dropper."""
    g = [0.0] * N_SPANS
    g[FIRST - 1 : FIRST - 1 + len(TABLE_4_3)] = TABLE_4_3
    before = sum(g[: span - 1]) * SPAN_M / 1000.0
    return before + g[span - 1] * position_m / 1000.0


def bending_bound_m(span: int) -> float:
    """How far the wires' bending stiffness moves a dropper length of ``span`` off eq. (4.3) [m].

    Eq. (4.3) is exact for strings: the graded line is the regular one plus, in each span, a
    linear function (contact wire Δ(x), messenger 2Δ(x) with ratio 1), which loads a string
    nowhere but at the supports, where it kinks and the steady arm and messenger support take
    the difference. A wire of bending stiffness cannot kink: over ``l = √(EI/T)`` (round wires,
    ``EI = E A²/(4π)``: 0.090 m contact, 0.083 m messenger) it rounds a kink of angle ``δ``,
    which moves the wire's straight parts as if the support were ``δ l/2`` off (the boundary
    layer ``(δ l/2) e^(−|x|/l)``, first order in ``l``). For the messenger, free between its
    supports, that is a shift of up to ``δ_m l_m/2`` at the droppers; the contact wire, held at
    its droppers, instead passes ``T_c (δ_c l_c/2)/a`` to each of the two droppers at ``a`` from
    the support, which lifts the messenger by at most ``2 T_c (δ_c l_c/2)/a · a/H`` (a string's
    influence ``x_<(L − x_>)/(H L) ≤ a/H``). Summed over the span's two supports; the mesh
    (0.41 m elements) does not resolve ``l``, so the layer's amplitude is known to its order
    only: the bound is twice the estimate.
    """
    cw, mw = (22000.0, 100e9, 150e-6), (16000.0, 97e9, 120e-6)  # Table A.1: T, E, A
    l_c, l_m = (np.sqrt(E * A**2 / (4 * np.pi) / T) for T, E, A in (cw, mw))
    g = [0.0] * N_SPANS
    g[FIRST - 1 : FIRST - 1 + len(TABLE_4_3)] = TABLE_4_3
    g = [0.0, *g, 0.0]  # the anchors: no span beyond
    total = 0.0
    for gap in range(len(g) - 1):  # support ``gap`` (from 0), between g[gap] and g[gap + 1]
        d_c = abs(g[gap + 1] - g[gap]) / 1000.0
        own = 2.0 * d_c * l_m / 2.0 + cw[0] * d_c * l_c / mw[0]
        if gap in (span - 1, span):  # the span's own supports
            total += own
        elif gap in (span - 2, span + 1):  # one support further
            total += max(2.0 * d_c * l_m / 2.0 * l_m, d_c * l_c / 2.0 * l_c) / SPAN_M
    return 2.0 * total


def test_dropper_lengths_of_the_gradient_spans_follow_eq_4_3(tmp_path):
    """Droppers of no mass per length (their weights do not change with their lengths): the
    equilibrium is linear (``K w = f``), the graded line's droppers are the regular line's plus
    eq. (4.3), within what the wires' bending stiffness adds (:func:`bending_bound_m`)."""
    x0, span0, l0 = dropper_lengths(tmp_path, "flat.yaml", scenario_text("", 0.0))
    x1, span1, l1 = dropper_lengths(tmp_path, "graded.yaml", scenario_text(ZONE, 0.0))
    assert np.array_equal(x0, x1) and np.array_equal(span0, span1)
    want = np.array(
        [
            eq_4_3_reduction_m(int(s) + 1, x - SPAN_M * int(s))
            for s, x in zip(span1, x1, strict=True)
        ]
    )
    bound = np.array([bending_bound_m(int(s) + 1) for s in span1])
    assert np.all(np.abs(l1 - l0 - want) <= bound + 1e-9)
    # the reduction is real: 0.385 m under the level span after the zone, while the bending
    # stays below half a mm, the resolution of Table 4.3's heights
    assert min(want) == pytest.approx(-0.385, abs=1e-12)
    assert bound.max() < 0.5e-3
