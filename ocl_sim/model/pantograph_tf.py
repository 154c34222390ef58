"""Transfer-function pantographs (EN 50318:2018, 6.2.4) as matrices the dynamic solver takes.

The pantograph is given by its receptance at the contact point,
``H(s) = Z/P = (1/m) Π(s − zᵢ)/Π(s − pⱼ)`` (:mod:`ocl_sim.spec.transfer_function`), two more
poles than zeros. Its inverse, the dynamic stiffness, splits into the head's mass, a damper, a
spring and a strictly proper remainder whose poles are the zeros of ``H``:

    1/H(s) = m s² + c s + k + Σᵢ ρᵢ / (s − zᵢ),   ρᵢ = m Π_j (zᵢ − pⱼ) / Π_{k≠i} (zᵢ − zₖ),

(polynomial division of ``m Π(s − pⱼ)`` by ``Π(s − zᵢ)``: the quotient ``m (s² + q₁ s + q₀)``
with ``q₁ = Σz − Σp``, ``q₀ = e₂(p) − e₂(z) + q₁ Σz``, ``e₂`` the second elementary symmetric
function; the remainder by its residues). Realised with the head displacement ``z`` and one
first-order state ``yᵢ`` per zero (a complex pair as two real states ``(Re, Im)``):

    m z̈ + c ż + k z + Σᵢ (ρᵢ/μᵢ) yᵢ = P,        ẏᵢ = zᵢ yᵢ + μᵢ z,

``μᵢ = |zᵢ|`` scaling each state to the head displacement's size. In the solver's second-order
form ``M q̈ + C q̇ + K q = f`` with ``q = [z, y]`` the state rows have no mass and a unit
"damping": ``M = diag(m, 0, …)``, ``C = diag(c, 1, …)``, ``K = [[k, ρ/μ], [−μ, −A]]``. Newmark's
average acceleration integrates such a row exactly as the trapezoidal rule (``y₁ = y₀ +
Δt (ẏ₀ + ẏ₁)/2``, the acceleration of ``y`` never entering ``y`` or ``ẏ``), and on the chain's
second-order rows it is the trapezoidal rule too; the trapezoidal rule maps any realisation of
one transfer function to the same discrete one (Tustin), so a transfer function built from a
lumped chain gives the chain's ``ocl run`` result to round-off. At rest (``z = 0``, ``y = 0``)
both rows hold with the static force, the solver's start. The matrices are not symmetric; the
solver's pantograph system is small, dense and solved as such.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import linalg

from ocl_sim.spec.transfer_function import RootSpec, TransferFunctionSpec

__all__ = [
    "apparent_mass_tf",
    "natural_frequencies_tf_Hz",
    "receptance",
    "roots",
    "transfer_function_dof_count",
    "transfer_function_matrices",
    "transfer_function_of_chain",
]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


def roots(spec_roots: list[RootSpec]) -> ComplexArray:
    """The roots as complex numbers, a pair as ``−ζω ± iω√(1 − ζ²)`` (``ω = 2πf``) [rad/s]."""
    out: list[complex] = []
    for r in spec_roots:
        if r.is_pair:
            w = 2.0 * np.pi * r.frequency_Hz
            re, im = -r.damping_ratio * w, w * np.sqrt(1.0 - r.damping_ratio**2)
            out += [complex(re, im), complex(re, -im)]
        else:
            out.append(complex(r.real_per_s, 0.0))
    return np.array(out, dtype=complex)


def transfer_function_dof_count(tf: TransferFunctionSpec) -> int:
    """States of the realisation: the head and one per zero [-]."""
    return 1 + roots(tf.zeros).size


def receptance(tf: TransferFunctionSpec, s: ArrayLike) -> ComplexArray:
    """``H(s) = (1/m) Π(s − zᵢ)/Π(s − pⱼ)`` [m/N] at the complex frequencies ``s`` [rad/s]."""
    s = np.asarray(s, dtype=complex)
    z, p = roots(tf.zeros), roots(tf.poles)
    num = np.prod(s[..., None] - z, axis=-1) if z.size else np.ones_like(s)
    return num / np.prod(s[..., None] - p, axis=-1) / tf.head_mass_kg


def apparent_mass_tf(tf: TransferFunctionSpec, frequency_Hz: ArrayLike) -> ComplexArray:
    """Apparent mass ``m_app = F/a = 1/(s² H(s))`` at ``s = 2πif`` (3.17, 6.3 eq. (4)) [kg]."""
    f = np.asarray(frequency_Hz, dtype=float)
    if np.any(~(f > 0.0)):
        raise ValueError("frequencies must be positive")
    s = 2j * np.pi * f
    return 1.0 / (s * s * receptance(tf, s))


def _e2(r: ComplexArray) -> complex:
    """Second elementary symmetric function ``Σ_{i<j} rᵢ rⱼ``."""
    total = r.sum()
    return complex(0.5 * (total * total - (r * r).sum()))


def transfer_function_matrices(
    tf: TransferFunctionSpec,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``M, C, K`` of the realisation (module docstring), DOF 0 the head.

    Returns
    -------
    M, C, K : ndarray, shape (1 + n_z, 1 + n_z)
        Not symmetric; ``P`` acts on DOF 0 (the static force and the contact force).
    """
    m = tf.head_mass_kg
    z, p = roots(tf.zeros), roots(tf.poles)
    q1 = z.sum() - p.sum()
    q0 = _e2(p) - _e2(z) + q1 * z.sum()
    n = 1 + z.size
    M, C, K = np.zeros((n, n)), np.eye(n), np.zeros((n, n))
    M[0, 0] = m
    C[0, 0] = m * q1.real
    K[0, 0] = m * q0.real
    i, row = 0, 1
    zeros = list(z)
    while i < len(zeros):
        zi = zeros[i]
        rho = m * np.prod(zi - p) / np.prod([zi - zk for k, zk in enumerate(zeros) if k != i])
        mu = abs(zi)
        if zi.imag == 0.0:  # a real zero: ẏ = σ y + μ z, force (ρ/μ) y
            K[row, row] = -zi.real
            K[row, 0] = -mu
            K[0, row] = rho.real / mu
            i, row = i + 1, row + 1
            continue
        # a pair (listed with +ω first): y = y_r + i y_i, ẏ = ζ y + μ z, force 2 Re(ρ y)/μ
        sig, om = zi.real, zi.imag
        K[row : row + 2, row : row + 2] = [[-sig, om], [-om, -sig]]
        K[row, 0] = -mu
        K[0, row], K[0, row + 1] = 2.0 * rho.real / mu, -2.0 * rho.imag / mu
        i, row = i + 2, row + 2
    return M, C, K


def natural_frequencies_tf_Hz(
    tf: TransferFunctionSpec, contact_stiffness_N_m: float | None = None
) -> FloatArray:
    """Natural frequencies ``|p|/(2π)`` of the oscillatory poles, ascending [Hz].

    ``contact_stiffness_N_m`` given: the poles of the head on that spring, the roots of
    ``Π(s − pⱼ) + k_c Π(s − zᵢ)/m`` (``1/H + k_c = 0``). Real (overdamped) poles are left out.
    """
    z, p = roots(tf.zeros), roots(tf.poles)
    if contact_stiffness_N_m is not None:
        if contact_stiffness_N_m < 0.0:
            raise ValueError("contact stiffness must be non-negative")
        den = np.poly(p)
        num = np.poly(z) * contact_stiffness_N_m / tf.head_mass_kg
        den[2:] += num
        p = np.roots(den.real)
    osc = p[np.abs(p.imag) > 1e-9 * np.maximum(1.0, np.abs(p))]
    return np.sort(np.abs(osc[osc.imag > 0.0])) / (2.0 * np.pi)


def _as_roots(values: ComplexArray) -> list[RootSpec]:
    """Complex roots (conjugates closed under) as root specs, pairs by ``(f, ζ)``."""
    out: list[RootSpec] = []
    for r in sorted(values, key=lambda x: (abs(x), x.imag)):
        if r.imag < 0.0:
            continue
        if r.imag > 0.0:
            w = abs(r)
            out.append(
                RootSpec(frequency_Hz=float(w / (2 * np.pi)), damping_ratio=float(-r.real / w))
            )
        else:
            out.append(RootSpec(real_per_s=float(r.real)))
    return out


def transfer_function_of_chain(
    M: ArrayLike, C: ArrayLike, K: ArrayLike, *, tolerance: float = 1e-9
) -> TransferFunctionSpec:
    """The receptance of a linear chain at DOF 0 as poles and zeros (6.2.4).

    Poles: the eigenvalues of the free chain's first-order form; zeros: those of the chain with
    DOF 0 held (rows and columns 0 removed); ``m`` its mass ``M₀₀`` (``H → 1/(M₀₀ s²)``).

    Parameters
    ----------
    M, C, K
        Chain matrices (:func:`ocl_sim.model.pantograph.pantograph_matrices`), ``M`` diagonal.
    tolerance
        Imaginary parts below ``tolerance·|λ|`` are taken as real roots [-].
    """
    M, C, K = (np.asarray(x, dtype=float) for x in (M, C, K))

    def eig(Mx, Cx, Kx) -> ComplexArray:
        n = Mx.shape[0]
        if n == 0:
            return np.zeros(0, dtype=complex)
        Minv = np.linalg.inv(Mx)
        S = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ Kx, -Minv @ Cx]])
        lam = linalg.eigvals(S)
        small = np.abs(lam.imag) <= tolerance * np.maximum(np.abs(lam), 1.0)
        lam = np.where(small, lam.real + 0j, lam)
        lam = np.where(np.abs(lam) <= tolerance, 0j, lam)
        return lam

    return TransferFunctionSpec(
        head_mass_kg=float(M[0, 0]),
        poles=_as_roots(eig(M, C, K)),
        zeros=_as_roots(eig(M[1:, 1:], C[1:, 1:], K[1:, 1:])),
    )
