"""``ocl pantograph fit RIG.csv --stages N -o PANTO.yaml``: a lumped chain fitted to a rig curve.

A pantograph maker measures the apparent mass ``m_app = F/a`` of the head on a test rig
(EN 50318:2018 / IEC 63453, 6.3, eq. (3)); this module finds the masses, springs and dampers
of an ``N``-stage chain (the form of :class:`~ocl_sim.spec.pantograph.PantographSpec`, head
first, the last stage on the roof, Figure A.4) whose closed-form apparent mass matches it.

Method (docs/pantograph.md, "Fitting a model to a rig curve"): ``m_app = −1/(ω² X_0)``,
``X = (K − ω² M + iωC)⁻¹ e_0`` (head free, force at the head); unknowns ``ln m_i, ln k_i,
ln c_i`` within :data:`BOUNDS`; residual ``ln(m_model/m_meas)`` per frequency weighted by the
square root of its trapezoid interval — real and imaginary parts (log-magnitude and phase in
radians) where the phase is measured, the real part (the shape eq. (5) judges) where not;
:func:`scipy.optimize.least_squares` with the analytic Jacobian from the given start and the
curve's own (:func:`curve_start`), then :data:`N_RESTARTS` hops from the best minimum so far,
drawn with the fixed seed :data:`SEED`; the smallest residual wins.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import least_squares

from ocl_sim.assess.pantograph_accuracy import accuracy_Q_pct
from ocl_sim.errors import ScenarioError
from ocl_sim.model.pantograph import connection_matrix, pantograph_matrices
from ocl_sim.results.atomic import write_text_atomic
from ocl_sim.run.pantograph_convert import pantograph_file_head
from ocl_sim.solve.rig import apparent_mass_linear
from ocl_sim.spec.pantograph import PantographSpec
from ocl_sim.spec.rig_csv import read_rig_csv

__all__ = [
    "BOUNDS",
    "N_RESTARTS",
    "SEED",
    "FitResult",
    "curve_start",
    "fit_chain",
    "fit_command",
    "fitted_yaml",
]

#: Bounds of the fitted parameters (a design choice of the fit, not a number of a standard):
#: masses [kg], interstage springs and the roof spring [N/m], dampers [N·s/m]. The roof spring
#: may vanish (Table A.5 DC, B.45): its lower bound is 1e-3 N/m, a rigid-body mode of a 20 kg
#: chain at 1 mHz; a damper at its lower bound is practically absent.
BOUNDS = {
    "mass_kg": (0.5, 100.0),
    "stiffness_N_m": (1.0, 1.0e6),
    "roof_stiffness_N_m": (1.0e-3, 1.0e6),
    "damping_Ns_m": (1.0e-3, 1.0e4),
}
#: Hops from the best minimum so far, tried after the start(s) [-].
N_RESTARTS = 12
#: Seed of the hops (fixed: the same curve always gives the same fit) [-].
SEED = 17
#: Standard deviation of a hop of each ``ln`` parameter (a factor e) [-].
RESTART_SPREAD = 1.0
#: Weighted rms of the log error below which the fit matches to rounding and no further
#: restart is tried [-].
EXACT_RMS = 1e-9
#: Damping ratio of the connections in the start [-].
START_DAMPING_RATIO = 0.1
#: Most evaluations of one local fit [-].
MAX_NFEV = 400
#: Tolerances of one local fit: as tight as the rounding allows (a noise-free curve is matched
#: to ~1e-15, which the 1e-6 effect of a 1 % change of a light damper needs; docs).
_LSQ = {"xtol": 1e-15, "ftol": 1e-15, "gtol": 1e-15, "max_nfev": MAX_NFEV}
FIELDS = ("mass_kg", "stiffness_N_m", "damping_Ns_m")


@dataclass(frozen=True)
class FitResult:
    """A fitted chain and how well it matches the curve."""

    stages: list[dict[str, float | str]]
    """:class:`~ocl_sim.spec.pantograph.StageSpec` fields per stage, head first."""
    q_pct: float
    """Accuracy Q of eq. (5) of the fitted model against the curve, over its frequencies [%]."""
    used_phase: bool
    """Whether the measured phase entered the fit (complex residual)."""
    rms_log_error: float
    """Weighted rms of the residual ``ln(m_model/m_meas)`` (or of its real part) [-]."""
    starts: int
    """Starts tried (the curve's start and its perturbations) [-]."""
    at_bound: tuple[str, ...]
    """Parameters that ended on a bound of :data:`BOUNDS`, e.g. ``"k[2]"``."""
    frequency_Hz: NDArray[np.float64]
    model_kg: NDArray[np.complex128]
    """Apparent mass of the fitted chain at ``frequency_Hz`` [kg]."""

    def spec(self, name: str, source: str | None = None) -> PantographSpec:
        """The fitted chain as a pantograph model."""
        return PantographSpec(name=name, source=source, stages=self.stages)


def _matrices(q: NDArray[np.float64], n: int):
    """``M, C, K`` of the chain ``q = [m, k, c]`` (as :func:`pantograph_matrices` builds them)."""
    B = connection_matrix(n)
    m, k, c = q[:n], q[n : 2 * n], q[2 * n :]
    return np.diag(m), B.T @ np.diag(c) @ B, B.T @ np.diag(k) @ B


def _log_apparent_mass(q: NDArray[np.float64], n: int, w: NDArray[np.float64]):
    """``ln m_app`` at the angular frequencies ``w`` and its derivatives by ``ln q``.

    With ``g = Z⁻¹ e_0`` (``Z = K − ω² M + iωC`` symmetric), ``m_app = −1/(ω² g_0)`` and
    ``d ln m_app = gᵀ dZ g / g_0``: ``dZ/dm_i = −ω² e_i e_iᵀ``, ``dZ/dk_i = b_i b_iᵀ``,
    ``dZ/dc_i = iω b_i b_iᵀ`` (``b_i`` row ``i`` of the connection matrix).

    Returns
    -------
    log_m : ndarray, shape (n_f,), complex
    jac : ndarray, shape (n_f, 3 n), complex
        ``∂ ln m_app / ∂ ln q_j = q_j ∂ ln m_app / ∂ q_j``.
    """
    M, C, K = _matrices(q, n)
    Z = K[None] - w[:, None, None] ** 2 * M[None] + 1j * w[:, None, None] * C[None]
    e0 = np.zeros((w.size, n, 1), dtype=complex)
    e0[:, 0, 0] = 1.0
    g = np.linalg.solve(Z, e0)[:, :, 0]
    g0 = g[:, 0]
    stretch = g @ connection_matrix(n).T  # b_i · g: the relative displacement of connection i
    jac = np.empty((w.size, 3 * n), dtype=complex)
    jac[:, :n] = -(w**2)[:, None] * g**2 * q[None, :n]
    jac[:, n : 2 * n] = stretch**2 * q[None, n : 2 * n]
    jac[:, 2 * n :] = 1j * w[:, None] * stretch**2 * q[None, 2 * n :]
    return np.log(-1.0 / (w**2 * g0)), jac / g0[:, None]


def _log_bounds(n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    k_lo = [BOUNDS["stiffness_N_m"][0]] * (n - 1) + [BOUNDS["roof_stiffness_N_m"][0]]
    k_hi = [BOUNDS["stiffness_N_m"][1]] * (n - 1) + [BOUNDS["roof_stiffness_N_m"][1]]
    lo = [BOUNDS["mass_kg"][0]] * n + k_lo + [BOUNDS["damping_Ns_m"][0]] * n
    hi = [BOUNDS["mass_kg"][1]] * n + k_hi + [BOUNDS["damping_Ns_m"][1]] * n
    return np.log(lo), np.log(hi)


def _inside(p: NDArray[np.float64], lo, hi) -> NDArray[np.float64]:
    margin = 1e-6 * (hi - lo)
    return np.clip(p, lo + margin, hi - margin)


def curve_start(frequency_Hz: ArrayLike, magnitude_kg: ArrayLike, n_stages: int):
    """A starting chain read off the curve (docs/pantograph.md): ``[m, k, c]`` [kg, N/m, N·s/m].

    * head mass: ``|m_app|`` at the highest frequency (the head alone moves there);
    * total mass: the median of ``|m_app|`` below the first dip, shared equally by the
      stages below the head;
    * the ``n − 1`` deepest local minima of ``|m_app|`` are taken as the chain's resonances
      (``F/a`` is smallest where the free chain resonates), the highest given to the head's
      connection: ``k_i = μ_i (2π f_i)²``, ``μ_i`` the reduced mass of the two stages (missing
      minima are spread geometrically over the curve);
    * the roof spring puts the rigid-body mode at half the lowest frequency; the roof damper
      follows from the lowest point, ``|m_app|² = (M − k/ω²)² + (c/ω)²``; the other dampers
      have the damping ratio :data:`START_DAMPING_RATIO`.
    """
    f = np.asarray(frequency_Hz, dtype=float)
    mag = np.abs(np.asarray(magnitude_kg))
    n = n_stages
    dips = [i for i in range(1, f.size - 1) if mag[i] < mag[i - 1] and mag[i] <= mag[i + 1]]
    first = dips[0] if dips else f.size
    m_head = mag[-1]
    m_total = max(float(np.median(mag[: max(first, 1)])), 1.5 * m_head) if n > 1 else m_head
    m = np.array([m_head] + [(m_total - m_head) / max(n - 1, 1)] * (n - 1))
    deepest = sorted(sorted(dips, key=lambda i: mag[i])[: n - 1], key=lambda i: -f[i])
    f_res = [f[i] for i in deepest]
    spread = np.geomspace(f[-1], f[0], n + 1)[1:-1]
    f_res += [x for x in spread if x not in f_res][: n - 1 - len(f_res)]
    f_res = sorted(f_res, reverse=True)
    k, c = np.empty(n), np.empty(n)
    for i in range(n - 1):
        mu = m[i] * m[i + 1] / (m[i] + m[i + 1])
        k[i] = mu * (2.0 * np.pi * f_res[i]) ** 2
        c[i] = 2.0 * START_DAMPING_RATIO * np.sqrt(k[i] * mu)
    w0 = 2.0 * np.pi * f[0]
    k[-1] = m_total * (0.5 * w0) ** 2
    c[-1] = w0 * np.sqrt(max(mag[0] ** 2 - (m_total - k[-1] / w0**2) ** 2, 0.0))
    c[-1] = max(c[-1], 2.0 * START_DAMPING_RATIO * np.sqrt(k[-1] * m_total))
    return np.concatenate([m, k, c])


def _stage_values(start) -> NDArray[np.float64]:
    stages = start.stages if isinstance(start, PantographSpec) else start
    rows = [s.model_dump() if not isinstance(s, Mapping) else s for s in stages]
    return np.array([float(r[name]) for name in FIELDS for r in rows])


def fit_chain(
    frequency_Hz: ArrayLike,
    m_measured_kg: ArrayLike,
    n_stages: int,
    *,
    start: PantographSpec | Sequence[Mapping[str, float]] | None = None,
) -> FitResult:
    """Fit an ``n_stages`` lumped chain to a measured apparent-mass curve (6.3, eq. (3)).

    Parameters
    ----------
    frequency_Hz
        Excitation frequencies, strictly increasing [Hz].
    m_measured_kg
        Measured apparent mass ``F/a`` [kg]: complex (magnitude and phase; the fit then
        matches both) or real (the magnitude ``|F/a|``; the fit matches ``ln|m_app|``).
    n_stages
        Number of stages of the chain (head first, the last on the roof).
    start
        A chain to start from (a pantograph or its stages, same number), tried before the
        curve's own start (:func:`curve_start`).

    Returns
    -------
    FitResult

    Raises
    ------
    ValueError
        Fewer frequencies than parameters, a non-positive or non-finite value, or a ``start``
        of another number of stages.
    """
    f = np.asarray(frequency_Hz, dtype=float)
    data = np.asarray(m_measured_kg)
    used_phase = bool(np.iscomplexobj(data))
    data = data.astype(complex) if used_phase else np.abs(data.astype(float))
    n = int(n_stages)
    if not 1 <= n <= 20:
        raise ValueError(f"{n} stages, expected 1 to 20")
    if f.ndim != 1 or data.shape != f.shape:
        raise ValueError("frequency_Hz and m_measured_kg must be 1-d arrays of one length")
    if not (np.all(np.isfinite(f)) and np.all(np.isfinite(data))):
        raise ValueError("frequencies and apparent masses must be finite")
    if np.any(f <= 0) or np.any(np.diff(f) <= 0) or np.any(np.abs(data) <= 0):
        raise ValueError("frequencies must be positive and increasing, apparent masses nonzero")
    if f.size * (2 if used_phase else 1) < 3 * n:
        raise ValueError(
            f"{f.size} frequencies cannot determine the {3 * n} parameters of {n} stages"
            + ("" if used_phase else " (magnitudes only)")
        )
    interval = np.zeros(f.size)  # trapezoid rule: half of each adjacent interval
    interval[:-1] += 0.5 * np.diff(f)
    interval[1:] += 0.5 * np.diff(f)
    weight = np.sqrt(interval / interval.mean())
    w = 2.0 * np.pi * f

    def residual_and_jacobian(p):
        log_m, jac = _log_apparent_mass(np.exp(p), n, w)
        r = log_m - np.log(data)
        r = (r.real + 1j * ((r.imag + np.pi) % (2.0 * np.pi) - np.pi)) * weight  # phase wrapped
        jac = jac * weight[:, None]
        if used_phase:
            return np.concatenate([r.real, r.imag]), np.vstack([jac.real, jac.imag])
        return r.real, jac.real

    cache: dict[bytes, tuple] = {}

    def evaluate(p):
        key = p.tobytes()
        if key not in cache:
            cache.clear()
            cache[key] = residual_and_jacobian(p)
        return cache[key]

    lo, hi = _log_bounds(n)
    bases = [np.log(curve_start(f, data, n))]
    if start is not None:
        values = _stage_values(start)
        if values.size != 3 * n:
            raise ValueError(f"the start has {values.size // 3} stages, expected {n}")
        bases.insert(0, np.log(np.maximum(values, 1e-300)))
    rng = np.random.default_rng(SEED)
    best, starts = None, 0
    for attempt in range(len(bases) + N_RESTARTS):
        if attempt < len(bases):
            x0 = _inside(bases[attempt], lo, hi)
        else:  # a hop from the best minimum so far
            x0 = _inside(best.x + rng.normal(0.0, RESTART_SPREAD, best.x.size), lo, hi)
        sol = least_squares(
            lambda p: evaluate(p)[0], x0, jac=lambda p: evaluate(p)[1], bounds=(lo, hi), **_LSQ
        )
        starts += 1
        if best is None or sol.cost < best.cost:
            best = sol
        if np.sqrt(2.0 * best.cost / best.fun.size) < EXACT_RMS:
            break
    q = np.exp(best.x)
    names = [f"{s}[{i}]" for s in ("m", "k", "c") for i in range(n)]
    tol = 1e-6 * (hi - lo)
    at_bound = tuple(
        name
        for name, x, a, b, t in zip(names, best.x, lo, hi, tol, strict=True)
        if x <= a + t or x >= b - t
    )
    stages = [
        {"label": f"m{n - i}"} | dict(zip(FIELDS, q[i::n].tolist(), strict=True)) for i in range(n)
    ]
    spec = PantographSpec(name="fit", stages=stages)
    model = np.asarray(apparent_mass_linear(*pantograph_matrices(spec), f), dtype=complex)
    q_pct = accuracy_Q_pct(f, model, data, band_Hz=(float(f[0]), float(f[-1])))
    return FitResult(
        stages=stages,
        q_pct=float(q_pct),
        used_phase=used_phase,
        rms_log_error=float(np.sqrt(2.0 * best.cost / best.fun.size)),
        starts=starts,
        at_bound=at_bound,
        frequency_Hz=f,
        model_kg=model,
    )


def _number(x: float) -> str:
    """A float as YAML reads it back as a float (``1.0e-05``, never the string ``1e-05``)."""
    text = f"{x:.10g}"
    if "e" in text and "." not in text:
        text = text.replace("e", ".0e", 1)
    elif "e" not in text and "." not in text:
        text += ".0"
    return text


def fitted_yaml(result: FitResult, name: str, source: str, out_path: Path) -> str:
    """The pantograph component file of a fit (the form of the shipped ``annexA_ac.yaml``)."""
    lines = pantograph_file_head(
        name,
        source,
        out_path,
        [
            '# Fitted by `ocl pantograph fit` (docs/pantograph.md, "Fitting a model to a rig '
            'curve").',
            "# Stages head first; the last one joins the roof (Figure A.4).",
        ],
    )
    lines.append("stages:")
    for s in result.stages:
        values = ", ".join(f"{k}: {_number(s[k])}" for k in FIELDS)
        lines.append(f"  - {{label: {s['label']}, {values}}}")
    return "\n".join(lines) + "\n"


def fit_command(csv_path: str | Path, n_stages: int, out_path: str | Path) -> int:
    """``ocl pantograph fit``: read the rig curve, fit, write the pantograph file, print.

    Returns
    -------
    int
        0 (bad input raises).

    Raises
    ------
    ScenarioError
        A malformed CSV (``file:line: column: message``), a stage count the curve cannot
        determine, or an output file that cannot be written.
    """
    curve = read_rig_csv(csv_path)
    measured = curve.apparent_mass_kg
    if curve.phase_deg is not None:
        measured = measured * np.exp(1j * np.radians(curve.phase_deg))
    try:
        result = fit_chain(curve.frequency_Hz, measured, n_stages)
    except ValueError as exc:
        raise ScenarioError(f"{csv_path}: {exc}") from None
    what = "ln|m_app| and phase" if result.used_phase else "ln|m_app|"
    f0, f1 = curve.frequency_Hz[0], curve.frequency_Hz[-1]
    source = (
        f"fitted to {Path(csv_path).name} by ocl pantograph fit ({n_stages} stages, least "
        f"squares on {what}); Q = {result.q_pct:.2f} % by eq. (5) of 6.3 over {f0:g}-{f1:g} Hz"
    )
    name = f"{Path(csv_path).stem} ({n_stages}-stage fit)"
    out = Path(out_path)
    text = fitted_yaml(result, name, source, out)
    result.spec(name, source)  # the file's content is a valid pantograph
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomic(out, text)
    except OSError as exc:
        raise ScenarioError(f"{out}: cannot write it ({exc.strerror or exc})") from None
    print(f"{name}: {n_stages} stages fitted to {len(curve.frequency_Hz)} frequencies ({what})")
    print(f"{'stage':>6}  {'mass [kg]':>11}  {'k [N/m]':>12}  {'c [N·s/m]':>11}")
    for s in result.stages:
        print(
            f"{s['label']:>6}  {s['mass_kg']:11.4g}  {s['stiffness_N_m']:12.5g}  "
            f"{s['damping_Ns_m']:11.4g}"
        )
    print(f"Q = {result.q_pct:.2f} % (eq. (5), {f0:g}-{f1:g} Hz); starts tried: {result.starts}")
    if result.at_bound:
        print(f"on a bound of the fit: {', '.join(result.at_bound)} (docs/pantograph.md)")
    print(f"wrote {out}")
    return 0
