"""Reconstruction tests of Annex B.2 (IEC 63453 / EN 50318:2018): the stitched AC line.

Table B.43 is garbled in the source text and the Catenary 1 rows of Table B.44 are missing, so
the line in ``scenarios/components/catenaries/annexB2_line.yaml`` is a reconstruction
(docs/annexB2.md). These tests check it against every redundancy of the source, so that one
wrong digit anywhere fails a test:

* the printed values, kept below as a second, independent copy (decimal commas as printed):
  mast chainages and span lengths (B.43/B.44 both give them), support heights (B.44), the
  stitch-wire positions of B.43, Table B.46 (S14, S15);
* the arithmetic of the table: left mast + span length = next left mast, 1 230,74 m and 32
  spans from M1 to M35 (B.2.2.1), equally spaced droppers, mirror-image span pairs;
* the physics of the arrangement: stitch droppers 4,00 m (7 m stitch) or 5,00 m (9 m stitch)
  from their support, contact-wire heights monotonic between the support heights, two 5-span
  overlaps, and a mutated copy that ``load_scenario`` must reject.
"""

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml
from builders import COMPONENTS, SCENARIOS

import ocl_sim
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.errors import ScenarioError

SCENARIO = SCENARIOS / "annexB2.yaml"
CATENARY = COMPONENTS / "catenaries" / "annexB2_line.yaml"
STANDARD = Path(ocl_sim.__file__).resolve().parent / "standards" / "en50318_2018.yaml"
INCLUDED = (
    "annexB2.yaml",
    "components/catenaries/annexB2_line.yaml",
    "components/pantographs/annexB2.yaml",
    "components/solver/default.yaml",
)
TLS = ("Catenary 1", "Catenary 2", "Catenary 3")
EXACT = 1e-6
SECTION_M = 1230.74


def _numbers(text: str) -> list[float]:
    """ "1 033,57; 47,28" -> [1033.57, 47.28] (decimal commas, thin-space thousands)."""
    return [float(v.replace(" ", "").replace(",", ".")) for v in text.split(";")]


#: Mast chainages: B.43 "Left mast Position" (M1–M6, Catenary 1) and B.44 second rows (M7–M35).
SOURCE_MASTS = dict(
    zip(
        [f"M{i}" for i in range(1, 36)],
        _numbers(
            "0,0; 48,78; 95,76; 141,79; 189,75; 238,07; "
            "0,0; 47,28; 94,26; 140,29; 188,25; 238,07; 293,06; 356,04; 419,02; 482,0; 544,98; "
            "607,96; 669,94; 732,92; 795,9; 858,88; 921,86; 980,84; 1 033,57; 1 082,55; "
            "1 130,53; 1 179,51; 1 230,74; "
            "980,84; 1 032,07; 1 081,05; 1 129,03; 1 178,01; 1 230,74"
        ),
        strict=True,
    )
)
#: Span lengths S1–S32: B.43 first column (S1–S5) and B.44 "Span length" (S6–S32).
SOURCE_SPANS = dict(
    zip(
        [f"S{i}" for i in range(1, 33)],
        _numbers(
            "48,78; 46,98; 46,03; 47,96; 48,32; "
            "47,28; 46,98; 46,03; 47,96; 49,82; 54,99; 62,98; 62,98; 62,98; 62,98; 62,98; "
            "61,98; 62,98; 62,98; 62,98; 62,98; 58,98; 52,73; 48,98; 47,98; 48,98; 51,23; "
            "51,23; 48,98; 47,98; 48,98; 52,73"
        ),
        strict=True,
    )
)
#: Masts of each tension length, in order ("Catenary 1/2/3" of B.43 and B.44).
MASTS = {
    "Catenary 1": [f"M{i}" for i in range(1, 7)],
    "Catenary 2": [f"M{i}" for i in range(7, 30)],
    "Catenary 3": [f"M{i}" for i in range(30, 36)],
}
SPANS = {
    "Catenary 1": [f"S{i}" for i in range(1, 6)],
    "Catenary 2": [f"S{i}" for i in range(6, 28)],
    "Catenary 3": [f"S{i}" for i in range(28, 33)],
}
#: Table B.44, M7–M35: CW height; MW height; CW stagger (MW stagger equal).
SOURCE_B44 = {
    "cw": _numbers(
        "6,2; 5,8; 5,45; 5,3; 5,3; 5,3; 5,3; 5,3; 5,3; 5,3; 5,3; 5,3; 5,3; 5,3; 5,3; 5,3; "
        "5,3; 5,3; 5,3; 5,3; 5,45; 5,8; 6,2; 6,2; 5,8; 5,45; 5,3; 5,3; 5,3"
    ),
    "mw": _numbers(
        "6,2; 7,6; 7,6; 6,85; 6,85; 7,141; 7,156; 7,222; 7,159; 7,103; 7,121; 7,184; 7,15; "
        "7,234; 7,11; 7,194; 7,17; 7,194; 6,85; 6,85; 7,6; 7,6; 6,2; 6,2; 7,6; 7,6; 7,1; "
        "7,1; 6,85"
    ),
    "stagger": _numbers(
        "3,7; 0,75; 0,15; 0,3; -0,3; 0,3; -0,3; 0,25; -0,3; 0,25; -0,3; 0,25; -0,3; 0,25; "
        "-0,3; 0,25; -0,3; 0,25; -0,3; 0,3; -0,1; 0,5; 3,7; 3,7; -0,5; 0,1; -0,3; 0,3; -0,3"
    ),
    # "L_sa [m]" ("-" at the tensioning devices: None)
    "lsa": [None]
    + _numbers(
        "1,35; 1,35; 1,15; 1,15; 1,15; 1,15; 1,25; 1,15; 1,25; 1,15; 1,25; 1,15; 1,25; "
        "1,15; 1,25; 1,15; 1,25; 1,15; 1,15; 1,35; 1,35"
    )
    + [None, None]
    + _numbers("1,35; 1,35; 1,15; 1,15; 1,25"),
    # "Tension force SW [N]": 3 500 or "-"
    "stitch": "- - - 3500 3500 3500 3500 3500 3500 3500 3500 3500 3500 3500 3500 3500 3500 "
    "3500 3500 3500 - - - - - - 3500 3500 3500".split(),
}
B44_MASTS = [f"M{i}" for i in range(7, 36)]
#: Tube steady arms: mast type MT3 (Figure B.11) in B.44; M5 is reconstructed (docs/annexB2.md).
TUBE_MASTS = {"M5", "M8", "M28", "M31"}
#: B.43 "Right stitch wire Position" as printed (S8 printed "49,030", read 39,03).
SOURCE_RIGHT_STITCH = {
    "S1": 41.78, "S2": 39.98, "S8": 39.03, "S9": 40.96, "S10": 42.82, "S11": 45.99,
    "S12": 53.98, "S13": 53.98, "S14": 53.98, "S16": 53.98, "S17": 52.98, "S18": 53.98,
    "S19": 53.98, "S20": 53.98, "S21": 53.98, "S22": 49.98, "S23": 45.73, "S24": 41.98,
}  # fmt: skip
#: B.43 "Left stitch wire Position" as printed ("-": no stitch wire at the left mast).
SOURCE_LEFT_STITCH = {
    "S1": 7.0, "S2": 7.0, "S3": 7.0, "S4": None, "S5": None, "S6": None, "S7": None,
    "S17": 9.0, "S18": 9.0, "S19": 9.0, "S20": 9.0, "S21": 9.0, "S22": 9.0, "S23": 9.0,
    "S24": 7.0, "S25": 7.0,
}  # fmt: skip
#: Droppers per span (all / hanging from a stitch wire), from B.43 and Figures B.2–B.8.
DROPPERS = {
    "S1": (6, 2), "S2": (5, 2), "S3": (5, 1), "S4": (5, 0), "S5": (3, 0), "S6": (3, 0),
    "S7": (5, 0), "S8": (5, 1), "S9": (5, 2), "S10": (6, 2), "S11": (6, 2),
    **{f"S{i}": (7, 2) for i in range(12, 22)},
    "S22": (6, 2), "S23": (6, 2), "S24": (6, 2), "S25": (6, 1), "S26": (5, 0), "S27": (4, 0),
    "S28": (4, 0), "S29": (5, 0), "S30": (6, 1), "S31": (6, 2), "S32": (6, 2),
}  # fmt: skip
#: Table B.46 as printed (fallback if ocl_sim/standards/en50318_2018.yaml lacks it).
SOURCE_B46 = {
    "x": _numbers("5,00; 13,83; 22,66; 31,49; 40,32; 49,15; 57,98"),
    "S14": _numbers("1,418; 1,419; 1,292; 1,244; 1,277; 1,389; 1,377"),
    "S15": _numbers("1,373; 1,380; 1,262; 1,225; 1,266; 1,388; 1,381"),
    "supports": {"S14": ("M15", "M16"), "S15": ("M16", "M17")},
}
#: Tables whose values are (partly) not printed in place: their source says "reconstructed".
RECONSTRUCTED = {"S2", "S3", "S7", "S9", "S10", "S11", "S30", "S31", "S32"}
#: Mirror-image span pairs of the two overlaps (same length, reversed arrangement).
MIRRORS = [("S3", "S8"), ("S25", "S30"), ("S26", "S29"), ("S27", "S28"), ("S23", "S32")]


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(SCENARIO).scenario


@pytest.fixture(scope="module")
def line(scenario):
    """Per tension length: {label: support}, [(span label, span, left, right)]."""
    out = {}
    for tl in scenario.catenary.tension_lengths:
        sup = {s.label: s for s in tl.supports}
        spans = [
            (sp.label, sp, tl.supports[i], tl.supports[i + 1]) for i, sp in enumerate(tl.spans)
        ]
        out[tl.name] = (sup, spans)
    return out


@pytest.fixture(scope="module")
def spans_by_label(line):
    return {lab: (tl, sp, a, b) for tl, (_, spans) in line.items() for lab, sp, a, b in spans}


@pytest.fixture(scope="module")
def masts(line):
    return {lab: s for sup, _ in line.values() for lab, s in sup.items() if lab.startswith("M")}


def _table(scenario, span):
    return scenario.catenary.dropper_tables[span.droppers]


# ----------------------------------------------------------------------------- structure


def test_loads_with_three_tension_lengths(scenario):
    assert scenario.name == "annexB2"
    assert tuple(tl.name for tl in scenario.catenary.tension_lengths) == TLS
    assert scenario.catenary.form_finding == "design_heights"
    assert scenario.catenary.messenger_support.kind == "fixed"


def test_masts_and_spans_in_order(line):
    for tl in TLS:
        sup, spans = line[tl]
        assert [lab for lab in sup if lab.startswith("M")] == MASTS[tl]
        assert [lab for lab, *_ in spans if lab.startswith("S")] == SPANS[tl]
        for lab, _, left, right in spans:
            if lab.startswith("S"):
                # span k of the catenary lies between its masts k and k + 1
                k = SPANS[tl].index(lab)
                assert (left.label, right.label) == (MASTS[tl][k], MASTS[tl][k + 1]), lab


def test_mast_chainages_as_printed(masts):
    assert sorted(masts, key=lambda m: int(m[1:])) == list(SOURCE_MASTS)
    for lab, x in SOURCE_MASTS.items():
        assert masts[lab].x_m == pytest.approx(x, abs=EXACT), lab


def test_span_lengths_as_printed_and_cumulative(line):
    for tl in TLS:
        sup, spans = line[tl]
        for lab, sp, left, right in spans:
            assert right.x_m - left.x_m == pytest.approx(sp.length_m, abs=EXACT), lab
            if lab.startswith("S"):
                assert sp.length_m == pytest.approx(SOURCE_SPANS[lab], abs=EXACT), lab
        # left mast position + span length = next left mast position, from the first mast on
        x = SOURCE_MASTS[MASTS[tl][0]]
        for lab, m in zip(SPANS[tl], MASTS[tl][1:], strict=True):
            x += SOURCE_SPANS[lab]
            assert x == pytest.approx(SOURCE_MASTS[m], abs=EXACT), (tl, m)


def test_analysis_section_is_m1_to_m35(scenario, masts):
    sec = scenario.analysis.section
    assert sec.kind == "chainage"
    assert (sec.start_m, sec.end_m) == (masts["M1"].x_m, masts["M35"].x_m)
    assert sec.end_m - sec.start_m == pytest.approx(SECTION_M, abs=EXACT)
    assert sum(SOURCE_SPANS[f"S{i}"] for i in range(6, 28)) == pytest.approx(SECTION_M)


def test_section_holds_32_spans_and_35_masts(scenario, line):
    sec = scenario.analysis.section
    inside = [
        lab
        for _, spans in line.values()
        for lab, _, a, b in spans
        if a.x_m >= sec.start_m - EXACT and b.x_m <= sec.end_m + EXACT
    ]
    assert sorted(inside, key=lambda s: int(s[1:])) == [f"S{i}" for i in range(1, 33)]
    sups = [
        lab
        for sup, _ in line.values()
        for lab, s in sup.items()
        if sec.start_m - EXACT <= s.x_m <= sec.end_m + EXACT
    ]
    assert sorted(sups, key=lambda m: int(m[1:])) == [f"M{i}" for i in range(1, 36)]


def test_room_for_both_pantographs(scenario, line):
    """B.2.2.3 NOTE: generated spans before and after let both pantographs pass the section."""
    sec = scenario.analysis.section
    distance = scenario.operation.train[-1].distance_m
    lo = min(sup[next(iter(sup))].x_m for sup, _ in line.values())
    hi = max(list(sup.values())[-1].x_m for sup, _ in line.values())
    # the trailing pantograph needs a run-in of at least 100 m before M1 ...
    assert sec.start_m - lo >= distance + 100.0
    # ... and the leading one stays 100 m clear of the end when the trailing one leaves M35
    assert hi - sec.end_m >= distance + 100.0


def test_two_five_span_overlaps(line, masts, spans_by_label):
    # Catenary 1 ends and Catenary 2 begins in the first overlap; 2 ends, 3 begins in the second
    for (tl_a, tl_b), (start, end) in {
        ("Catenary 1", "Catenary 2"): ("M1", "M6"),
        ("Catenary 2", "Catenary 3"): ("M24", "M29"),
    }.items():
        lo, hi = masts[start].x_m, masts[end].x_m
        for tl in (tl_a, tl_b):
            inside = [
                lab for lab, _, a, b in line[tl][1] if a.x_m >= lo - EXACT and b.x_m <= hi + EXACT
            ]
            assert len(inside) == 5, (tl, inside)
        # the exiting catenary ends and the entering one starts at a mast of the other
        assert list(line[tl_a][0].values())[-1].x_m == pytest.approx(hi)
        assert next(s for lab, s in line[tl_b][0].items() if lab.startswith("M")).x_m == (
            pytest.approx(lo)
        )
    # the overlap spans of both catenaries share chainage
    for a, b in (("S3", "S8"), ("S25", "S30")):
        _, _, la, ra = spans_by_label[a]
        _, _, lb, rb = spans_by_label[b]
        assert min(ra.x_m, rb.x_m) - max(la.x_m, lb.x_m) > 40.0, (a, b)


# ----------------------------------------------------------------------------- supports


def test_b44_support_data_as_printed(masts):
    for i, lab in enumerate(B44_MASTS):
        s = masts[lab]
        assert s.cw_height_m == pytest.approx(SOURCE_B44["cw"][i], abs=EXACT), lab
        assert s.mw_height_m == pytest.approx(SOURCE_B44["mw"][i], abs=EXACT), lab
        assert s.cw_stagger_m == pytest.approx(SOURCE_B44["stagger"][i], abs=EXACT), lab
        stitched = SOURCE_B44["stitch"][i] == "3500"
        assert (s.stitch_before_m is not None and s.stitch_after_m is not None) == stitched, lab
        if not stitched:
            assert s.stitch_before_m is None and s.stitch_after_m is None, lab


def test_steady_arms_per_support(scenario, masts):
    default = scenario.catenary.steady_arm
    assert (default.length_m, default.mass_per_length_kg_m, default.clamp_mass_kg) == (
        1.15,
        0.780,
        0.460,
    )
    for i, lab in enumerate(B44_MASTS):
        lsa = SOURCE_B44["lsa"][i]
        arm = masts[lab].steady_arm or default
        if lsa is not None:
            assert arm.length_m == pytest.approx(lsa), lab
        tube = lab in TUBE_MASTS
        assert arm.mass_per_length_kg_m == (2.494 if tube else 0.780), lab
        assert arm.clamp_mass_kg == 0.460, lab
    assert masts["M5"].steady_arm.mass_per_length_kg_m == 2.494


def test_stitch_wires_match_b43_positions(spans_by_label):
    for lab, pos in SOURCE_RIGHT_STITCH.items():
        _, sp, _, right = spans_by_label[lab]
        assert sp.length_m - right.stitch_before_m == pytest.approx(pos, abs=EXACT), lab
    for lab, pos in SOURCE_LEFT_STITCH.items():
        _, _, left, _ = spans_by_label[lab]
        assert left.stitch_after_m == pos, lab


def test_stitch_symmetric_and_sized_by_adjacent_spans(line):
    """14 m stitch wires next to spans of 49,82 m or less, 18 m otherwise (B.43, B.2.4)."""
    for tl in TLS:
        sup, spans = line[tl]
        lengths = {}
        for _, sp, a, b in spans:
            lengths.setdefault(a.label, []).append(sp.length_m)
            lengths.setdefault(b.label, []).append(sp.length_m)
        for lab, s in sup.items():
            if not lab.startswith("M") or s.stitch_before_m is None:
                continue
            assert s.stitch_before_m == s.stitch_after_m, lab
            expected = 7.0 if min(lengths[lab]) <= 49.82 else 9.0
            assert s.stitch_before_m == expected, lab


# ----------------------------------------------------------------------------- droppers


def test_dropper_counts(scenario, spans_by_label):
    for lab, (n, n_stitch) in DROPPERS.items():
        table = _table(scenario, spans_by_label[lab][1])
        assert len(table.positions_m) == n, lab
        assert (table.upper_wire or []).count("stitch") == n_stitch, lab


def test_stitch_droppers_within_reach_at_4_or_5_m(scenario, line):
    """SD1/SD2 hang 4,00 m (7 m stitch) or 5,00 m (9 m stitch) from their support."""
    offset = {7.0: 4.0, 9.0: 5.0}
    for tl in TLS:
        for lab, sp, left, right in line[tl][1]:
            table = _table(scenario, sp)
            ups = table.upper_wire or ["messenger"] * len(table.positions_m)
            for k, (x, up) in enumerate(zip(table.positions_m, ups, strict=True)):
                if up != "stitch":
                    continue
                if k == 0:
                    assert left.stitch_after_m is not None, lab
                    assert x < left.stitch_after_m, lab
                    assert x == pytest.approx(offset[left.stitch_after_m], abs=EXACT), lab
                else:
                    assert k == len(ups) - 1, lab
                    assert right.stitch_before_m is not None, lab
                    assert x > sp.length_m - right.stitch_before_m, lab
                    dist = sp.length_m - x
                    assert dist == pytest.approx(offset[right.stitch_before_m], abs=EXACT), lab
            # a stitched support always carries a stitch dropper in the span
            assert (ups[0] == "stitch") == (left.stitch_after_m is not None), lab
            assert (ups[-1] == "stitch") == (right.stitch_before_m is not None), lab


def test_droppers_equally_spaced(scenario, spans_by_label):
    """Every printed arrangement is equally spaced to the 0,01 m rounding of B.43."""
    for lab in DROPPERS:
        x = np.array(_table(scenario, spans_by_label[lab][1]).positions_m)
        if x.size >= 3:
            d = np.diff(x)
            assert d.max() - d.min() <= 0.0101, (lab, d)


def test_mirror_image_spans(scenario, spans_by_label):
    for a, b in MIRRORS:
        sa, sb = spans_by_label[a][1], spans_by_label[b][1]
        assert sa.length_m == sb.length_m, (a, b)
        ta, tb = _table(scenario, sa), _table(scenario, sb)
        mirrored = sb.length_m - np.array(tb.positions_m)[::-1]
        np.testing.assert_allclose(ta.positions_m, mirrored, atol=0.0101, err_msg=f"{a}/{b}")
        assert (ta.upper_wire or []) == (tb.upper_wire or [])[::-1], (a, b)
        np.testing.assert_allclose(ta.cw_heights_m, tb.cw_heights_m[::-1], atol=0.0011)


def test_contact_wire_heights_between_support_heights(scenario, line):
    """Design CW heights rise monotonically towards uplifted supports and anchors."""
    for tl in TLS:
        for lab, sp, left, right in line[tl][1]:
            z = np.array(_table(scenario, sp).cw_heights_m)
            lo, hi = sorted((left.cw_height_m, right.cw_height_m))
            assert np.all(z >= lo - 0.0011) and np.all(z <= hi + EXACT), lab
            d = np.diff(z) * np.sign(right.cw_height_m - left.cw_height_m or 1.0)
            assert np.all(d >= -EXACT), lab


def test_contact_wire_profiles_convex(scenario, line):
    """Uplifted, overlap and anchor spans: the CW profile (supports included) is convex, its
    slope growing from dropper to dropper up to the rounding of B.43 (0,001 m)."""
    for tl in TLS:
        for lab, sp, left, right in line[tl][1]:
            table = _table(scenario, sp)
            x = np.r_[0.0, table.positions_m, sp.length_m]
            z = np.r_[left.cw_height_m, table.cw_heights_m, right.cw_height_m]
            slope = np.diff(z) / np.diff(x)
            assert np.diff(slope).min() >= -1.5e-4, (lab, slope)


def test_uplifted_spans_share_one_profile(scenario, spans_by_label):
    """S4 and S26 (Figure B.4) and, mirrored, S7 and S29 (Figure B.7) rise 5,47 -> 5,73 m alike."""
    heights = {lab: _table(scenario, spans_by_label[lab][1]).cw_heights_m for lab in DROPPERS}
    ref = np.array(heights["S26"])
    for lab, mirrored in (("S4", False), ("S7", True), ("S29", True)):
        z = np.array(heights[lab])[::-1] if mirrored else np.array(heights[lab])
        np.testing.assert_allclose(z, ref, atol=0.0021, err_msg=lab)
    np.testing.assert_allclose(heights["S5"], heights["S6"][::-1], atol=0.0031)


def _b46():
    """Table B.46 from the project's transcription if present, else the copy above."""
    if STANDARD.exists():
        data = yaml.safe_load(STANDARD.read_text(encoding="utf-8"))
        b46 = (data.get("static_reference") or {}).get("B.46")
        if b46:
            out = {"supports": {}}
            for span in b46["spans"]:
                drops = [p for p in span["points"] if p["point"] != "S"]
                out["x"] = [p["x_m"] for p in drops]
                out[span["name"]] = [p["dropper_length_m"] for p in drops]
                out["supports"][span["name"]] = (span["left_support"], span["right_support"])
            return out, "ocl_sim/standards/en50318_2018.yaml"
    return SOURCE_B46, "the copy of Table B.46 in this test"


def test_static_validation_spans_are_b46(scenario, spans_by_label):
    b46, origin = _b46()
    static = scenario.validation.static
    assert static.table == "B.46"
    tls = {tl.name: tl for tl in scenario.catenary.tension_lengths}
    named = [tls[r.tension_length].spans[r.span - 1] for r in static.spans]
    assert [s.label for s in named] == ["S14", "S15"]
    for span in named:
        table = _table(scenario, span)
        _, _, left, right = spans_by_label[span.label]
        assert (left.label, right.label) == tuple(b46["supports"][span.label]), origin
        assert span.length_m == 62.98
        np.testing.assert_allclose(table.positions_m, b46["x"], atol=EXACT, err_msg=origin)
        np.testing.assert_allclose(table.lengths_m, b46[span.label], atol=EXACT, err_msg=origin)
        assert table.cw_heights_m == [5.3] * 7


def test_reconstructed_values_are_flagged(scenario, spans_by_label):
    for lab in DROPPERS:
        source = _table(scenario, spans_by_label[lab][1]).source or ""
        assert source.startswith("Table B.43"), lab
        assert ("reconstructed" in source) == (lab in RECONSTRUCTED), lab
    # S11's dropper lengths are not printed at all: none are invented
    assert _table(scenario, spans_by_label["S11"][1]).lengths_m is None
    for lab in set(DROPPERS) - {"S11"}:
        assert _table(scenario, spans_by_label[lab][1]).lengths_m is not None, lab


# ----------------------------------------------------------------------------- pantograph, run


def test_pantograph_and_operation(scenario):
    (pan,) = scenario.pantographs.values()
    got = [(s.label, s.mass_kg, s.stiffness_N_m, s.damping_Ns_m) for s in pan.stages]
    assert got == [
        ("m3", 8.50, 7000.0, 30.0),
        ("m2", 9.00, 2200.0, 0.0),
        ("m1", 1.31, 0.0, 13.10),
    ]
    op = scenario.operation
    assert op.speed_kmh == 302
    assert [(p.distance_m, p.force.mean_contact_force_N) for p in op.train] == [
        (0, 143),
        (192, 161),
    ]
    f = scenario.analysis.filter
    assert (f.kind, f.order, f.cutoff_Hz) == ("butterworth", 6, 20)
    assert scenario.validation.dynamic.kind == "line_test"
    assert scenario.validation.dynamic.table == "B.47"
    assert {p.name: p.x_m for p in scenario.analysis.probes} == {
        "uplift_M13": SOURCE_MASTS["M13"],
        "uplift_M14": SOURCE_MASTS["M14"],
    }


# ----------------------------------------------------------------------------- mutation


def _copy(tmp_path: Path) -> Path:
    for rel in INCLUDED:
        dst = tmp_path / rel
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(SCENARIOS / rel, dst)
    return tmp_path / "annexB2.yaml"


def test_unmutated_copy_loads(tmp_path):
    assert load_scenario(_copy(tmp_path)).scenario.name == "annexB2"


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("{label: S14, length_m: 62.98,", "{label: S14, length_m: 62.99,"),
        ("{label: S7, length_m: 46.98,", "{label: S7, length_m: 46.88,"),
        ("{label: S30, length_m: 47.98,", "{label: S30, length_m: 47.93,"),
        ("{label: S2, length_m: 46.98,", "{label: S2, length_m: 45.98,"),
        ("{label: M25, x_m: 1033.57,", "{label: M25, x_m: 1033.51,"),
    ],
)
def test_one_wrong_digit_is_rejected(tmp_path, old, new):
    path = _copy(tmp_path)
    cat = tmp_path / "components" / "catenaries" / "annexB2_line.yaml"
    text = cat.read_text(encoding="utf-8")
    assert text.count(old) == 1
    cat.write_text(text.replace(old, new), encoding="utf-8")
    with pytest.raises(ScenarioError, match="span length|supports are"):
        load_scenario(path)


def test_stitch_dropper_out_of_reach_is_rejected(tmp_path):
    path = _copy(tmp_path)
    cat = tmp_path / "components" / "catenaries" / "annexB2_line.yaml"
    text = cat.read_text(encoding="utf-8")
    old = "positions_m:  [4.00, 12.16, 20.31, 28.47, 36.62, 44.78]\n    lengths_m"
    assert text.count(old) == 1
    cat.write_text(text.replace(old, old.replace("4.00,", "7.50,")), encoding="utf-8")
    with pytest.raises(ScenarioError, match="stitch"):
        load_scenario(path)
