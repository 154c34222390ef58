"""timeseries.h5 and summary.json: write, read back, contract of docs/results.md."""

import json

import numpy as np
import pytest
from builders import summary_dict
from pydantic import ValidationError

from ocl_sim.errors import ScenarioError
from ocl_sim.results.contract import Summary
from ocl_sim.results.summary import PANTOGRAPH_KEYS, SUMMARY_KEYS, read_summary, write_summary
from ocl_sim.results.timeseries import TimeSeries, read_timeseries, write_timeseries


def _series(n_t=50):
    rng = np.random.default_rng(1)
    t = np.arange(n_t) * 1e-3
    return TimeSeries(
        time_s=t,
        pantograph_names=("AC", "AC"),
        contact_x_m=np.vstack([10 + 80 * t, -190 + 80 * t]),
        contact_force_N=rng.normal(150, 30, (2, n_t)),
        contact_force_wire_N=rng.normal(150, 30, (2, 1, n_t)),
        contact_wire_names=("uniform/contact1",),
        contact_point_height_m=rng.normal(0, 0.01, (2, n_t)),
        head_height_m=rng.normal(0, 0.01, (2, n_t)),
        pantograph_displacement_m=(rng.normal(0, 0.01, (3, n_t)), rng.normal(0, 0.01, (3, n_t))),
        support_names=("uniform/2", "uniform/3"),
        support_x_m=np.array([55.0, 110.0]),
        support_displacement_m=rng.normal(0, 0.01, (2, n_t)),
        probe_names=(),
        probe_x_m=np.zeros(0),
        probe_displacement_m=np.zeros((0, n_t)),
        attributes={"scenario": "x", "analysis_section_m": [1.0, 2.0], "speed_kmh": 275.0},
    )


def test_timeseries_round_trip(tmp_path):
    s = _series()
    path = write_timeseries(s, tmp_path / "timeseries.h5")
    r = read_timeseries(path)
    for name in (
        "time_s",
        "contact_x_m",
        "contact_force_N",
        "contact_force_wire_N",
        "contact_point_height_m",
        "head_height_m",
        "support_x_m",
        "support_displacement_m",
    ):
        assert np.array_equal(getattr(r, name), getattr(s, name)), name
    assert r.pantograph_names == s.pantograph_names
    assert r.support_names == s.support_names
    assert r.contact_wire_names == s.contact_wire_names
    assert all(
        np.array_equal(a, b)
        for a, b in zip(r.pantograph_displacement_m, s.pantograph_displacement_m, strict=True)
    )
    assert r.probe_displacement_m.shape == (0, 50)
    assert r.attributes["analysis_section_m"] == [1.0, 2.0]
    assert r.dt_s == pytest.approx(1e-3)


def test_timeseries_units_are_attributes(tmp_path):
    import h5py

    path = write_timeseries(_series(), tmp_path / "timeseries.h5")
    with h5py.File(path) as f:
        assert f["pantographs/1/contact_force_N"].attrs["unit"] == "N"
        assert f["supports/displacement_m"].attrs["unit"] == "m"
        assert f.attrs["format_version"] == 2


def test_summary_round_trip_writes_nan_as_null(tmp_path):
    d = summary_dict()
    d["pantographs"][0]["skewness"] = float("nan")
    summary = Summary.model_validate(d)
    path = write_summary(summary, tmp_path / "summary.json")
    text = path.read_text(encoding="utf-8")
    assert text == summary.to_json()
    data = json.loads(text)  # strict JSON
    assert list(data) == list(SUMMARY_KEYS)  # in the order of the contract's fields
    assert list(data["pantographs"][0]) == list(PANTOGRAPH_KEYS)
    assert data["pantographs"][0]["skewness"] is None
    back = read_summary(path)
    assert back == summary and back.pantographs[0].skewness is None


def test_summary_missing_key_is_refused(tmp_path):
    d = summary_dict()
    del d["pantographs"][0]["std_5_20_N"]
    with pytest.raises(ValidationError, match="std_5_20_N"):
        Summary.model_validate(d)
    path = tmp_path / "summary.json"
    path.write_text(json.dumps(d), encoding="utf-8")
    with pytest.raises(ScenarioError, match=r"pantographs\[0\]\.std_5_20_N: Field required"):
        read_summary(path)


def test_windowed_histories_round_trip_and_version_1_files_read_as_whole_records(tmp_path):
    import dataclasses

    import h5py

    s = _series()
    rows = np.random.default_rng(2).normal(0, 0.01, (2, 20))
    w = dataclasses.replace(s, support_displacement_m=rows, support_first_step=np.array([3, 30]))
    r = read_timeseries(write_timeseries(w, tmp_path / "w.h5"))
    assert np.array_equal(r.support_displacement_m, rows)
    assert r.first_step("support").tolist() == [3, 30]
    assert r.first_step("dropper").size == 0
    # a file of version 1 (whole records, no first_step) reads with first steps 0
    path = write_timeseries(s, tmp_path / "v1.h5")
    with h5py.File(path, "a") as f:
        f.attrs["format_version"] = 1
        del f["supports/first_step"]
    r = read_timeseries(path)
    assert r.support_first_step is None and r.first_step("support").tolist() == [0, 0]
    with h5py.File(path, "a") as f:
        f.attrs["format_version"] = 3
    with pytest.raises(ValueError, match="version 1 or 2"):
        read_timeseries(path)
