"""The rig curve file of ``ocl pantograph check`` (ocl_sim/spec/rig_csv.py, docs/pantograph.md):
what it accepts, and one located ``file:line: column: message`` line per malformed input."""

import os

import numpy as np
import pytest

from ocl_sim.errors import ScenarioError
from ocl_sim.spec import rig_csv
from ocl_sim.spec.rig_csv import read_rig_csv


def _write(tmp_path, text: str | bytes, name: str = "rig.csv"):
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path


def _error(path) -> list[str]:
    with pytest.raises(ScenarioError) as info:
        read_rig_csv(path)
    assert info.value.exit_code == 2
    for line in info.value.messages:
        assert "\n" not in line
    return info.value.messages


def test_reads_two_columns(tmp_path):
    path = _write(tmp_path, "frequency_Hz,apparent_mass_kg\n0.5,40.0\n1.0,35.5\n1.5,2.5e1\n")
    curve = read_rig_csv(path)
    np.testing.assert_array_equal(curve.frequency_Hz, [0.5, 1.0, 1.5])
    np.testing.assert_array_equal(curve.apparent_mass_kg, [40.0, 35.5, 25.0])
    assert curve.phase_deg is None
    assert curve.path == path
    with pytest.raises(ValueError):
        curve.frequency_Hz[0] = 3.0  # read-only


def test_phase_whitespace_comments_bom_crlf_and_column_order(tmp_path):
    text = (
        "\ufeff# rig test 2026-12-01\r\n"
        "  apparent_mass_kg , frequency_Hz ,phase_deg  \r\n"
        "\r\n"
        " 40.0 , 0.5 , -3\r\n"
        "# a comment between rows\r\n"
        "35.0,1.0,-10.5\r\n"
    )
    curve = read_rig_csv(_write(tmp_path, text))
    np.testing.assert_array_equal(curve.frequency_Hz, [0.5, 1.0])
    np.testing.assert_array_equal(curve.apparent_mass_kg, [40.0, 35.0])
    np.testing.assert_array_equal(curve.phase_deg, [-3.0, -10.5])


HEADER = "frequency_Hz,apparent_mass_kg\n"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("", "rig.csv:1: (file): no header row"),
        ("# only a comment\n", "rig.csv:1: (file): no header row"),
        ("0.5,40\n1.0,35\n", "rig.csv:1: (header): no header row"),
        ("frequency_Hz,mass_kg\n0.5,40\n", "rig.csv:1: 'mass_kg': unknown column"),
        ("frequency_Hz;apparent_mass_kg\n", "separated by commas"),
        ("frequency_Hz,apparent_mass_kg,frequency_Hz\n", "rig.csv:1: frequency_Hz: column named"),
        ("frequency_Hz,phase_deg\n0.5,3\n", "rig.csv:1: apparent_mass_kg: required column"),
        (HEADER + "0.5,40\n", "rig.csv:2: (file): 1 data row, expected at least two"),
        (HEADER, "rig.csv:1: (file): 0 data rows, expected at least two"),
        (HEADER + "0.5,40\n1.0\n", "rig.csv:3: (row): 1 values, expected 2"),
        (HEADER + "0.5,40\n1.0,35,7\n", "rig.csv:3: (row): 3 values, expected 2"),
        (HEADER + "0.5,40\n1.0,35,5\n", "a decimal point, not a comma"),
        (HEADER + "0.5,40\n1.0,abc\n", "rig.csv:3: apparent_mass_kg: 'abc' is not a number"),
        (HEADER + "0.5,40\n1.0,\n", "rig.csv:3: apparent_mass_kg: '' is not a number"),
        (HEADER + "0.5,40\nnan,35\n", "rig.csv:3: frequency_Hz: 'nan' is not finite"),
        (HEADER + "0.5,40\n1.0,inf\n", "rig.csv:3: apparent_mass_kg: 'inf' is not finite"),
        (HEADER + "0,40\n1.0,35\n", "rig.csv:2: frequency_Hz: 0 Hz is not positive"),
        (HEADER + "-0.5,40\n1.0,35\n", "rig.csv:2: frequency_Hz: -0.5 Hz is not positive"),
        (HEADER + "0.5,40\n1.0,-35\n", "rig.csv:3: apparent_mass_kg: -35 kg is not positive"),
        (HEADER + "0.5,40\n1.0,0\n", "rig.csv:3: apparent_mass_kg: 0 kg is not positive"),
        (
            HEADER + "0.5,40\n1.0,35\n1.0,30\n",
            "rig.csv:4: frequency_Hz: 1 Hz is not above 1 Hz of line 3, expected strictly",
        ),
        (
            HEADER + "0.5,40\n# c\n2.0,35\n1.5,30\n",
            "rig.csv:5: frequency_Hz: 1.5 Hz is not above 2 Hz of line 4",
        ),
        (
            "frequency_Hz,apparent_mass_kg,phase_deg\n0.5,40,1\n1.0,35,x\n",
            "rig.csv:3: phase_deg: 'x' is not a number",
        ),
        (b"frequency_Hz,apparent_mass_kg\n0.5,40\n1.0,3\xff\n", "rig.csv:3: (file): byte 0xff"),
    ],
)
def test_malformed_file_gives_its_located_line(tmp_path, monkeypatch, text, expected):
    monkeypatch.chdir(tmp_path)
    messages = _error(_write(tmp_path, text))
    assert any(expected in m for m in messages), messages


def test_every_bad_row_is_listed_and_the_list_is_capped(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rows = "".join(f"{i + 1},-1\n" for i in range(rig_csv.MAX_MESSAGES + 5))
    messages = _error(_write(tmp_path, HEADER + rows))
    assert (
        messages[0]
        == "rig.csv:2: apparent_mass_kg: -1 kg is not positive, expected a value above 0"
    )
    assert len(messages) == rig_csv.MAX_MESSAGES + 1
    assert messages[-1] == "rig.csv: (file): 5 more problems"


def test_missing_file_folder_and_fifo(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert _error(tmp_path / "none.csv") == [
        "none.csv:1: (file): file not found, expected an existing CSV file"
    ]
    (tmp_path / "dir.csv").mkdir()
    assert "not a regular file" in _error(tmp_path / "dir.csv")[0]
    os.mkfifo(tmp_path / "fifo.csv")
    assert "not a regular file" in _error(tmp_path / "fifo.csv")[0]  # and does not block


def test_size_limits(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(rig_csv, "MAX_ROWS", 3)
    rows = "".join(f"{i + 1},10\n" for i in range(4))
    assert _error(_write(tmp_path, HEADER + rows)) == [
        "rig.csv:5: (file): more than 3 rows, expected fewer (ocl_sim.spec.rig_csv.MAX_ROWS)"
    ]
    monkeypatch.setattr(rig_csv, "MAX_CSV_BYTES", 50)
    assert "larger than 50 bytes" in _error(_write(tmp_path, HEADER + "0.5,40\n" * 4))[0]


def test_a_hostile_value_stays_on_one_line(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (message,) = _error(_write(tmp_path, HEADER + '0.5,40\n1.0,"3\x1b[2J"\n'))
    assert message.startswith("rig.csv:3: apparent_mass_kg: ")
    assert "\x1b" not in message
