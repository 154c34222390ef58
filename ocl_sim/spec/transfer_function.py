"""Transfer-function pantographs (EN 50318:2018, 6.2.4): poles and zeros of the head's receptance.

6.2.4 asks for "an analytical definition of the Laplace transform function, e.g. zeros and poles
… between the vertical displacement of the contact point and the contact force". The function
given here is the *receptance* of the pantograph at its contact point,

    H(s) = Z(s) / P(s) = (1 / m_head) · Π (s − zᵢ) / Π (s − pⱼ)   [m/N],

the head's upward displacement ``Z`` per upward force ``P`` applied at the head (the contact force
of the wire acts as ``P = −F_c``; the static force is applied separately), ``s`` in rad/s. The gain
is given as the mass the head presents at high frequency, ``H(s) → 1/(m_head s²)``: a pantograph
whose contact strip has a mass has exactly two more poles than zeros (3.17: the apparent mass
``1/(s² H)`` tends to that mass). Each root is a complex-conjugate pair, by its undamped natural
frequency and damping ratio (``s = −ζω ± iω√(1 − ζ²)``, ``ω = 2π f``), or one real root.

What is checked here (a located input error each; no root is computed — every root is read off
its own fields):

* *proper with a head mass*: two more poles than zeros (a pair counts two);
* *stable*: poles in the open left half-plane (pairs with ``ζ > 0``, real poles below 0); one
  simple pole at ``s = 0`` is allowed — a raising device of constant force without a roof spring
  (Table B.45: ``k₁ = 0``), whose static position the solver fixes at the working height;
* *passive at the contact point*: no zero in the right half-plane and none at ``s = 0`` (a
  driving-point receptance is minimum phase; ``H(0) = 0`` would be an infinitely stiff head);
* zeros distinct (the solver realises the remainder of ``1/H`` by partial fractions over them).
"""

from typing import Annotated

from pydantic import Field, model_validator

from ocl_sim.spec.base import FiniteFloat, PositiveFloat, StrictModel

__all__ = ["RootSpec", "TransferFunctionSpec", "root_count"]


class RootSpec(StrictModel):
    """One root of the receptance's numerator or denominator.

    Either a complex-conjugate pair (``frequency_Hz`` and ``damping_ratio``) or one real root
    (``real_per_s``).
    """

    frequency_Hz: PositiveFloat | None = None
    """Undamped natural frequency ``ω/(2π)`` of a complex-conjugate pair [Hz]."""
    damping_ratio: Annotated[float, Field(ge=0.0, lt=1.0, allow_inf_nan=False)] | None = None
    """Damping ratio ``ζ`` of the pair (``0 ≤ ζ < 1``; ``ζ ≥ 1`` is two real roots) [-]."""
    real_per_s: FiniteFloat | None = None
    """A real root ``s = σ`` [1/s] (``−σ`` is the inverse of its time constant)."""

    @model_validator(mode="after")
    def _one_form(self) -> "RootSpec":
        pair = self.frequency_Hz is not None or self.damping_ratio is not None
        if pair and self.real_per_s is not None:
            raise ValueError(
                "give a pair (frequency_Hz, damping_ratio) or a real root (real_per_s), not both"
            )
        if pair and (self.frequency_Hz is None or self.damping_ratio is None):
            raise ValueError("a complex-conjugate pair needs both frequency_Hz and damping_ratio")
        if not pair and self.real_per_s is None:
            raise ValueError(
                "expected a pair (frequency_Hz, damping_ratio) or a real root (real_per_s)"
            )
        return self

    @property
    def is_pair(self) -> bool:
        """Whether this is a complex-conjugate pair (two roots)."""
        return self.frequency_Hz is not None


def root_count(roots: list[RootSpec]) -> int:
    """Number of roots, a pair counting two [-]."""
    return sum(2 if r.is_pair else 1 for r in roots)


class TransferFunctionSpec(StrictModel):
    """The receptance ``H(s) = (1/m_head) Π(s − zᵢ)/Π(s − pⱼ)`` of a pantograph (6.2.4)."""

    head_mass_kg: PositiveFloat
    """The mass the head presents at high frequency, ``H(s) → 1/(m_head s²)`` [kg]."""
    poles: Annotated[list[RootSpec], Field(min_length=1, max_length=40)]
    """The roots of the denominator: the pantograph's free modes (head free)."""
    zeros: Annotated[list[RootSpec], Field(max_length=40)] = []
    """The roots of the numerator: the modes with the contact point held (anti-resonances)."""

    @model_validator(mode="after")
    def _realisable(self) -> "TransferFunctionSpec":
        n_p, n_z = root_count(self.poles), root_count(self.zeros)
        if n_p != n_z + 2:
            kind = "improper or without a head mass" if n_p < n_z + 2 else "not a receptance"
            raise ValueError(
                f"{n_p} poles and {n_z} zeros: {kind}; the receptance of a pantograph with a "
                "head mass has exactly two more poles than zeros (H → 1/(m_head s²), 6.2.4)"
            )
        for i, p in enumerate(self.poles):
            if p.is_pair and p.damping_ratio == 0.0:
                raise ValueError(
                    f"poles[{i}]: an undamped pair lies on the imaginary axis; a transfer-function "
                    "pantograph must be stable (damping_ratio > 0)"
                )
            if not p.is_pair and p.real_per_s > 0.0:
                raise ValueError(
                    f"poles[{i}]: real_per_s = {p.real_per_s:g} lies in the right half-plane "
                    "(unstable); expected a negative value (or 0 once: no roof spring)"
                )
        if sum(1 for p in self.poles if not p.is_pair and p.real_per_s == 0.0) > 1:
            raise ValueError(
                "more than one pole at s = 0 (a free drift of the pantograph): unstable; at "
                "most one (a raising device without a roof spring)"
            )
        for i, z in enumerate(self.zeros):
            if not z.is_pair and z.real_per_s >= 0.0:
                raise ValueError(
                    f"zeros[{i}]: real_per_s = {z.real_per_s:g}; the receptance at the contact "
                    "point has no zero in the right half-plane or at s = 0 (expected < 0)"
                )
        keys = [(z.frequency_Hz, z.damping_ratio, z.real_per_s) for z in self.zeros]
        if len(set(keys)) != len(keys):
            raise ValueError(
                "repeated zeros: the zeros of a transfer-function pantograph must differ"
            )
        return self
