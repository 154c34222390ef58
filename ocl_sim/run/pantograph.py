"""``ocl pantograph check`` and ``ocl pantograph show``: a pantograph model against a rig test
(IEC 63453 / EN 50318:2018, 6.3), and the model's own dynamic properties.

check
    The model's apparent mass ``m_app = F/a`` at the head (eq. (4)) at the frequencies of the
    measured curve (eq. (3), :mod:`ocl_sim.spec.rig_csv`), Q of eq. (5) over 0.5–20 Hz and
    0.5–5 Hz without the measured points below 2 kg (NOTE 2), the criterion Q > 90 % in both
    (:mod:`ocl_sim.assess.pantograph_accuracy`, numbers of :mod:`ocl_sim.standards.
    pantograph_validation`). A linear model (no friction, no bump stop) has an apparent mass
    independent of the operating point: its closed-form frequency response is used and the mean
    force is optional. A nonlinear one is excited in time about the static working position at
    the mean contact force of the maximum design speed (6.3), which the user must give
    (``--mean-force``: the pantograph file holds none, and Table 3's value is an AC reference
    value), with the amplitude of NOTE 1 (the greater of 15 % of it and 20 N).
show
    Natural frequencies, free and with the head on a contact spring, and the apparent mass of
    the model's linear part over the 6.3 range.

Bad input (a pantograph file or rig curve that does not validate, a missing mean force) raises
:class:`~ocl_sim.errors.ScenarioError` before anything is written (exit status 2).
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from pydantic import ValidationError

from ocl_sim import __version__
from ocl_sim.assess import pantograph_accuracy as accuracy
from ocl_sim.errors import ScenarioError
from ocl_sim.model.pantograph import natural_frequencies_Hz, pantograph_chain, pantograph_matrices
from ocl_sim.report.pantograph import check_text, render_pantograph_html
from ocl_sim.results.atomic import check_output_folder, write_text_atomic
from ocl_sim.solve import rig
from ocl_sim.spec.includes import library_path
from ocl_sim.spec.kinds import kind_of_file
from ocl_sim.spec.library import LIBRARY_PREFIX
from ocl_sim.spec.loader import load_document
from ocl_sim.spec.locations import Mark, display_path
from ocl_sim.spec.messages import validation_messages
from ocl_sim.spec.pantograph import PantographSpec
from ocl_sim.spec.rig_csv import RigCurve, read_rig_csv
from ocl_sim.spec.transfer_function import root_count
from ocl_sim.standards.pantograph_validation import pantograph_validation

__all__ = [
    "SHOW_CONTACT_STIFFNESS_N_M",
    "OperatingPoint",
    "check_command",
    "check_pantograph",
    "load_pantograph",
    "operating_point",
    "show_command",
]

SHOW_CONTACT_STIFFNESS_N_M = 50_000.0
"""Contact spring of the coupled natural frequencies [N/m]: the head on 50 kN/m to a fixed
point, as source 004 lists them (Table 3; docs/ocr.md)."""

_SHOW_POINTS = 400
"""Frequencies of the model curve of ``show`` (log-spaced over the 6.3 range)."""

Echo = Callable[[str], None]


@dataclass(frozen=True)
class OperatingPoint:
    """Where the model's apparent mass is computed (6.3)."""

    mean_force_N: float | None
    """Mean contact force about which the head is excited [N]; None: not given (linear)."""
    amplitude_N: float | None
    """Excitation amplitude, 6.3 NOTE 1 [N]; None without a mean force."""
    method: str
    """How the apparent mass was computed, in words."""


def load_pantograph(path: str | Path) -> tuple[PantographSpec, tuple[Path, ...]]:
    """Read and validate a pantograph component file (or ``ocl:pantographs/NAME``).

    Returns
    -------
    spec, files
        The pantograph and every file read (the file first, then its includes).

    Raises
    ------
    ScenarioError
        One ``file:line:col: field.path: message`` line per problem.
    """
    text = str(path)
    if text.startswith(LIBRARY_PREFIX):
        path = library_path(text[len(LIBRARY_PREFIX) :], Mark("<command line>", 1, 1), ())
    kind = kind_of_file(Path(path))
    if kind not in ("pantograph", "scenario"):  # "scenario": no schema comment
        raise ScenarioError(
            f"{display_path(path)}:1:1: (document): a {kind} file, expected a pantograph "
            "component file (ocl list --components)"
        )
    doc = load_document(path)
    if not isinstance(doc.data, dict):
        raise ScenarioError(f"{doc.mark(())}: (document): expected a mapping of pantograph fields")
    try:
        spec = PantographSpec.model_validate(doc.data)
    except ValidationError as exc:
        raise ScenarioError(validation_messages(exc, doc)) from None
    return spec, tuple(doc.files)


def is_linear(spec: PantographSpec) -> bool:
    """No friction element and no bump stop (a transfer function is linear): the apparent mass
    is the frequency response."""
    if spec.is_transfer_function:
        return True
    chain = pantograph_chain(spec)
    return not chain.has_friction and not chain.bump_stops


def operating_point(spec: PantographSpec, mean_force_N: float | None) -> OperatingPoint:
    """The mean force and amplitude of the rig test (6.3, NOTE 1), checked.

    Raises
    ------
    ScenarioError
        A mean force that is not a positive number, or none for a nonlinear model.
    """
    if mean_force_N is not None and not (math.isfinite(mean_force_N) and mean_force_N > 0):
        raise ScenarioError(f"--mean-force: {mean_force_N:g} N, expected a positive force")
    linear = is_linear(spec)
    if mean_force_N is None and not linear:
        raise ScenarioError(
            f"--mean-force: required for {spec.name!r}: its friction or bump stops make the "
            "apparent mass depend on the operating point; give the predicted mean contact "
            "force at the maximum design speed (6.3), e.g. --mean-force 120"
        )
    amplitude = None if mean_force_N is None else pantograph_validation().amplitude_N(mean_force_N)
    if linear:
        method = (
            "closed-form frequency response of the linear chain (no friction, no bump stop: "
            "independent of the operating point)"
        )
    else:
        method = (
            "time-domain rig test with friction and bump stops: head force F_m + A sin(2πft) "
            "about the static working position, fundamental harmonics of force and acceleration"
        )
    return OperatingPoint(mean_force_N, amplitude, method)


def model_apparent_mass(
    spec: PantographSpec, frequency_Hz: NDArray[np.float64], op: OperatingPoint
) -> NDArray[np.complex128]:
    """The model's apparent mass F/a at the head (eq. (4)) [kg], complex."""
    if is_linear(spec):
        M, C, K = pantograph_matrices(spec)
        return np.asarray(rig.apparent_mass_linear(M, C, K, frequency_Hz))
    return np.asarray(
        rig.apparent_mass_simulated(spec, frequency_Hz, op.mean_force_N, op.amplitude_N)
    )


def _sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _pantograph_record(
    spec: PantographSpec, files: tuple[Path, ...], contact_stiffness_N_m: float
) -> dict:
    return {
        "name": spec.name,
        "file": display_path(files[0]) if files else "",
        "sha256": {display_path(p): _sha256(p) for p in files},
        "linear": is_linear(spec),
        "stages": (
            None if spec.stages is None else [s.model_dump(mode="json") for s in spec.stages]
        ),
        "transfer_function": (
            None
            if spec.transfer_function is None
            else spec.transfer_function.model_dump(mode="json")
        ),
        "contact_stiffness_N_m": contact_stiffness_N_m,
        "natural_frequencies_free_Hz": natural_frequencies_Hz(spec).tolist(),
        "natural_frequencies_contact_Hz": natural_frequencies_Hz(
            spec, contact_stiffness_N_m=contact_stiffness_N_m
        ).tolist(),
    }


def _phase_deg(m: NDArray[np.complex128]) -> NDArray[np.float64]:
    return np.degrees(np.angle(m))


def _coverage_notes(f: NDArray[np.float64]) -> list[str]:
    """Where the measured frequencies fall short of 6.3 (0.5–20 Hz in 0.5 Hz steps)."""
    v = pantograph_validation()
    lo, hi = v.frequency_range_Hz
    notes = []
    eps = 1e-9 * hi
    if f[0] > lo + eps or f[-1] < hi - eps:
        notes.append(
            f"the measurement covers {f[0]:g}–{f[-1]:g} Hz; 6.3 asks for {lo:g}–{hi:g} Hz "
            "(Q is taken over the measured points inside each band)"
        )
    inside = f[(f >= lo - eps) & (f <= hi + eps)]
    if inside.size > 1 and np.max(np.diff(inside)) > v.frequency_step_Hz + eps:
        notes.append(
            f"steps up to {np.max(np.diff(inside)):g} Hz; 6.3 asks for {v.frequency_step_Hz:g} Hz"
        )
    outside = int(np.sum((f < lo - eps) | (f > hi + eps)))
    if outside:
        notes.append(f"{outside} measured frequencies outside {lo:g}–{hi:g} Hz are not in Q")
    return notes


def check_pantograph(
    spec: PantographSpec,
    files: tuple[Path, ...],
    curve: RigCurve,
    mean_force_N: float | None = None,
) -> dict:
    """Compare a model with a rig curve (6.3): the content of ``pantograph.json``.

    Raises
    ------
    ScenarioError
        A missing or invalid mean force, or a curve with fewer than two usable points in a band.
    """
    v = pantograph_validation()
    op = operating_point(spec, mean_force_N)
    f = curve.frequency_Hz
    m_model = model_apparent_mass(spec, f, op)
    try:
        acc = accuracy.pantograph_accuracy(f, m_model, curve.apparent_mass_kg)
    except ValueError as exc:  # too few points of 2 kg or more in a band
        raise ScenarioError(f"{display_path(curve.path)}: (curve): {exc}") from None
    model_kg = np.abs(m_model)
    measured_kg = curve.apparent_mass_kg
    excluded = measured_kg < v.min_measured_apparent_mass_kg
    with np.errstate(divide="ignore", invalid="ignore"):
        deviation = np.abs(1.0 - np.log(model_kg) / np.log(measured_kg))
    model_phase = _phase_deg(m_model)
    points = [
        {
            "frequency_Hz": float(f[i]),
            "model_kg": float(model_kg[i]),
            "model_phase_deg": float(model_phase[i]),
            "measured_kg": float(measured_kg[i]),
            "measured_phase_deg": (None if curve.phase_deg is None else float(curve.phase_deg[i])),
            "excluded": bool(excluded[i]),
            "log_deviation": None if excluded[i] else float(deviation[i]),
        }
        for i in range(f.size)
    ]
    bands = [
        {"low_Hz": v.frequency_range_Hz[0], "high_Hz": v.frequency_range_Hz[1]},
        {"low_Hz": v.low_band_Hz[0], "high_Hz": v.low_band_Hz[1]},
    ]
    for band, q in zip(bands, (acc.q_full_pct, acc.q_low_pct), strict=True):
        band["q_pct"] = float(q)
        band["passed"] = bool(q > v.min_accuracy_pct)
    return {
        "mode": "check",
        "tool": f"ocl-sim {__version__}",
        "standard": "IEC 63453 / EN 50318:2018, 6.3 (eqs. (3)-(5), NOTE 1, NOTE 2)",
        "pantograph": _pantograph_record(spec, files, SHOW_CONTACT_STIFFNESS_N_M),
        "measured": {
            "file": display_path(curve.path),
            "sha256": _sha256(curve.path),
            "has_phase": curve.phase_deg is not None,
        },
        "operating_point": {
            "mean_force_N": op.mean_force_N,
            "amplitude_N": op.amplitude_N,
            "method": op.method,
        },
        "criterion_pct": v.min_accuracy_pct,
        "excluded_below_kg": v.min_measured_apparent_mass_kg,
        "bands": bands,
        "verdict": "pass" if acc.passed else "fail",
        "notes": _coverage_notes(f),
        "points": points,
    }


def check_command(
    pantograph_path: str | Path,
    measured_path: str | Path,
    out_dir: str | Path,
    mean_force_N: float | None = None,
    *,
    echo: Echo = print,
) -> int:
    """``ocl pantograph check``: write ``out_dir/pantograph.json`` and ``pantograph.html``.

    Every input is read and checked, and ``out_dir`` found writable, before anything is
    computed or written; the page is written first, ``pantograph.json`` last, each atomically.

    Returns
    -------
    int
        0 when Q passes in both bands, 1 when it fails.

    Raises
    ------
    ScenarioError
        Bad input (exit status 2); nothing is written.
    """
    out = Path(out_dir)
    spec, files = load_pantograph(pantograph_path)
    curve = read_rig_csv(measured_path)
    operating_point(spec, mean_force_N)  # a missing mean force fails before the computation
    check_output_folder(out)
    result = check_pantograph(spec, files, curve, mean_force_N)
    out.mkdir(parents=True, exist_ok=True)
    write_text_atomic(out / "pantograph.html", render_pantograph_html(result))
    write_text_atomic(out / "pantograph.json", json.dumps(result, indent=2) + "\n")
    echo(check_text(result))
    echo(f"wrote {out / 'pantograph.json'} and pantograph.html")
    return 0 if result["verdict"] == "pass" else 1


def show_pantograph(
    spec: PantographSpec,
    files: tuple[Path, ...],
    contact_stiffness_N_m: float = SHOW_CONTACT_STIFFNESS_N_M,
) -> dict:
    """The model's natural frequencies and the apparent mass of its linear part (6.3 range)."""
    lo, hi = pantograph_validation().frequency_range_Hz
    f = np.geomspace(lo, hi, _SHOW_POINTS)
    M, C, K = pantograph_matrices(spec)
    m = np.asarray(rig.apparent_mass_linear(M, C, K, f))
    method = "Closed-form frequency response of the linear chain."
    if not is_linear(spec):
        method = (
            "Closed-form frequency response of the chain's linear part (friction and bump stops "
            "left out); ocl pantograph check --mean-force N runs the rig test with them."
        )
    return {
        "mode": "show",
        "tool": f"ocl-sim {__version__}",
        "pantograph": _pantograph_record(spec, files, contact_stiffness_N_m),
        "operating_point": {"mean_force_N": None, "amplitude_N": None, "method": method},
        "points": [
            {"frequency_Hz": float(fi), "model_kg": float(abs(mi)), "model_phase_deg": None}
            for fi, mi in zip(f, m, strict=True)
        ],
    }


def show_command(
    pantograph_path: str | Path,
    out_dir: str | Path | None = None,
    *,
    contact_stiffness_N_m: float = SHOW_CONTACT_STIFFNESS_N_M,
    echo: Echo = print,
) -> int:
    """``ocl pantograph show``: print the natural frequencies; with ``out_dir`` write
    ``out_dir/pantograph.html`` (the model's apparent mass). Returns 0.

    Raises
    ------
    ScenarioError
        Bad input (exit status 2); nothing is written.
    """
    if not (math.isfinite(contact_stiffness_N_m) and contact_stiffness_N_m > 0):
        raise ScenarioError(
            f"--contact-stiffness: {contact_stiffness_N_m:g} N/m, expected a positive stiffness"
        )
    spec, files = load_pantograph(pantograph_path)
    if out_dir is not None:
        check_output_folder(Path(out_dir))
    result = show_pantograph(spec, files, contact_stiffness_N_m)
    p = result["pantograph"]
    kind = "linear" if p["linear"] else "with friction or bump stops"
    tf = spec.transfer_function
    if tf is not None:
        kind = f"{root_count(tf.poles)} poles, {root_count(tf.zeros)} zeros (6.2.4)"
    echo(f"{spec.name}: " + (f"{len(spec.stages)} stages, " if tf is None else "") + kind)
    echo("natural frequencies [Hz]")
    echo("  free:  " + "  ".join(f"{x:.3f}" for x in p["natural_frequencies_free_Hz"]))
    echo(
        f"  head on {contact_stiffness_N_m / 1000:g} kN/m:  "
        + "  ".join(f"{x:.3f}" for x in p["natural_frequencies_contact_Hz"])
    )
    if out_dir is not None:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        write_text_atomic(out / "pantograph.html", render_pantograph_html(result))
        echo(f"wrote {out / 'pantograph.html'}")
    return 0
