"""What a run keeps of its analysis section: dropper and steady-arm forces, the contact-wire
envelope (9.3), the contact point's rest height (9.4); and their file format."""

import h5py
import numpy as np
import pytest

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.results.timeseries import TimeSeries, read_timeseries, write_timeseries
from ocl_sim.run.postprocess import contact_wire_movement
from ocl_sim.run.prepare import prepare, simulate_scenario
from ocl_sim.solve.recording import dropper_force_N


def test_dropper_law_is_bilinear_and_continuous_at_zero_force():
    R, kt, kc = np.array([100.0]), np.array([1e5]), np.array([1e3])
    elong = np.array([[0.0, 1e-3, -1e-3, -2e-3]])  # rest, stretched, slack at 0 N, compressed
    F = dropper_force_N(R, kt, kc, elong)[0]
    assert F[0] == 100.0 and F[1] == pytest.approx(200.0)
    assert F[2] == pytest.approx(0.0, abs=1e-9)
    assert F[3] == pytest.approx(-(kc[0] / kt[0]) * 100.0)  # the compression branch, k_c


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    from builders import short_scenario_text

    path = tmp_path_factory.mktemp("sec") / "short.yaml"
    path.write_text(short_scenario_text("short_sec", static=False), encoding="utf-8")
    prep = prepare(load_scenario(path).scenario)
    return prep, simulate_scenario(prep).series


def test_section_droppers_and_arms_are_recorded(run):
    prep, s = run
    a, b = prep.plan.section_m
    d = prep.equilibrium.model.droppers
    inside = (d.x_m >= a - 1e-9) & (d.x_m <= b + 1e-9)
    assert s.dropper_force_N.shape == (int(inside.sum()), s.time_s.size)
    assert np.all((s.dropper_x_m >= a - 1e-9) & (s.dropper_x_m <= b + 1e-9))
    assert s.steady_arm_force_N.shape[0] == 3  # supports of a 2-span section, both ends included
    # at the static start, before the pantograph comes near, every force is its value at rest
    # up to the pantograph's static influence: far smaller than the forces themselves
    R = prep.equilibrium.dropper_reference_tension_N[inside]
    assert np.allclose(s.dropper_force_N[:, 0], R, rtol=0.05)


def test_envelope_holds_the_support_displacements_exactly(run):
    prep, s = run
    for name, x, w in zip(s.support_names, s.support_x_m, s.support_displacement_m, strict=True):
        at = np.flatnonzero(np.isclose(s.envelope_x_m, x, atol=1e-9))
        if at.size:  # the support is in the section: the same DOF, unfiltered
            assert s.envelope_max_m[at[0]] == w.max(), name
            assert s.envelope_min_m[at[0]] == w.min(), name
    low = contact_wire_movement(s)
    assert low["max_downward_mm"] == pytest.approx(-1e3 * s.envelope_min_m.min())
    a, b = prep.plan.section_m
    assert a - 1e-9 <= low["x_m"] <= b + 1e-9


def test_rest_height_under_the_contact_point_is_the_static_wire_height(run):
    _, s = run
    # before contact changes anything at t = 0 the contact point sits on the wire pressed by
    # the static force: above its rest height by the static uplift, a few centimetres
    lift = s.contact_point_height_m[0, 0] - s.contact_point_rest_height_m[0, 0]
    assert 0.0 < lift < 0.2


def test_section_records_round_trip_and_old_files_read(tmp_path, run):
    _, s = run
    path = write_timeseries(s, tmp_path / "t.h5")
    r = read_timeseries(path)
    for name in ("dropper_force_N", "steady_arm_force_N", "envelope_min_m", "envelope_x_m"):
        assert np.array_equal(getattr(r, name), getattr(s, name)), name
    with h5py.File(path, "r") as f:
        assert f["droppers/force_N"].attrs["unit"] == "N"
        assert f["steady_arms/force_N"].attrs["unit"] == "N"
    with h5py.File(path, "a") as f:  # a file written before the section's records
        for g in ("droppers", "steady_arms", "contact_wire_envelope"):
            del f[g]
        for k in f["pantographs"]:
            del f["pantographs"][k]["contact_point_rest_height_m"]
    old = read_timeseries(path)
    assert isinstance(old, TimeSeries) and old.dropper_force_N.size == 0
    assert old.contact_point_rest_height_m is None and contact_wire_movement(old) is None
