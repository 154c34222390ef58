"""Transcription tests of Annex B.1 (IEC 63453 / EN 50318:2018): the B.1 line and pantograph.

Three layers, so that one wrong digit anywhere fails a test:

* structure: supports and spans add up, spacings add up to their span, dropper counts, the
  overlaps, the analysis section of B.1.1.2 (from the raw YAML and from the loaded scenario);
* the source: every number is compared with the rows of Tables B.5–B.39 as printed, kept below
  as a second, independent copy (decimal commas, thin-space thousands as in the standard);
* the physics: the open-route dropper lengths agree with a string model of the messenger to a
  constant offset (the tables measure ~12 mm less than wire axis to wire axis, docs/annexB1.md).

Judgements (docs/annexB1.md): the second rows of Tables B.5 and B.7 are realigned by span
length, and Table B.38's spacings (9 distances, 55,95 m) are taken from Table B.27.
"""

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml
from builders import COMPONENTS, SCENARIOS

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.errors import ScenarioError

SCENARIO = SCENARIOS / "annexB1.yaml"
CATENARY = COMPONENTS / "catenaries" / "annexB1_line.yaml"
INCLUDED = (
    "annexB1.yaml",
    "components/catenaries/annexB1_line.yaml",
    "components/pantographs/annexB1.yaml",
    "components/solver/default.yaml",
)
TOL = 1e-9
TLS = ("TL1", "TL2", "TL3")

#: Span lengths, Tables B.5–B.7 (the "Span length [m]" rows, both rows of each table).
SOURCE_SPAN_LENGTHS = {
    "TL1": (
        "42,25; 44,7; 45,3; 45,5; 45; 45; 45; 45; 45; 49,5; 49,5; 49,5; 49,5; 49,5; 49,5; "
        "49,5; 49,5; 49,5; 49,5; 49,5; 50; 49,8; 49,2; 49"
    ),
    "TL2": (
        "49; 49,2; 49,8; 50; 48,5; 49,5; 49,5; 54; 54; 54; 54; 54; 54; 54; 54; 54; 54; "
        "49,5; 49,5; 49,5; 49,5; 49,5; 50; 49,8; 49,2; 40"
    ),
    "TL3": (
        "49; 49,2; 49,8; 41; 38; 45; 40; 47,5; 49,5; 49,5; 49,5; 49,5; 49,5; 49,5; 54; 54; "
        "54; 54; 54; 54; 54; 54; 54; 49,5; 49,8; 49,2; 49"
    ),
}
#: Tables B.8–B.10, row by row ("-": no stagger at the anchor supports).
SOURCE_SUPPORTS = {
    "TL1": {
        "x": (
            "0,00; 42,25; 86,95; 132,25; 177,75; 222,75; 267,75; 312,75; 357,75; 402,75; "
            "452,25; 501,75; 551,25; 600,75; 650,25; 699,75; 749,25; 798,75; 848,25; "
            "897,75; 947,25; 997,25; 1 047,05; 1 096,25; 1 145,25"
        ),
        "cw": (
            "6,35; 5,63; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; "
            "5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,63; 6,35"
        ),
        "mw": (
            "6,85; 6,88; 7,08; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; "
            "6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 7,08; 6,88; 6,85"
        ),
        "cw_stagger": (
            "-; 0,65; 0,3; -0,25; 0,1; -0,2; 0,1; -0,2; 0,1; -0,2; 0,1; -0,2; 0,1; -0,2; "
            "0,1; -0,2; 0,1; -0,2; 0,1; -0,2; 0,2; -0,15; 0,1; 0,35; -"
        ),
        "mw_stagger": (
            "-; 0,65; 0,3; -0,25; 0,1; -0,2; 0,1; -0,2; 0,1; -0,2; 0,1; -0,2; 0,1; -0,2; "
            "0,1; -0,2; 0,1; -0,2; 0,1; -0,2; 0,2; -0,15; 0,1; 0,35; -"
        ),
    },
    "TL2": {
        "x": (
            "947,25; 996,25; 1 045,45; 1 095,25; 1 145,25; 1 193,75; 1 243,25; 1 292,75; "
            "1 346,75; 1 400,75; 1 454,75; 1 508,75; 1 562,75; 1 616,75; 1 670,75; "
            "1 724,75; 1 778,75; 1 832,75; 1 882,25; 1 931,75; 1 981,25; 2 030,75; "
            "2 080,25; 2 130,25; 2 180,05; 2 229,25; 2 269,25"
        ),
        "cw": (
            "6,35; 5,63; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; "
            "5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,63; "
            "6,35"
        ),
        "mw": (
            "6,85; 6,88; 6,38; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; "
            "6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,38; 6,88; "
            "6,85"
        ),
        "cw_stagger": (
            "-; -0,35; -0,1; 0,15; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; "
            "-0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,15; -0,1; -0,35; -"
        ),
        "mw_stagger": (
            "-; -0,35; -0,1; 0,15; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; "
            "-0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,15; -0,1; -0,35; -"
        ),
    },
    "TL3": {
        "x": (
            "2 080,25; 2 129,25; 2 178,45; 2 228,25; 2 269,25; 2 307,25; 2 352,25; "
            "2 392,25; 2 439,75; 2 489,25; 2 538,75; 2 588,25; 2 637,75; 2 687,25; "
            "2 736,75; 2 790,75; 2 844,75; 2 898,75; 2 952,75; 3 006,75; 3 060,75; "
            "3 114,75; 3 168,75; 3 222,75; 3 272,25; 3 322,05; 3 371,25; 3 420,25"
        ),
        "cw": (
            "6,35; 5,63; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; "
            "5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; 5,08; "
            "5,63; 6,35"
        ),
        "mw": (
            "6,85; 6,88; 7,08; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; "
            "6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,48; 6,38; "
            "6,88; 6,85"
        ),
        "cw_stagger": (
            "-; 0,35; 0,1; -0,15; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; "
            "0,2; -0,2; 0,2; -0,2; 0,15; -0,2; 0,15; -0,2; 0,15; -0,2; 0,15; -0,1; -0,35; -"
        ),
        "mw_stagger": (
            "-; 0,35; 0,1; -0,15; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; 0,2; -0,2; "
            "0,2; -0,2; 0,2; -0,2; 0,15; -0,2; 0,15; -0,2; 0,15; -0,2; 0,15; -0,1; -0,35; -"
        ),
    },
}
#: Tables B.11–B.38: (span length in the title, inter-droppers distances, dropper lengths),
#: as printed (B.38 with its 9 distances).
SOURCE_DROPPERS = {
    "B.11": (
        "44,7",
        "4,5; 6,75; 6,75; 4,35; 4,35; 6,75; 6,75; 4,5",
        "1,338; 1,466; 1,586; 1,659; 1,728; 1,828; 1,919",
    ),
    "B.12": (
        "45,3",
        "4,5; 6,75; 6,75; 4,65; 4,65; 6,75; 6,75; 4,5",
        "1,800; 1,634; 1,503; 1,434; 1,380; 1,332; 1,319",
    ),
    "B.13": (
        "45,5",
        "4,5; 6,75; 6,75; 4,75; 4,75; 6,75; 6,75; 4,5",
        "1,259; 1,182; 1,140; 1,131; 1,140; 1,182; 1,259",
    ),
    "B.14": (
        "45",
        "4,5; 6,75; 6,75; 4,5; 4,5; 6,75; 6,75; 4,5",
        "1,260; 1,186; 1,145; 1,137; 1,145; 1,186; 1,260",
    ),
    "B.15": (
        "49,5",
        "4,5; 6,75; 6,75; 6,75; 6,75; 6,75; 6,75; 4,5",
        "1,246; 1,151; 1,094; 1,075; 1,094; 1,151; 1,246",
    ),
    "B.16": (
        "50",
        "4,5; 6,75; 6,75; 4,7; 4,6; 4,7; 6,75; 6,75; 4,5",
        "1,244; 1,145; 1,085; 1,067; 1,067; 1,085; 1,145; 1,244",
    ),
    "B.17": (
        "49,8",
        "4,5; 6,75; 6,75; 4,6; 4,6; 4,6; 6,75; 6,75; 4,5",
        "1,299; 1,283; 1,305; 1,342; 1,397; 1,471; 1,611; 1,790",
    ),
    "B.18": (
        "49,2",
        "4,5; 6,75; 6,75; 6,6; 6,6; 6,75; 6,75; 4,5",
        "1,893; 1,725; 1,549; 1,368; 1,247; 1,188; 1,193",
    ),
    "B.19": (
        "49,2",
        "4,5; 6,75; 6,75; 6,6; 6,6; 6,75; 6,75; 4,5",
        "1,129; 1,028; 0,991; 1,018; 1,105; 1,185; 1,257",
    ),
    "B.20": (
        "49,8",
        "4,5; 6,75; 6,75; 4,6; 4,6; 4,6; 6,75; 6,75; 4,5",
        "1,154; 1,070; 1,024; 1,015; 1,024; 1,052; 1,124; 1,236",
    ),
    "B.21": (
        "50",
        "4,5; 6,75; 6,75; 4,7; 4,6; 4,7; 6,75; 6,75; 4,5",
        "1,244; 1,145; 1,085; 1,067; 1,067; 1,085; 1,145; 1,244",
    ),
    "B.22": (
        "48,5",
        "4,5; 6,75; 6,75; 6,25; 6,25; 6,75; 6,75; 4,5",
        "1,249; 1,159; 1,105; 1,089; 1,105; 1,159; 1,249",
    ),
    "B.23": (
        "49,5",
        "4,5; 6,75; 6,75; 6,75; 6,75; 6,75; 6,75; 4,5",
        "1,246; 1,151; 1,094; 1,075; 1,094; 1,151; 1,246",
    ),
    "B.24": (
        "54",
        "4,5; 6,75; 6,75; 6,75; 4,5; 6,75; 6,75; 6,75; 4,5",
        "1,231; 1,114; 1,038; 1,004; 1,004; 1,038; 1,114; 1,231",
    ),
    "B.25": (
        "50",
        "4,5; 6,75; 6,75; 4,7; 4,6; 4,7; 6,75; 6,75; 4,5",
        "1,244; 1,145; 1,085; 1,067; 1,067; 1,085; 1,145; 1,244",
    ),
    "B.26": (
        "49,8",
        "4,5; 6,75; 6,75; 4,6; 4,6; 4,6; 6,75; 6,75; 4,5",
        "1,236; 1,124; 1,052; 1,024; 1,015; 1,024; 1,070; 1,154",
    ),
    "B.27": (
        "49,2",
        "4,5; 6,75; 6,75; 6,6; 6,6; 6,75; 6,75; 4,5",
        "1,257; 1,185; 1,105; 1,018; 0,991; 1,028; 1,129",
    ),
    "B.28": (
        "49,2",
        "4,5; 6,75; 6,75; 6,6; 6,6; 6,75; 6,75; 4,5",
        "1,193; 1,188; 1,247; 1,368; 1,549; 1,725; 1,893",
    ),
    "B.29": (
        "49,8",
        "4,5; 6,75; 6,75; 4,6; 4,6; 4,6; 6,75; 6,75; 4,5",
        "1,790; 1,611; 1,471; 1,397; 1,342; 1,305; 1,283; 1,299",
    ),
    "B.30": (
        "41",
        "4,5; 6,75; 6,75; 5; 6,75; 6,75; 4,5",
        "1,273; 1,218; 1,192; 1,192; 1,218; 1,273",
    ),
    "B.31": (
        "38",
        "4,5; 6,75; 5,2; 5,1; 5,2; 6,75; 4,5",
        "1,282; 1,241; 1,226; 1,226; 1,241; 1,282",
    ),
    "B.32": (
        "45",
        "4,5; 6,75; 6,75; 4,5; 4,5; 6,75; 6,75; 4,5",
        "1,260; 1,186; 1,145; 1,137; 1,145; 1,186; 1,260",
    ),
    "B.33": (
        "40",
        "4,5; 6,75; 6,75; 4; 6,75; 6,75; 4,5",
        "1,276; 1,226; 1,203; 1,203; 1,226; 1,276",
    ),
    "B.34": (
        "47,5",
        "4,5; 6,75; 6,75; 5,75; 5,75; 6,75; 6,75; 4,5",
        "1,252; 1,166; 1,117; 1,103; 1,117; 1,166; 1,252",
    ),
    "B.35": (
        "49,5",
        "4,5; 6,75; 6,75; 6,75; 6,75; 6,75; 6,75; 4,5",
        "1,246; 1,151; 1,094; 1,075; 1,094; 1,151; 1,246",
    ),
    "B.36": (
        "54",
        "4,5; 6,75; 6,75; 6,75; 4,5; 6,75; 6,75; 6,75; 4,5",
        "1,231; 1,114; 1,038; 1,004; 1,004; 1,038; 1,114; 1,231",
    ),
    "B.37": (
        "49,8",
        "4,5; 6,75; 6,75; 4,6; 4,6; 4,6; 6,75; 6,75; 4,5",
        "1,236; 1,124; 1,052; 1,024; 1,015; 1,024; 1,070; 1,154",
    ),
    "B.38": (
        "49,2",
        "4,5; 6,75; 6,75; 6,6; 6,6; 6,75; 6,75; 6,75; 4,5",
        "1,257; 1,185; 1,105; 1,018; 0,991; 1,028; 1,129",
    ),
}
#: Dropper-table rows of Tables B.5–B.7 as printed (the second rows of B.5 and B.7 are short).
SOURCE_TABLE_ROWS = {
    "TL1": (
        "-; B.11; B.12; B.13; B.14; B.14; B.14; B.14; B.14; B.15; B.15; B.15; B.15",
        "B.15; B.16; B.17; B.18; -",
    ),
    "TL2": (
        "-; B.19; B.20; B.21; B.22; B.23; B.23; B.24; B.24; B.24; B.24; B.24; B.24",
        "B.24; B.24; B.24; B.24; B.23; B.23; B.23; B.23; B.23; B.25; B.26; B.27; -",
    ),
    "TL3": (
        "-; B.28; B.29; B.30; B.31; B.32; B.33; B.34; B.35; B.35; B.35; B.35; B.35; B.35",
        "B.36; B.35; B.37; B.38; -",
    ),
}
#: The dropper table of every span after the judgement ("-": no droppers).
EXPECTED_TABLES = {
    "TL1": ["-", "B.11", "B.12", "B.13"]
    + ["B.14"] * 5
    + ["B.15"] * 11
    + ["B.16", "B.17", "B.18", "-"],
    "TL2": ["-", "B.19", "B.20", "B.21", "B.22"]
    + ["B.23"] * 2
    + ["B.24"] * 10
    + ["B.23"] * 5
    + ["B.25", "B.26", "B.27", "-"],
    "TL3": ["-", "B.28", "B.29", "B.30", "B.31", "B.32", "B.33", "B.34"]
    + ["B.35"] * 6
    + ["B.36"] * 9
    + ["B.35", "B.37", "B.38", "-"],
}
#: Droppers per table as tabulated ("No. of the dropper" headers).
DROPPER_COUNTS = {
    **dict.fromkeys(["B.11", "B.12", "B.13", "B.14", "B.15", "B.18", "B.19", "B.22"], 7),
    **dict.fromkeys(["B.23", "B.27", "B.28", "B.32", "B.34", "B.35", "B.38"], 7),
    **dict.fromkeys(["B.16", "B.17", "B.20", "B.21", "B.24", "B.25", "B.26"], 8),
    **dict.fromkeys(["B.29", "B.36", "B.37"], 8),
    **dict.fromkeys(["B.30", "B.31", "B.33"], 6),
}
#: Tables whose dropper lengths are symmetric about mid-span.
SYMMETRIC = [
    "B.13", "B.14", "B.15", "B.16", "B.21", "B.22", "B.23", "B.24", "B.25",
    "B.30", "B.31", "B.32", "B.33", "B.34", "B.35", "B.36",
]  # fmt: skip
#: (a, b): b's dropper lengths are a's reversed (same spans, seen from the other end).
MIRRORS = [
    ("B.19", "B.27"), ("B.20", "B.26"), ("B.28", "B.18"), ("B.29", "B.17"),
    ("B.20", "B.37"), ("B.19", "B.38"),
]  # fmt: skip
#: Tables that repeat another table exactly (spacings and lengths).
SAME = [
    ("B.14", "B.32"), ("B.15", "B.23"), ("B.15", "B.35"), ("B.16", "B.21"), ("B.16", "B.25"),
    ("B.24", "B.36"), ("B.26", "B.37"), ("B.27", "B.38"),
]  # fmt: skip
#: Spans whose contact wire is lifted towards an anchor (not the open-route pre-sag of B.3).
LIFTED = {"B.11", "B.18", "B.19", "B.27", "B.28", "B.38"}


def _nums(row: str) -> list[float | None]:
    out = []
    for cell in row.split(";"):
        cell = cell.strip().replace(" ", "").replace(",", ".")
        out.append(None if cell == "-" else float(cell))
    return out


def _cells(row: str) -> list[str]:
    return [c.strip() for c in row.split(";")]


@pytest.fixture(scope="module")
def raw() -> dict:
    """The catenary component as plain YAML, without the loader's checks."""
    return yaml.safe_load(CATENARY.read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(SCENARIO).scenario


def _tl(raw: dict, name: str) -> dict:
    (tl,) = [t for t in raw["tension_lengths"] if t["name"] == name]
    return tl


# --- structure -----------------------------------------------------------------------------


def test_scenario_loads_with_three_tension_lengths(scenario):
    assert [tl.name for tl in scenario.catenary.tension_lengths] == list(TLS)
    assert scenario.catenary.form_finding == "dropper_lengths"
    assert scenario.catenary.messenger_support.kind == "fixed"
    assert sorted(scenario.catenary.dropper_tables, key=lambda k: int(k[2:])) == [
        f"B.{n}" for n in range(11, 39)
    ]


@pytest.mark.parametrize(("name", "n_supports"), [("TL1", 25), ("TL2", 27), ("TL3", 28)])
def test_supports_and_spans_per_tension_length(raw, name, n_supports):
    tl = _tl(raw, name)
    assert len(tl["supports"]) == n_supports
    assert len(tl["spans"]) == n_supports - 1
    assert [s["label"] for s in tl["supports"]] == [
        f"{name}-S{i}" for i in range(1, n_supports + 1)
    ]


@pytest.mark.parametrize("name", TLS)
def test_support_chainage_differences_are_the_span_lengths(raw, name):
    tl = _tl(raw, name)
    xs = [s["x_m"] for s in tl["supports"]]
    for i, span in enumerate(tl["spans"]):
        assert xs[i + 1] - xs[i] == pytest.approx(span["length_m"], abs=TOL), f"{name} span {i + 1}"


@pytest.mark.parametrize("name", TLS)
def test_spacings_add_up_to_the_span_length(raw, name):
    tables = raw["dropper_tables"]
    for i, span in enumerate(_tl(raw, name)["spans"]):
        if "droppers" in span:
            total = sum(tables[span["droppers"]]["spacings_m"])
            assert total == pytest.approx(span["length_m"], abs=TOL), f"{name} span {i + 1}"


def test_every_table_fits_the_span_length_in_its_title(raw):
    for name, table in raw["dropper_tables"].items():
        title = _nums(SOURCE_DROPPERS[name][0])[0]
        assert sum(table["spacings_m"]) == pytest.approx(title, abs=TOL), name


def test_dropper_counts(raw):
    tables = raw["dropper_tables"]
    assert set(tables) == set(DROPPER_COUNTS)
    for name, n in DROPPER_COUNTS.items():
        assert len(tables[name]["lengths_m"]) == n, name
        assert len(tables[name]["spacings_m"]) == n + 1, name


@pytest.mark.parametrize("name", TLS)
def test_dropper_table_of_every_span(raw, name):
    spans = _tl(raw, name)["spans"]
    assert [s.get("droppers", "-") for s in spans] == EXPECTED_TABLES[name]
    # first and last span of each tension length have no droppers (B.1.1.7), all others have
    assert "droppers" not in spans[0] and "droppers" not in spans[-1]
    assert all("droppers" in s for s in spans[1:-1])


@pytest.mark.parametrize("name", TLS)
def test_realigned_rows_collapse_to_the_printed_rows(name):
    """Each printed row lists the tables of its spans; the short rows drop repeats only."""
    row1, row2 = (_cells(r) for r in SOURCE_TABLE_ROWS[name])
    expected = EXPECTED_TABLES[name]
    assert expected[: len(row1)] == row1
    rest = expected[len(row1) :]
    if len(row2) == len(rest):  # Table B.6: both rows complete
        assert rest == row2
    else:  # Tables B.5, B.7: merged cells
        collapsed = [t for i, t in enumerate(rest) if i == 0 or t != rest[i - 1]]
        assert collapsed == row2


def test_chainage_of_the_first_and_last_support(scenario):
    tls = scenario.catenary.tension_lengths
    assert tls[0].supports[0].x_m == 0.0
    assert tls[-1].supports[-1].x_m == pytest.approx(3420.25, abs=TOL)


def test_analysis_section_is_1113_5_m(scenario):
    section = scenario.analysis.section
    assert section.kind == "supports"
    tls = {tl.name: tl for tl in scenario.catenary.tension_lengths}
    start = tls[section.start.tension_length].supports[section.start.support - 1]
    end = tls[section.end.tension_length].supports[section.end.support - 1]
    assert (section.start.tension_length, section.start.support) == ("TL2", 6)
    assert (section.end.tension_length, section.end.support) == ("TL3", 6)
    assert (start.x_m, end.x_m) == (pytest.approx(1193.75), pytest.approx(2307.25))
    assert end.x_m - start.x_m == pytest.approx(1113.5, abs=TOL)


@pytest.mark.parametrize(("first", "second"), [("TL1", "TL2"), ("TL2", "TL3")])
def test_four_span_overlaps(raw, first, second):
    """The outgoing tension length's last 5 supports span the incoming one's first 5."""
    out_sup, in_sup = _tl(raw, first)["supports"], _tl(raw, second)["supports"]
    assert out_sup[-5]["x_m"] == pytest.approx(in_sup[0]["x_m"], abs=TOL)
    assert out_sup[-1]["x_m"] == pytest.approx(in_sup[4]["x_m"], abs=TOL)
    # the inner supports are tabulated at different chainages (documented, not aligned)
    gaps = [round(a["x_m"] - b["x_m"], 6) for a, b in zip(out_sup[-4:-1], in_sup[1:4], strict=True)]
    assert gaps == [1.0, 1.6, 1.0]


def test_heights_in_range(raw):
    for tl in raw["tension_lengths"]:
        for s in tl["supports"]:
            assert 5.08 <= s["cw_height_m"] <= 6.35, s["label"]
            assert 6.38 <= s["mw_height_m"] <= 7.08, s["label"]
            assert s["mw_height_m"] - s["cw_height_m"] >= 0.5, s["label"]
        # anchors: raised, no stagger; next support: lifted contact wire
        for s in (tl["supports"][0], tl["supports"][-1]):
            assert (s["cw_height_m"], s["mw_height_m"]) == (6.35, 6.85)
            assert "cw_stagger_m" not in s and "mw_stagger_m" not in s
        for s in (tl["supports"][1], tl["supports"][-2]):
            assert (s["cw_height_m"], s["mw_height_m"]) == (5.63, 6.88)
        for s in tl["supports"][1:-1]:
            assert s["cw_stagger_m"] == s["mw_stagger_m"], s["label"]


@pytest.mark.parametrize("name", SYMMETRIC)
def test_symmetric_tables(raw, name):
    table = raw["dropper_tables"][name]
    assert table["lengths_m"] == table["lengths_m"][::-1]


def test_all_spacings_symmetric(raw):
    for name, table in raw["dropper_tables"].items():
        assert table["spacings_m"] == table["spacings_m"][::-1], name


@pytest.mark.parametrize(("a", "b"), MIRRORS)
def test_mirror_pairs(raw, a, b):
    ta, tb = raw["dropper_tables"][a], raw["dropper_tables"][b]
    assert tb["lengths_m"] == ta["lengths_m"][::-1]
    assert tb["spacings_m"] == ta["spacings_m"][::-1]
    assert ta["lengths_m"] != ta["lengths_m"][::-1]


@pytest.mark.parametrize(("a", "b"), SAME)
def test_repeated_tables(raw, a, b):
    ta, tb = raw["dropper_tables"][a], raw["dropper_tables"][b]
    assert (ta["spacings_m"], ta["lengths_m"]) == (tb["spacings_m"], tb["lengths_m"])


def test_table_b38_reconstruction(raw):
    printed = _nums(SOURCE_DROPPERS["B.38"][1])
    assert len(printed) == 9 and sum(printed) == pytest.approx(55.95)
    b38, b27 = raw["dropper_tables"]["B.38"], raw["dropper_tables"]["B.27"]
    assert b38["spacings_m"] == b27["spacings_m"] == [4.5, 6.75, 6.75, 6.6, 6.6, 6.75, 6.75, 4.5]
    # the reconstruction drops one of the three 6,75 after the 6,6s (which one: no matter)
    assert printed[5:8] == [6.75, 6.75, 6.75]
    assert printed[:5] + printed[6:] == b38["spacings_m"]
    assert "reconstructed" in b38["source"]


# --- the source, number by number ----------------------------------------------------------


@pytest.mark.parametrize("name", TLS)
def test_span_lengths_match_the_source(raw, name):
    assert [s["length_m"] for s in _tl(raw, name)["spans"]] == _nums(SOURCE_SPAN_LENGTHS[name])


@pytest.mark.parametrize("name", TLS)
def test_supports_match_the_source(raw, name):
    supports = _tl(raw, name)["supports"]
    keys = {"x": "x_m", "cw": "cw_height_m", "mw": "mw_height_m"}
    keys |= {"cw_stagger": "cw_stagger_m", "mw_stagger": "mw_stagger_m"}
    for row, key in keys.items():
        assert [s.get(key) for s in supports] == _nums(SOURCE_SUPPORTS[name][row]), (name, row)


@pytest.mark.parametrize("name", sorted(SOURCE_DROPPERS, key=lambda k: int(k[2:])))
def test_dropper_table_matches_the_source(raw, name):
    table = raw["dropper_tables"][name]
    _, spacings, lengths = SOURCE_DROPPERS[name]
    assert table["lengths_m"] == _nums(lengths)
    if name != "B.38":  # reconstructed, see test_table_b38_reconstruction
        assert table["spacings_m"] == _nums(spacings)
    assert table["source"].startswith(f"Table {name} ")


def test_wires_and_components(raw):
    w = raw["wires"]
    assert w["contact"] == {
        "tension_N": 20000,
        "mass_per_length_kg_m": 1.334,
        "youngs_modulus_kN_mm2": 120,
        "cross_section_mm2": 150,
    }
    assert w["messenger"] == {
        "tension_N": 14000,
        "mass_per_length_kg_m": 0.605,
        "youngs_modulus_kN_mm2": 84.70,
        "cross_section_mm2": 65.50,
    }
    d = raw["dropper"]
    assert (d["mass_per_length_kg_m"], d["youngs_modulus_kN_mm2"], d["cross_section_mm2"]) == (
        0.11,
        84.70,
        12.00,
    )
    assert (d["clamp_contact_kg"], d["clamp_messenger_kg"]) == (0.165, 0.195)
    assert d["stiffness_compression_N_m"] == 0  # slack in compression
    assert "stiffness_tension_N_m" not in d  # E·A/L per dropper, from the compiler
    assert raw["steady_arm"] == {
        "length_m": 1.220,
        "mass_per_length_kg_m": 1.067,
        "clamp_mass_kg": 0.200,
        "count": 1,
        "inclination_deg": 10,
    }


def test_pantograph_table_b39(scenario):
    (panto,) = scenario.pantographs.values()
    stages = [(s.label, s.mass_kg, s.stiffness_N_m, s.damping_Ns_m) for s in panto.stages]
    assert stages == [  # head first: m3 (Figure A.4), then m2, then m1 to the roof
        ("m3", 8.50, 6045.0, 20.0),
        ("m2", 4.63, 5400.0, 5.0),
        ("m1", 4.80, 1.0, 32.0),
    ]


def test_operation_analysis_validation(scenario):
    op = scenario.operation
    assert op.speed_kmh == 300
    (p,) = op.train
    assert (p.distance_m, p.force.kind, p.force.mean_contact_force_N) == (0.0, "mean", 182)
    f = scenario.analysis.filter
    assert (f.kind, f.order, f.cutoff_Hz, f.zero_phase) == ("butterworth", 6, 20, True)
    bands = [(b.low_Hz, b.high_Hz) for b in scenario.analysis.bands]
    assert bands == [(0, 5), (5, 20), (0, 20)]
    assert (scenario.validation.dynamic.kind, scenario.validation.dynamic.table) == (
        "line_test",
        "B.40",
    )
    assert scenario.validation.static is None


# --- the physics ---------------------------------------------------------------------------


def _string_model_lengths(raw: dict, table: dict, left: dict, right: dict) -> np.ndarray:
    """Wire-axis distances at the droppers: contact wire on the B.3 pre-sag, messenger a string.

    The contact wire runs straight between the support heights less a parabolic pre-sag of
    1/1 000 of the span between the first dropper and mid-span (Table B.3); its dropper forces
    follow from its tension; the messenger carries them, its weight and the clamps.
    """
    g = 9.81
    w = raw["wires"]
    t_cw, t_mw = w["contact"]["tension_N"], w["messenger"]["tension_N"]
    q_cw, q_mw = (
        w["contact"]["mass_per_length_kg_m"] * g,
        w["messenger"]["mass_per_length_kg_m"] * g,
    )
    d = raw["dropper"]
    sp = np.array(table["spacings_m"])
    span = sp.sum()
    x = np.concatenate([[0.0], np.cumsum(sp)])
    xd = x[1:-1]
    a, b = xd[0], xd[-1]
    presag = span / 1000 * (xd - a) * (b - xd) / ((b - a) / 2) ** 2
    cw0, cw1 = left["cw_height_m"], right["cw_height_m"]
    z = np.concatenate([[cw0], cw0 + (cw1 - cw0) * xd / span - presag, [cw1]])
    slopes = np.diff(z) / sp
    force = q_cw * (sp[:-1] + sp[1:]) / 2 - t_cw * np.diff(slopes)
    lengths = np.array(table["lengths_m"])
    point = force + g * (d["clamp_contact_kg"] + d["clamp_messenger_kg"])
    point += g * d["mass_per_length_kg_m"] * lengths
    reaction = (np.sum(point * (span - xd)) + q_mw * span**2 / 2) / span
    moment = np.array(
        [
            reaction * xi - q_mw * xi**2 / 2 - np.sum(point[xd < xi] * (xi - xd[xd < xi]))
            for xi in xd
        ]
    )
    mw0, mw1 = left["mw_height_m"], right["mw_height_m"]
    messenger = mw0 + (mw1 - mw0) * xd / span - moment / t_mw
    return messenger - z[1:-1]


def test_open_route_dropper_lengths_agree_with_the_geometry(raw):
    """Tabulated lengths = wire-axis distance less a constant ~12 mm (within ±3 mm).

    A digit wrong in a dropper length, a spacing or a support height of the span breaks this.
    """
    checked = set()
    for tl in raw["tension_lengths"]:
        for i, span in enumerate(tl["spans"]):
            name = span.get("droppers")
            if name is None or name in LIFTED:
                continue
            table = raw["dropper_tables"][name]
            model = _string_model_lengths(raw, table, tl["supports"][i], tl["supports"][i + 1])
            offset_mm = (np.array(table["lengths_m"]) - model) * 1000
            where = f"{tl['name']} span {i + 1} ({name})"
            assert np.all((offset_mm > -15) & (offset_mm < -9)), (where, offset_mm.round(1))
            assert np.ptp(offset_mm) < 4, (where, offset_mm.round(1))
            checked.add(name)
    assert checked == set(DROPPER_COUNTS) - LIFTED


# --- the loader catches a wrong digit ------------------------------------------------------


def _copy_scenario(tmp_path: Path) -> Path:
    for rel in INCLUDED:
        target = tmp_path / "scenarios" / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(SCENARIOS / rel, target)
    return tmp_path / "scenarios"


def test_unmodified_copy_loads(tmp_path):
    folder = _copy_scenario(tmp_path)
    assert load_scenario(folder / "annexB1.yaml").scenario.name == "annexB1"


@pytest.mark.parametrize(
    ("old", "new", "expect"),
    [
        # one digit of one spacing (Table B.22: 6,25 -> 6,26)
        (
            "    spacings_m: [4.5, 6.75, 6.75, 6.25, 6.25, 6.75, 6.75, 4.5]",
            "    spacings_m: [4.5, 6.75, 6.75, 6.25, 6.26, 6.75, 6.75, 4.5]",
            "dropper table B.22: spacings add up to 48.510 m",
        ),
        # one digit of one support chainage (TL2 support 6: 1 193,75 -> 1 193,76)
        ("x_m: 1193.75,", "x_m: 1193.76,", "span length 48.5 m"),
        # one digit of one span length (TL3 span 5: 38 -> 39)
        ("{length_m: 38, droppers: B.31}", "{length_m: 39, droppers: B.31}", "span length 39 m"),
    ],
)
def test_one_wrong_digit_is_rejected(tmp_path, old, new, expect):
    folder = _copy_scenario(tmp_path)
    path = folder / "components" / "catenaries" / "annexB1_line.yaml"
    text = path.read_text(encoding="utf-8")
    assert text.count(old) == 1, old
    path.write_text(text.replace(old, new), encoding="utf-8")
    with pytest.raises(ScenarioError) as info:
        load_scenario(folder / "annexB1.yaml")
    assert any(expect in m and "annexB1_line.yaml:" in m for m in info.value.messages), (
        info.value.messages
    )
