"""The validation suite against its pinned results (issue 12).

`ocl certify` (the default suite: Annex A combinations 1–5, annexB1, annexB2 and the static
checks) is run once, and every value it reports is compared with
``tests/reference/validation.json`` (tolerances: ``ocl_sim/batch/reference.py``); the pass
counts must be the same exactly. A change that moves a result updates the reference file in
the same commit (``python -m ocl_sim.batch.reference pin CERT_DIR``) with a line in
``docs/validation.md`` saying what moved and why, and regenerates section 1
(``python -m ocl_sim.batch.reference docs``).
"""

from __future__ import annotations

import copy
import json

import pytest
from typer.testing import CliRunner

from ocl_sim.batch import reference as rr
from ocl_sim.cli import app

REFERENCE = json.loads(rr.reference_path().read_text(encoding="utf-8"))

HOW_TO_UPDATE = (
    "\nIf the change is intended: `ocl certify -o DIR`, then "
    "`python -m ocl_sim.batch.reference pin DIR` and `... docs`, and say in "
    "docs/validation.md what moved and why."
)


@pytest.fixture(scope="module")
def suite(tmp_path_factory):
    out = tmp_path_factory.mktemp("suite") / "cert"
    result = CliRunner().invoke(app, ["certify", "-o", str(out)])
    return result, out


@pytest.mark.slow
def test_suite_runs_every_case(suite):
    result, out = suite
    cert = json.loads((out / "certificate.json").read_text(encoding="utf-8"))
    # the certificate fails (Annex A 3–5 and annexB2 miss checks): exit 1, not an error
    assert result.exit_code == (0 if cert["verdict"] == "pass" else 1), result.output
    assert [c["id"] for c in cert["cases"]] == list(REFERENCE["cases"])
    for c in cert["cases"]:
        assert c["verdict"] != "error", c
        assert (out / c["report"]).is_file()
    assert {p["kind"] for p in cert["process"]} >= {"reference_model", "line_test", "static"}


@pytest.mark.slow
def test_suite_reproduces_the_pinned_results(suite):
    _, out = suite
    current = rr.extract(out)
    assert current["counts"] == REFERENCE["counts"], HOW_TO_UPDATE
    diffs = rr.compare(REFERENCE, current)
    assert not diffs, "\n".join(diffs[:60]) + HOW_TO_UPDATE


def test_pass_counts_are_those_the_docs_state():
    """The counts are kept exactly, and the reference's own counts add up."""
    assert rr.counts(REFERENCE) == REFERENCE["counts"]
    n = REFERENCE["counts"]
    assert n["annexA"]["total"] == 90 and n["annexA"]["cases"] == 5
    assert {"annexB1", "annexB2", "static"} <= set(n)


def test_docs_section_1_is_generated_from_the_reference():
    text = rr.docs_path().read_text(encoding="utf-8")
    assert rr.replace_docs_section(text, rr.render_docs_section(REFERENCE)) == text, (
        "docs/validation.md section 1 differs from tests/reference/validation.json: run "
        "`python -m ocl_sim.batch.reference docs`"
    )


def test_the_comparison_sees_a_moved_value():
    """Honest pinning: a change far below the printed precision is still a difference."""
    moved = copy.deepcopy(REFERENCE)
    case = moved["cases"]["annexA_id1"]
    case["pantographs"][0]["std_N"] *= 1 + 1e-5
    case["checks"][0]["value"] += 1e-3
    diffs = rr.compare(REFERENCE, moved)
    assert len(diffs) == 2
    assert diffs[0].startswith("cases.annexA_id1.checks[mean_force_N/P1].value")
    assert rr.compare(REFERENCE, copy.deepcopy(REFERENCE)) == []
    flipped = copy.deepcopy(REFERENCE)
    flipped["cases"]["annexA_id3"]["checks"][0]["passed"] ^= True
    assert rr.compare(REFERENCE, flipped)


def test_within_the_tolerance_is_no_difference():
    near = copy.deepcopy(REFERENCE)
    p = near["cases"]["annexA_id1"]["pantographs"][0]
    p["std_N"] *= 1 + 0.1 * rr.RELATIVE_TOLERANCE
    assert rr.compare(REFERENCE, near) == []
