"""Results folders appear complete or not at all."""

import pytest

from ocl_sim.results.atomic import atomic_folder


def test_success_moves_folder_into_place(tmp_path):
    with atomic_folder(tmp_path / "case") as work:
        (work / "summary.json").write_text("{}")
        assert not (tmp_path / "case").exists()
    assert (tmp_path / "case" / "summary.json").read_text() == "{}"
    assert [p.name for p in tmp_path.iterdir()] == ["case"]


def test_failure_leaves_nothing(tmp_path):
    with pytest.raises(RuntimeError), atomic_folder(tmp_path / "case") as work:
        (work / "summary.json").write_text("{}")
        raise RuntimeError("solver diverged")
    assert list(tmp_path.iterdir()) == []


def test_rerun_replaces_previous_result(tmp_path):
    for content in ("old", "new"):
        with atomic_folder(tmp_path / "case") as work:
            (work / "x.txt").write_text(content)
    assert (tmp_path / "case" / "x.txt").read_text() == "new"
    assert [p.name for p in tmp_path.iterdir()] == ["case"]


def test_interrupt_keeps_previous_result(tmp_path):
    with atomic_folder(tmp_path / "case") as work:
        (work / "x.txt").write_text("old")
    with pytest.raises(KeyboardInterrupt), atomic_folder(tmp_path / "case") as work:
        (work / "x.txt").write_text("partial")
        raise KeyboardInterrupt
    assert (tmp_path / "case" / "x.txt").read_text() == "old"
