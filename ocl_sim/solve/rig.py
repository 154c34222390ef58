"""The pantograph alone on a test rig: its apparent mass ``m_app = F/a`` at the head (EN 50318:2018
/ IEC 63453, 6.3, eqs. (3)–(4)).

On the rig a sinusoidal force is applied centrally to the head of the pantograph, about the
mean contact force, and the head's acceleration is measured; the apparent mass is the ratio of
the fundamental harmonics of force and acceleration (6.3). Force and acceleration are taken in
the same direction, so a free mass ``m`` has ``m_app = m`` and a spring ``k`` to ground
``m_app = −k/ω²``. Complex amplitudes use ``x(t) = Re(X̂ e^{iωt})``.

* :func:`apparent_mass_linear`: closed form of the linear chain (head free, force at the head,
  the last stage on its roof connection), ``m_app = F/(−ω² X_0)`` with
  ``X = (K − ω² M + iωC)⁻¹ e_0 F``.
* :func:`apparent_mass_simulated`: the rig test in the time domain with all the chain's
  nonlinear elements (set-valued Coulomb friction, bump stops) resolved in each step as the
  dynamic solver does (:class:`~ocl_sim.solve.line_system.PantographStack`,
  :class:`~ocl_sim.solve.chain.ChainElements`), Newmark's average acceleration (HHT-α with
  α = 0, :class:`~ocl_sim.solve.settings.HHTCoefficients`).

Numerical error of the simulation (docs/pantograph.md)
------------------------------------------------------
For a linear chain Newmark's average-acceleration rule is the bilinear map
``s → (2/Δt)(z − 1)/(z + 1)``: its periodic response at ``ω`` is *exactly* the continuous one at
``ω_eff = (2/Δt) tan(ωΔt/2)``, so the simulated apparent mass is ``m_app(ω_eff)`` with
``ω_eff/ω − 1 = tan(π/N)/(π/N) − 1 ≈ (π/N)²/3`` for ``N`` steps per period (the scheme's
period error, ``(ωΔt)²/12``): 8.2e-5 for ``N = 200``. Sampled at the ``N`` step ends over
whole periods, the least-squares fundamental is the discrete Fourier coefficient, exact for a
periodic response (harmonics alias onto it only from orders ``N ± 1``). What remains is the
transient, bounded by the settling rule of :func:`settle_periods`.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ocl_sim.errors import SolverError
from ocl_sim.model.pantograph import (
    pantograph_chain,
    pantograph_matrices,
    static_displacements_m,
    uplift_force_for_mean,
)
from ocl_sim.solve.line_system import PantographStack
from ocl_sim.solve.settings import HHTCoefficients, PantographInput
from ocl_sim.solve.stepper import MAX_CHAIN_ITERATIONS
from ocl_sim.spec.pantograph import PantographSpec

__all__ = [
    "apparent_mass_linear",
    "apparent_mass_simulated",
    "fundamental_harmonic",
    "settle_periods",
]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


def apparent_mass_linear(
    M: ArrayLike, C: ArrayLike, K: ArrayLike, frequency_Hz: ArrayLike
) -> ComplexArray:
    """Apparent mass of the linear chain at the head (6.3, eq. (4)), closed form [kg].

    Parameters
    ----------
    M, C, K
        Chain matrices, DOF 0 the head (:func:`ocl_sim.model.pantograph.pantograph_matrices`).
    frequency_Hz
        Excitation frequencies ``f > 0`` [Hz].

    Returns
    -------
    ndarray of complex, the shape of ``frequency_Hz``
        ``m_app = F/(−ω² X_0)``, ``X = (K − ω² M + iωC)⁻¹ e_0 F``, ``ω = 2πf`` [kg].
    """
    M, C, K = (np.asarray(x, dtype=float) for x in (M, C, K))
    f = np.asarray(frequency_Hz, dtype=float)
    if np.any(~(f > 0.0)):
        raise ValueError("frequencies must be positive")
    e0 = np.zeros(M.shape[0])
    e0[0] = 1.0
    out = np.empty(f.shape, dtype=complex)
    for idx, fi in np.ndenumerate(f):
        w = 2.0 * np.pi * fi
        X = np.linalg.solve(K - w * w * M + 1j * w * C, e0)
        out[idx] = 1.0 / (-w * w * X[0])
    return out


def fundamental_harmonic(t_s: ArrayLike, x: ArrayLike, frequency_Hz: float) -> complex:
    """Fundamental harmonic ``X̂`` of a sampled signal by least squares (6.3).

    Fits ``x ≈ x₀ + Re(X̂ e^{iωt})`` (a constant and the cosine and sine at ``ω = 2πf``); over
    equally spaced samples covering whole periods it is the discrete Fourier coefficient.

    Parameters
    ----------
    t_s
        Sample times [s].
    x
        Samples.
    frequency_Hz
        ``f`` [Hz].

    Returns
    -------
    complex
        ``X̂`` (``x = c cos ωt + s sin ωt`` gives ``X̂ = c − i s``).
    """
    t = np.asarray(t_s, dtype=float)
    w = 2.0 * np.pi * frequency_Hz
    basis = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
    coef, *_ = np.linalg.lstsq(basis, np.asarray(x, dtype=float), rcond=None)
    return complex(coef[1], -coef[2])


def settle_periods(
    M: ArrayLike,
    C: ArrayLike,
    K: ArrayLike,
    frequency_Hz: float,
    steps_per_period: int,
    tolerance: float = 1e-6,
) -> int:
    """Periods until the linear chain's transient from rest has decayed (6.3: "steady state").

    Started at rest on its static working position, the chain's motion is the periodic
    response plus a transient ``Σ_j c_j e^{λ_j t}`` over its modes (``λ_j`` the eigenvalues of
    the first-order system, ``c_j`` from the initial state). In the Newmark scheme a mode decays
    by ``ρ_j = |(1 + λ_jΔt/2)/(1 − λ_jΔt/2)|`` per step; the settling time is the number of steps
    after which every mode's share of the head acceleration, ``|λ_j c_j| ρ_j^n``, is below
    ``tolerance`` times the periodic head acceleration. Modes with ``λ_j = 0`` (a free rigid
    body) carry no acceleration.

    Parameters
    ----------
    M, C, K
        Chain matrices (head DOF 0).
    frequency_Hz
        Excitation frequency [Hz].
    steps_per_period
        ``N``: ``Δt = 1/(N f)``.
    tolerance
        Allowed remaining transient, relative to the head acceleration amplitude [-].

    Returns
    -------
    int
        Whole periods (at least 1).

    Raises
    ------
    ValueError
        If a mode that the excitation reaches is undamped (or the chain is defective: a free
        mass without damping), so that no steady state follows from the linear part; pass
        ``periods_settle`` to :func:`apparent_mass_simulated` then.
    """
    M, C, K = (np.asarray(x, dtype=float) for x in (M, C, K))
    n = M.shape[0]
    w = 2.0 * np.pi * frequency_Hz
    dt = 1.0 / (steps_per_period * frequency_Hz)
    Minv = np.linalg.inv(M)
    S = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    lam, V = np.linalg.eig(S)
    if np.linalg.cond(V) > 1e10:
        raise ValueError("the chain has an undamped free mode; give periods_settle")
    e0 = np.zeros(n)
    e0[0] = 1.0
    # the rig's head load −A sin ωt = Re(iA e^{iωt}), per unit amplitude
    U = np.linalg.solve(K - w * w * M + 1j * w * C, 1j * e0)
    x0 = np.concatenate([U.real, (1j * w * U).real])  # periodic state at t = 0
    q = np.linalg.solve(V, -x0)
    share = np.abs(lam * V[n, :] * q) / (w * w * abs(U[0]))
    steps = 0.0
    for j in np.flatnonzero(share > tolerance):
        rho = abs((1.0 + 0.5 * lam[j] * dt) / (1.0 - 0.5 * lam[j] * dt))
        if not rho < 1.0 - 1e-12:
            raise ValueError("the excitation reaches an undamped mode; give periods_settle")
        steps = max(steps, math.log(share[j] / tolerance) / -math.log(rho))
    return max(1, math.ceil(steps / steps_per_period))


def apparent_mass_simulated(
    spec: PantographSpec,
    frequency_Hz: ArrayLike,
    mean_force_N: float,
    amplitude_N: float,
    *,
    periods_settle: int | None = None,
    periods_measure: int = 4,
    steps_per_period: int = 200,
    settle_tolerance: float = 1e-6,
    steady_tolerance: float = 1e-3,
    max_windows: int = 25,
) -> ComplexArray:
    """Apparent mass from a simulated rig test with all the chain's nonlinearities (6.3, eq. (4)).

    The head is loaded with the contact force ``F_m + A sin(2πft)`` (pressing it down), the
    lowest stage with the uplift ``F_u`` of :func:`~ocl_sim.model.pantograph.uplift_force_for_mean`;
    the motion starts at rest on the static working position, where the springs carry ``F_m``,
    the friction elements are unloaded and the bump stops open (their gaps are measured from
    it). The chain is integrated in its displacement from that position — the static loads
    cancel there — until steady state, and ``m_app = F̂/â`` from the fundamental harmonics of
    the contact force and the head acceleration (downwards) over the last ``periods_measure``
    whole periods.

    Parameters
    ----------
    spec
        The pantograph alone (no contact with a line; the rig holds the head).
    frequency_Hz
        Excitation frequencies [Hz].
    mean_force_N
        Mean contact force ``F_m`` at the maximum design speed [N] (6.3).
    amplitude_N
        Force amplitude ``A`` [N]; 6.3 NOTE 1:
        :meth:`~ocl_sim.standards.pantograph_validation.PantographValidation.amplitude_N`.
    periods_settle
        Periods before measuring; ``None``: :func:`settle_periods` of the linear chain with
        ``settle_tolerance``.
    periods_measure
        Whole periods of each measuring window.
    steps_per_period
        ``N``; the frequency warp of the scheme is ``≈ (π/N)²/3`` (module docstring).
    settle_tolerance
        See :func:`settle_periods`.
    steady_tolerance
        With friction or bump stops: windows are measured until two consecutive ones agree
        within this relative difference (at most ``max_windows``); a linear chain is steady
        after the settling of :func:`settle_periods` and is measured once.
    max_windows
        Measuring windows allowed before :class:`~ocl_sim.errors.SolverError`.

    Returns
    -------
    ndarray of complex, the shape of ``frequency_Hz``
        ``m_app`` [kg].
    """
    if steps_per_period < 8 or periods_measure < 1:
        raise ValueError("need steps_per_period >= 8 and periods_measure >= 1")
    if not amplitude_N > 0.0:
        raise ValueError("the amplitude must be positive")
    M, C, K = pantograph_matrices(spec)
    chain = pantograph_chain(spec)
    # The static working position exists (raises otherwise); the state is measured from it.
    static_displacements_m(spec, uplift_force_for_mean(spec, mean_force_N), mean_force_N)
    f = np.asarray(frequency_Hz, dtype=float)
    if np.any(~(f > 0.0)):
        raise ValueError("frequencies must be positive")
    out = np.empty(f.shape, dtype=complex)
    for idx, fi in np.ndenumerate(f):
        settle = periods_settle
        if settle is None:
            settle = settle_periods(M, C, K, fi, steps_per_period, settle_tolerance)
        out[idx] = _rig_run(
            M, C, K, chain, fi, amplitude_N, settle, periods_measure, steps_per_period,
            steady_tolerance, max_windows,
        )  # fmt: skip
    return out


class _Chain:
    """The small chain under Newmark's average acceleration, one step at a time."""

    def __init__(self, M, C, K, chain, dt: float) -> None:
        stack = PantographStack(
            [
                PantographInput(
                    name=chain.name, M=M, C=C, K=K, static_force_N=0.0, x0_m=0.0,
                    bump_stops=chain.bump_stops, friction_N=chain.friction_N,
                )
            ]
        )  # fmt: skip
        self.coef = HHTCoefficients.hht(dt, 0.0)
        self.M, self.C = M, C
        self.Ap = self.coef.effective(M, C, K)
        self.Ap_inv = np.linalg.inv(self.Ap)
        self.elements = None if stack.elements.empty else stack.elements
        self.no_heads = np.zeros((M.shape[0], 0))
        n = M.shape[0]
        self.z, self.v, self.a = np.zeros(n), np.zeros(n), np.zeros(n)

    def step(self, load: FloatArray) -> None:
        """From the end of one step to the next under the load ``load`` at its end."""
        c = self.coef
        z, v, a = self.z, self.v, self.a
        pC = c.d0 * z - c.d1 * v - c.d2 * a
        rhs = self.M @ (c.c0 * z + c.c1 * v + c.c2 * a) + self.C @ pC + load
        if self.elements is None:
            z_new = self.Ap_inv @ rhs
        else:
            z_new = self._with_elements(rhs, pC)
        a_new = c.c0 * (z_new - z) - c.c1 * v - c.c2 * a
        self.v = v + c.dt * ((1.0 - c.gamma) * a + c.gamma * a_new)
        self.a, self.z = a_new, z_new

    def _with_elements(self, rhs: FloatArray, pC: FloatArray) -> FloatArray:
        """The end-of-step displacement with the elements' state iterated to consistency, as
        in :func:`ocl_sim.solve.stepper._chain_step` (no contact forces: the rig holds the head
        by a prescribed force)."""
        chain, d0 = self.elements, self.coef.d0
        for _ in range(MAX_CHAIN_ITERATIONS):
            z0, _, f0, _ = chain.affine(self.Ap, rhs, pC / d0, self.no_heads, 1.0)
            if chain.update(z0, d0 * z0 - pC, f0):
                return z0
        raise SolverError(
            "the state of the pantograph's bump stops / friction elements did not settle "
            "within a time step on the rig; increase steps_per_period"
        )


def _rig_run(M, C, K, chain, f_Hz, A_N, settle, measure, N, steady_tol, max_windows) -> complex:
    """One frequency of the rig test: ``m_app`` [kg]."""
    dt = 1.0 / (N * f_Hz)
    sim = _Chain(M, C, K, chain, dt)
    w = 2.0 * np.pi * f_Hz
    load = np.zeros(M.shape[0])
    step = 0

    def run(n_steps: int) -> tuple[FloatArray, FloatArray, FloatArray]:
        nonlocal step
        t = (step + 1 + np.arange(n_steps)) * dt
        force = A_N * np.sin(w * t)  # contact force minus F_m, pressing the head down
        acc = np.empty(n_steps)
        for k in range(n_steps):
            load[0] = -force[k]
            sim.step(load)
            acc[k] = -sim.a[0]  # head acceleration downwards
        step += n_steps
        return t, force, acc

    run(settle * N)
    previous = None
    for _ in range(max_windows):
        t, force, acc = run(measure * N)
        m = fundamental_harmonic(t, force, f_Hz) / fundamental_harmonic(t, acc, f_Hz)
        if sim.elements is None:
            return m
        if previous is not None and abs(m - previous) <= steady_tol * abs(m):
            return m
        previous = m
    raise SolverError(
        f"the rig test at {f_Hz:g} Hz did not reach a periodic steady state within "
        f"{max_windows} windows of {measure} periods"
    )
