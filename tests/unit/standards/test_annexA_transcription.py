"""The Annex A components against the standard's text (Tables A.1, A.5) and its data (A.2–A.4).

Every number of the three reference catenaries and the two reference pantographs is compared
with the cell of the source table, so a single wrong digit fails. The source text sits in
``shared/seeds`` beside the checkout (CI has it); the comparison is skipped where it is absent.
The geometry (positions, pre-sag, contact wire, dropper stiffness) is compared with the
standard's data file, which has its own cell-by-cell tests against the text.
"""

import functools
import os
from pathlib import Path

import pytest
import yaml
from builders import COMPONENTS, ROOT

from ocl_sim.spec.kinds import KINDS
from ocl_sim.standards.static_tables import static_reference

LINES = {  # column of Table A.1 -> component file
    0: ("annexA_ac_simple", "A.2"),
    1: ("annexA_ac_stitched", "A.3"),
    2: ("annexA_dc_simple", "A.4"),
}
SECTIONS = (
    "Contact wires",
    "Messenger wires",
    "Stitch wire",
    "Droppers",
    "Steady arm / Contact wire support",
    "Messenger wire support",
)


@functools.cache
def _source() -> list[str]:
    for d in (
        os.environ.get("OCL_SIM_SEEDS_DIR"),
        ROOT / "shared" / "seeds",
        ROOT.parent / "shared" / "seeds",
    ):
        if d and (Path(d) / "001_45b01cd35d9b4328.txt").is_file():
            return (Path(d) / "001_45b01cd35d9b4328.txt").read_text(encoding="utf-8").splitlines()
    pytest.skip("source text 001_45b01cd35d9b4328.txt not available")


@functools.cache
def _table_a1() -> dict[tuple[str, str], list[str]]:
    lines = _source()
    start = next(i for i, s in enumerate(lines) if s.startswith("Table A.1 \u2013"))
    end = next(i for i in range(start, len(lines)) if lines[i].startswith("A.2.2 "))
    cells: dict[tuple[str, str], list[str]] = {}
    section = "geometry"
    for line in lines[start + 1 : end]:
        parts = line.split("\t")
        label = parts[0].strip()
        if label in SECTIONS:
            section = label
        elif label and len(parts) >= 5:
            cells[(section, label)] = [p.strip() for p in parts[2:5]]
    return cells


def _num(cell: str) -> float:
    return float(cell.replace("(each)", "").replace("±", "").replace(" ", "").replace(",", "."))


def _component(kind: str, name: str) -> dict:
    return yaml.safe_load((COMPONENTS / kind / f"{name}.yaml").read_text(encoding="utf-8"))


@functools.cache
def _catenary(name: str) -> dict:
    """The catenary component with the schema's defaults filled in (what the compiler sees)."""
    return KINDS["catenary"].model_validate(_component("catenaries", name)).model_dump()


A1_FIELDS = [  # (section, Table A.1 label, path in the catenary file, factor file/table)
    ("geometry", "span length", ("uniform", "span_length_m"), 1),
    ("geometry", "Encumbrance", ("uniform", "encumbrance_m"), 1),
    ("geometry", "length of stitch wire", ("uniform", "stitch_length_m"), 1),
    ("geometry", "stagger of contact wire", ("uniform", "cw_stagger_m"), 1),
    ("Contact wires", "number of contact wires", ("wires", "contact", "count"), 1),
    ("Contact wires", "tension per wire", ("wires", "contact", "tension_N"), 1),
    ("Contact wires", "mass per length unit", ("wires", "contact", "mass_per_length_kg_m"), 1),
    ("Contact wires", "Young's Modulus E", ("wires", "contact", "youngs_modulus_kN_mm2"), 1),
    ("Contact wires", "cross section", ("wires", "contact", "cross_section_mm2"), 1),
    ("Messenger wires", "Young's Modulus E", ("wires", "messenger", "youngs_modulus_kN_mm2"), 1),
    ("Messenger wires", "cross section", ("wires", "messenger", "cross_section_mm2"), 1),
    ("Messenger wires", "tension", ("wires", "messenger", "tension_N"), 1),
    ("Messenger wires", "mass per length unit", ("wires", "messenger", "mass_per_length_kg_m"), 1),
    ("Stitch wire", "Young's Modulus E", ("wires", "stitch", "youngs_modulus_kN_mm2"), 1),
    ("Stitch wire", "cross section", ("wires", "stitch", "cross_section_mm2"), 1),
    ("Stitch wire", "tension", ("wires", "stitch", "tension_N"), 1),
    ("Stitch wire", "mass per length unit", ("wires", "stitch", "mass_per_length_kg_m"), 1),
    ("Stitch wire", "clamp to messenger wire", ("stitch_clamp_kg",), 1),
    ("Droppers", "stiffness for tension", ("dropper", "stiffness_tension_N_m"), 1),
    ("Droppers", "stiffness for compression", ("dropper", "stiffness_compression_N_m"), 1),
    ("Droppers", "clamp on messenger wire", ("dropper", "clamp_messenger_kg"), 1),
    ("Droppers", "clamp on contact wire", ("dropper", "clamp_contact_kg"), 1),
    ("Droppers", "mass per length unit", ("dropper", "mass_per_length_kg_m"), 1),
    (
        "Steady arm / Contact wire support",
        "number of steady arms per support",
        ("steady_arm", "count"),
        1,
    ),
    ("Steady arm / Contact wire support", "length", ("steady_arm", "length_m"), 1),
    (
        "Steady arm / Contact wire support",
        "mass per length unit",
        ("steady_arm", "mass_per_length_kg_m"),
        1,
    ),
    ("Steady arm / Contact wire support", "mass of clamp", ("steady_arm", "clamp_mass_kg"), 1),
    ("Messenger wire support", "stiffness", ("messenger_support", "stiffness_N_m"), 1000),
    ("Messenger wire support", "damping", ("messenger_support", "damping_Ns_m"), 1),
]


def _get(data: dict, path: tuple[str, ...]):
    for key in path:
        if not isinstance(data, dict) or key not in data:
            return None
        data = data[key]
    return data


@pytest.mark.parametrize("column", sorted(LINES), ids=[LINES[c][0] for c in sorted(LINES)])
@pytest.mark.parametrize("row", A1_FIELDS, ids=[f"{r[0]}:{r[1]}" for r in A1_FIELDS])
def test_catenary_matches_table_a1(row, column):
    section, label, path, factor = row
    cell = _table_a1()[(section, label)][column]
    name, _ = LINES[column]
    value = _get(_catenary(name), path)
    if cell in ("-", "fixed") or cell.startswith("see Table"):
        if cell == "fixed" and path[0] == "messenger_support":
            assert _component("catenaries", name)["messenger_support"]["kind"] == "fixed"
        elif cell.startswith("see Table"):
            assert value is None  # per-dropper values in the dropper table
        else:
            assert not value, f"{name}: {'.'.join(path)} given but Table A.1 has '-'"
        return
    assert value is not None, f"{name}: {'.'.join(path)} missing (Table A.1: {cell})"
    assert value == pytest.approx(_num(cell) * factor, rel=1e-12), f"{name}: {'.'.join(path)}"


def test_presag_at_midspan_matches_table_a1():
    cells = _table_a1()[("geometry", "maximum pre-sag at midspan")]
    for column, (name, _) in LINES.items():
        presag = _component("catenaries", name)["uniform"]["droppers"]["presag_mm"]
        # DC simple: the table's 32 mm is "sinusoidal at mid-span"; no dropper sits at midspan,
        # so only the largest dropper value can be compared, and it must not exceed it.
        assert max(presag) <= _num(cells[column]), name
        if column != 2:
            assert max(presag) == _num(cells[column]), name


@pytest.mark.parametrize("column", sorted(LINES), ids=[LINES[c][0] for c in sorted(LINES)])
def test_dropper_table_matches_standard_data(column):
    name, table = LINES[column]
    droppers = _component("catenaries", name)["uniform"]["droppers"]
    (span,) = static_reference(table).spans
    ref = [p for p in span.points if not p.is_support]
    assert droppers["positions_m"] == pytest.approx([p.x_m for p in ref], abs=1e-12)
    assert droppers["presag_mm"] == pytest.approx([p.presag_mm for p in ref], abs=1e-12)
    if "contact_wire" in droppers:
        assert droppers["contact_wire"] == [p.contact_wire for p in ref]
    if "stiffness_tension_N_m" in droppers:
        assert droppers["stiffness_tension_N_m"] == pytest.approx(
            [p.dropper_stiffness_kN_m * 1000 for p in ref], abs=1e-9
        )


def _table_a5() -> dict[str, tuple[float, float]]:
    lines = _source()
    start = next(i for i, s in enumerate(lines) if s.startswith("Table A.5 \u2013"))
    rows: dict[str, tuple[float, float]] = {}
    for line in lines[start + 1 : start + 20]:
        parts = [p.strip() for p in line.split("\t")]
        for i, p in enumerate(parts):
            if p in {f"{s}_{n}" for s in "mck" for n in (1, 2, 3)} and len(parts) >= i + 3:
                rows[p] = (_num(parts[i + 1]), _num(parts[i + 2]))
    assert len(rows) == 9, rows
    return rows


@pytest.mark.parametrize("column,name", [(0, "annexA_ac"), (1, "annexA_dc")])
def test_pantograph_matches_table_a5(column, name):
    rows = _table_a5()
    stages = _component("pantographs", name)["stages"]
    assert [s["label"] for s in stages] == ["m3", "m2", "m1"]  # head first (Figure A.4)
    for stage in stages:
        n = stage["label"][1]
        assert stage["mass_kg"] == pytest.approx(rows[f"m_{n}"][column], rel=1e-12)
        assert stage["stiffness_N_m"] == pytest.approx(rows[f"k_{n}"][column], rel=1e-12)
        assert stage["damping_Ns_m"] == pytest.approx(rows[f"c_{n}"][column], rel=1e-12)


def test_shipped_solver_damping_is_that_of_a21():
    from ocl_sim.standards.reference_model import rayleigh_damping

    damping = yaml.safe_load((COMPONENTS / "solver" / "default.yaml").read_text())["damping"]
    ref = rayleigh_damping()
    assert damping["alpha_per_s"] == ref.alpha_per_s
    assert damping["beta_s"] == ref.beta_s
