"""Time histories of a run: ``timeseries.h5`` (EN 50318:2018, 9.1–9.4).

The layout is documented in ``docs/results.md``. Time histories are kept as HDF5 (one open,
self-describing binary format that numpy/h5py, MATLAB, Octave, Julia, R and HDFView read);
every dataset carries its unit in its name and in an ``unit`` attribute.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, BinaryIO

import h5py
import numpy as np
from numpy.typing import NDArray

__all__ = ["TIMESERIES_FORMAT_VERSION", "TimeSeries", "read_timeseries", "write_timeseries"]

#: Version of the ``timeseries.h5`` layout (attribute ``format_version`` of the root). 2: the
#: supports', droppers' and steady arms' histories may each hold a window of the record, with
#: its ``first_step``; version-1 files (whole records) are read as well.
TIMESERIES_FORMAT_VERSION = 2
_READABLE_VERSIONS = (1, 2)

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]


@dataclass(eq=False)
class TimeSeries:
    """Time histories of a run (EN 50318:2018, 9.1–9.4), unfiltered, at every time step.

    Shapes: ``n_t`` samples, ``n_p`` pantographs (leading first), ``n_w`` contact wires,
    ``n_s`` support points, ``n_r`` probes. Heights are absolute (the model's vertical axis:
    0 at the nominal contact-wire height at the support for Annex A); displacements are relative
    to the static equilibrium without pantographs, upwards positive.

    Attributes
    ----------
    time_s
        Sample times [s], shape ``(n_t,)``.
    pantograph_names
        Label of each pantograph.
    contact_x_m
        Chainage of each pantograph's contact point [m], ``(n_p, n_t)``.
    contact_force_N
        Total contact force of each pantograph [N], ``(n_p, n_t)``.
    contact_force_wire_N
        Contact force on each contact wire [N], ``(n_p, n_w, n_t)`` (0 where a wire is absent).
    contact_wire_names
        Name of each contact wire.
    contact_point_height_m
        Height of the contact point [m], ``(n_p, n_t)``: the force-weighted height of the
        contact wires in contact (the head height while contact is lost).
    head_height_m
        Height of the pantograph head (contact strip) [m], ``(n_p, n_t)``.
    pantograph_displacement_m
        Per pantograph, displacement of every mass from its static working position [m],
        ``(n_stages, n_t)``, head first.
    support_names, support_x_m, support_displacement_m
        Contact-wire displacement at every support [m], ``(n_s, n_c)``: row ``j`` holds the
        samples ``support_first_step[j] … support_first_step[j] + n_c − 1`` of ``time_s``
        (``analysis.history_window_m``; ``n_c = n_t`` and first steps 0 for the whole
        record).
    support_first_step
        First sample of each support's row, ``(n_s,)``; None: all 0 (:meth:`first_step`).
    probe_names, probe_x_m, probe_displacement_m
        Contact-wire displacement at the probes of ``analysis.probes`` [m], ``(n_r, n_t)``.
    contact_point_rest_height_m
        Height at rest (static equilibrium without pantographs) of the contact wire(s) at each
        contact point [m], ``(n_p, n_t)``: the upward movement of 9.4 is measured from it.
    dropper_names, dropper_x_m, dropper_force_N
        Axial force of each dropper of the analysis section [N], tension positive, ``(n_d,
        n_c)`` over the window of ``dropper_first_step`` (as the supports'); names
        ``<tension length>/<span>/<dropper>`` (1-based, ``/cw2`` for the second contact wire).
    steady_arm_names, steady_arm_x_m, steady_arm_force_N
        Vertical force of each steady arm of the section on its contact wire [N], upwards
        positive, ``(n_a, n_c)`` over the window of ``steady_arm_first_step`` (its support's):
        the force at rest minus the registration stiffness times the wire's displacement at
        the arm.
    envelope_x_m, envelope_wire, envelope_min_m, envelope_max_m, envelope_min_time_s
        Per node of the contact wires in the section: chainage [m], wire name, lowest and
        highest displacement from rest during the run [m] (unfiltered) and the time of the
        lowest [s] (9.3).
    attributes
        Free-form metadata (scenario, solver, start positions, ...).
    """

    time_s: FloatArray
    pantograph_names: tuple[str, ...]
    contact_x_m: FloatArray
    contact_force_N: FloatArray
    contact_force_wire_N: FloatArray
    contact_wire_names: tuple[str, ...]
    contact_point_height_m: FloatArray
    head_height_m: FloatArray
    pantograph_displacement_m: tuple[FloatArray, ...]
    support_names: tuple[str, ...]
    support_x_m: FloatArray
    support_displacement_m: FloatArray
    probe_names: tuple[str, ...]
    probe_x_m: FloatArray
    probe_displacement_m: FloatArray
    contact_point_rest_height_m: FloatArray | None = None
    support_first_step: IntArray | None = None
    dropper_names: tuple[str, ...] = ()
    dropper_x_m: FloatArray = field(default_factory=lambda: np.zeros(0))
    dropper_force_N: FloatArray = field(default_factory=lambda: np.zeros((0, 0)))
    dropper_first_step: IntArray | None = None
    steady_arm_names: tuple[str, ...] = ()
    steady_arm_x_m: FloatArray = field(default_factory=lambda: np.zeros(0))
    steady_arm_force_N: FloatArray = field(default_factory=lambda: np.zeros((0, 0)))
    steady_arm_first_step: IntArray | None = None
    envelope_x_m: FloatArray = field(default_factory=lambda: np.zeros(0))
    envelope_wire: tuple[str, ...] = ()
    envelope_min_m: FloatArray = field(default_factory=lambda: np.zeros(0))
    envelope_max_m: FloatArray = field(default_factory=lambda: np.zeros(0))
    envelope_min_time_s: FloatArray = field(default_factory=lambda: np.zeros(0))
    attributes: dict[str, Any] = field(default_factory=dict)

    @property
    def dt_s(self) -> float:
        """Sampling interval [s]."""
        return float(self.time_s[1] - self.time_s[0]) if self.time_s.size > 1 else 0.0

    def first_step(self, group: str) -> NDArray[np.intp]:
        """First sample of each row of ``group``'s histories (``"support"``, ``"dropper"``,
        ``"steady_arm"``): the stored steps, or 0 for rows of the whole record."""
        rows = {
            "support": self.support_displacement_m,
            "dropper": self.dropper_force_N,
            "steady_arm": self.steady_arm_force_N,
        }[group]
        first = getattr(self, f"{group}_first_step")
        if first is None:
            return np.zeros(rows.shape[0], dtype=np.intp)
        return np.asarray(first, dtype=np.intp)

    @property
    def n_pantographs(self) -> int:
        """Number of pantographs."""
        return len(self.pantograph_names)


def _strings(values) -> NDArray:
    return np.array([str(v).encode("utf-8") for v in values], dtype="S")


def _decode(values) -> tuple[str, ...]:
    return tuple(v.decode("utf-8") if isinstance(v, bytes) else str(v) for v in values)


def _attr_value(v: Any) -> Any:
    if isinstance(v, dict | list | tuple) or v is None:
        return json.dumps(v)
    return v


def write_timeseries(series: TimeSeries, path: Path) -> Path:
    """Write the time histories as HDF5 (layout in ``docs/results.md``).

    Parameters
    ----------
    series
        The time histories.
    path
        Target file (``timeseries.h5``).

    Returns
    -------
    Path
    """
    path = Path(path)
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "ocl-sim timeseries"
        f.attrs["format_version"] = TIMESERIES_FORMAT_VERSION
        for k, v in series.attributes.items():
            f.attrs[k] = _attr_value(v)

        def put(group, name, data, unit):
            ds = group.create_dataset(name, data=np.asarray(data), compression="gzip", shuffle=True)
            ds.attrs["unit"] = unit
            return ds

        put(f, "time_s", series.time_s, "s")
        f.create_dataset("contact_wire_names", data=_strings(series.contact_wire_names))
        g = f.create_group("pantographs")
        for i, name in enumerate(series.pantograph_names):
            p = g.create_group(str(i + 1))
            p.attrs["name"] = name
            p.attrs["index"] = i + 1
            put(p, "contact_x_m", series.contact_x_m[i], "m")
            put(p, "contact_force_N", series.contact_force_N[i], "N")
            put(p, "contact_force_wire_N", series.contact_force_wire_N[i], "N")
            put(p, "contact_point_height_m", series.contact_point_height_m[i], "m")
            put(p, "head_height_m", series.head_height_m[i], "m")
            put(p, "displacement_m", series.pantograph_displacement_m[i], "m")
            if series.contact_point_rest_height_m is not None:
                rest = series.contact_point_rest_height_m[i]
                put(p, "contact_point_rest_height_m", rest, "m")
        s = f.create_group("supports")
        s.create_dataset("names", data=_strings(series.support_names))
        put(s, "x_m", series.support_x_m, "m")
        n_t = series.time_s.size
        put(s, "displacement_m", _rows(series.support_displacement_m, n_t), "m")
        _put_first(s, series.first_step("support"))
        r = f.create_group("probes")
        r.create_dataset("names", data=_strings(series.probe_names))
        put(r, "x_m", series.probe_x_m, "m")
        put(r, "displacement_m", series.probe_displacement_m.reshape(-1, series.time_s.size), "m")
        d = f.create_group("droppers")
        d.attrs["section"] = "the droppers of the analysis section"
        d.create_dataset("names", data=_strings(series.dropper_names))
        put(d, "x_m", series.dropper_x_m, "m")
        put(d, "force_N", _rows(series.dropper_force_N, n_t), "N").attrs["sign"] = (
            "tension positive"
        )
        _put_first(d, series.first_step("dropper"))
        a = f.create_group("steady_arms")
        a.create_dataset("names", data=_strings(series.steady_arm_names))
        put(a, "x_m", series.steady_arm_x_m, "m")
        put(a, "force_N", _rows(series.steady_arm_force_N, n_t), "N").attrs["sign"] = (
            "vertical force on the contact wire, upwards positive"
        )
        _put_first(a, series.first_step("steady_arm"))
        e = f.create_group("contact_wire_envelope")
        e.create_dataset("wires", data=_strings(series.envelope_wire))
        put(e, "x_m", series.envelope_x_m, "m")
        put(e, "min_displacement_m", series.envelope_min_m, "m")
        put(e, "max_displacement_m", series.envelope_max_m, "m")
        put(e, "min_time_s", series.envelope_min_time_s, "s")
    return path


def _rows(histories: FloatArray, n_t: int) -> FloatArray:
    """Histories as ``(n, n_c)``; none as ``(0, n_t)``."""
    a = np.asarray(histories)
    return a.reshape(0, n_t) if a.size == 0 else a


def _put_first(group: h5py.Group, first_step: IntArray) -> None:
    ds = group.create_dataset("first_step", data=np.asarray(first_step, dtype=np.int64))
    ds.attrs["meaning"] = (
        "row j of the histories holds the samples first_step[j] ... first_step[j] + n_c - 1 of "
        "time_s (analysis.history_window_m)"
    )


def _first(group: h5py.Group) -> IntArray | None:
    return group["first_step"][()].astype(np.intp) if "first_step" in group else None


def _section_fields(f: h5py.File, ps: list) -> dict[str, Any]:
    """The section's records, where the file has them (files written before lack them)."""
    out: dict[str, Any] = {}
    if all("contact_point_rest_height_m" in p for p in ps):
        out["contact_point_rest_height_m"] = np.array(
            [p["contact_point_rest_height_m"][()] for p in ps]
        )
    if "droppers" in f:
        d = f["droppers"]
        out |= {
            "dropper_names": _decode(d["names"][()]),
            "dropper_x_m": d["x_m"][()],
            "dropper_force_N": d["force_N"][()],
            "dropper_first_step": _first(d),
        }
    if "steady_arms" in f:
        a = f["steady_arms"]
        out |= {
            "steady_arm_names": _decode(a["names"][()]),
            "steady_arm_x_m": a["x_m"][()],
            "steady_arm_force_N": a["force_N"][()],
            "steady_arm_first_step": _first(a),
        }
    if "contact_wire_envelope" in f:
        e = f["contact_wire_envelope"]
        out |= {
            "envelope_wire": _decode(e["wires"][()]),
            "envelope_x_m": e["x_m"][()],
            "envelope_min_m": e["min_displacement_m"][()],
            "envelope_max_m": e["max_displacement_m"][()],
            "envelope_min_time_s": e["min_time_s"][()],
        }
    return out


def read_timeseries(path: Path | BinaryIO) -> TimeSeries:
    """Read a ``timeseries.h5`` written by :func:`write_timeseries`.

    ``path``: the file, or an open binary file object holding its bytes (as
    :func:`ocl_sim.run.folder.read_run_folder` does, to parse exactly the bytes whose hash it
    checked).
    """
    with h5py.File(path if hasattr(path, "read") else Path(path), "r") as f:
        if int(f.attrs.get("format_version", 0)) not in _READABLE_VERSIONS:
            where = "" if hasattr(path, "read") else f"{path}: "
            raise ValueError(
                f"{where}not an ocl-sim timeseries file of version "
                + " or ".join(map(str, _READABLE_VERSIONS))
            )
        keys = sorted(f["pantographs"].keys(), key=int)
        ps = [f["pantographs"][k] for k in keys]
        attrs = {}
        for k, v in f.attrs.items():
            if k in ("format", "format_version"):
                continue
            if isinstance(v, str):
                try:
                    v = json.loads(v)
                except ValueError:
                    pass
            attrs[k] = v.item() if isinstance(v, np.generic) else v
        return TimeSeries(
            time_s=f["time_s"][()],
            pantograph_names=tuple(str(p.attrs["name"]) for p in ps),
            contact_x_m=np.array([p["contact_x_m"][()] for p in ps]),
            contact_force_N=np.array([p["contact_force_N"][()] for p in ps]),
            contact_force_wire_N=np.array([p["contact_force_wire_N"][()] for p in ps]),
            contact_wire_names=_decode(f["contact_wire_names"][()]),
            contact_point_height_m=np.array([p["contact_point_height_m"][()] for p in ps]),
            head_height_m=np.array([p["head_height_m"][()] for p in ps]),
            pantograph_displacement_m=tuple(p["displacement_m"][()] for p in ps),
            support_names=_decode(f["supports/names"][()]),
            support_x_m=f["supports/x_m"][()],
            support_displacement_m=f["supports/displacement_m"][()],
            support_first_step=_first(f["supports"]),
            probe_names=_decode(f["probes/names"][()]),
            probe_x_m=f["probes/x_m"][()],
            probe_displacement_m=f["probes/displacement_m"][()],
            **_section_fields(f, ps),
            attributes=attrs,
        )
