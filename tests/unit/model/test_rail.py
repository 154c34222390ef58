"""The rigid-rail model (:mod:`ocl_sim.model.rail`) against beam theory.

Analytic references: the Euler–Bernoulli beam under its weight, simply supported on springs;
the natural frequencies of a beam on (nearly) rigid supports; the mass of rail and flanges;
the support layout rule. Cubic Hermite elements reproduce the static deflection of a uniform
load exactly at the nodes, so the static checks hold to solver rounding; the eigenvalues
converge as ``h⁴`` (Hermite cubics: error of ω² of order ``h⁴``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ocl_sim.model.model import GRAVITY_M_S2, contact_overlaps_m
from ocl_sim.model.rail import (
    RailProperties,
    RailSection,
    build_rail_model,
    generated_supports_m,
)
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.modes import line_modes

# 004 Table 1: E = 6.9e10 N/m², I = 4.24678e-6 m⁴, A = 2365e-6 m², rho = 3012.7 kg/m³
EI = 6.9e10 * 4.24678e-6
M_PER_M = 2365e-6 * 3012.7
K_SUPPORT = 4.0e5


def _props(**kw) -> RailProperties:
    base = dict(EI_Nm2=EI, mass_per_length_kg_m=M_PER_M, support_stiffness_N_m=K_SUPPORT)
    base.update(kw)
    return RailProperties(**base)


def _w_at(model, eq, x):
    w = model.wires[0]
    k = int(np.argmin(abs(w.x_m - x)))
    assert abs(w.x_m[k] - x) < 1e-9
    return eq.w_m[w.dof_w[k]]


@pytest.mark.parametrize("h", [0.5, 0.2])
def test_simply_supported_span_on_springs_sags_as_beam_theory(h):
    L = 10.0
    model = build_rail_model([RailSection("r", 0.0, L, (0.0, L))], _props(), max_element_length_m=h)
    eq = solve_equilibrium(model)
    q = M_PER_M * GRAVITY_M_S2
    expected_mid = -(5.0 * q * L**4 / (384.0 * EI) + q * L / 2.0 / K_SUPPORT)
    assert _w_at(model, eq, L / 2) == pytest.approx(expected_mid, rel=1e-9)
    assert _w_at(model, eq, 0.0) == pytest.approx(-q * L / 2.0 / K_SUPPORT, rel=1e-9)
    # the supports carry the weight
    assert eq.steady_arm_force_N.sum() == pytest.approx(q * L, rel=1e-9)


def test_flanges_add_their_mass_inertia_and_weight():
    sec = RailSection("r", 0.0, 30.0, (0.5, 10.5, 20.5, 29.5))
    bare = build_rail_model([sec], _props(), max_element_length_m=0.2)
    fl = build_rail_model(
        [sec],
        _props(flange_mass_kg=2.98, flange_inertia_kg_m2=2.35e-3, flange_distance_m=1.0),
        max_element_length_m=0.2,
    )
    w = fl.wires[0]
    ones = np.zeros(fl.n_dof)
    ones[w.dof_w] = 1.0
    # rigid translation: the rail's mass plus one flange per span (3 spans)
    assert ones @ (fl.M @ ones) == pytest.approx(M_PER_M * 30.0 + 3 * 2.98, rel=1e-12)
    dM = (fl.M - bare.M).diagonal() if fl.n_dof == bare.n_dof else None
    k = [int(np.argmin(abs(w.x_m - x))) for x in (1.5, 11.5, 21.5)]
    assert np.allclose(w.x_m[k], [1.5, 11.5, 21.5])
    if dM is not None:
        assert np.allclose(dM[w.dof_theta[k]], 2.35e-3)
        assert np.allclose(dM[w.dof_w[k]], 2.98)
    assert -fl.f_gravity_N.sum() == pytest.approx((M_PER_M * 30.0 + 3 * 2.98) * GRAVITY_M_S2)


def _periodic_rail(h: float, k: float, n_spans: int = 20, L: float = 10.0):
    x = tuple(float(v) for v in np.arange(n_spans + 1) * L)
    return build_rail_model(
        [RailSection("r", 0.0, n_spans * L, x)],
        _props(support_stiffness_N_m=k),
        max_element_length_m=h,
    )


def test_first_pass_band_lies_between_pinned_and_clamped_span_frequencies():
    """A continuous beam on rigid supports (Bloch): the first band runs from the pinned–pinned
    span frequency (λ = π) to the clamped–clamped one (λ = 4.730); near-rigid springs."""
    L, n = 10.0, 20
    model = _periodic_rail(0.25, 1e12, n, L)
    f = line_modes(model, n + 2).frequency_Hz

    def span_f(lam):
        return lam**2 / (2 * math.pi * L**2) * math.sqrt(EI / M_PER_M)

    band = f[:n]
    assert band[0] == pytest.approx(span_f(math.pi), rel=2e-3)
    assert band[-1] <= span_f(4.730041) * (1 + 1e-3)
    assert f[n] > span_f(4.730041)  # the gap after the band: n modes, one per span


def test_frequencies_converge_as_h4():
    errs = []
    ref = line_modes(_periodic_rail(0.05, K_SUPPORT, 6), 8).frequency_Hz
    for h in (1.0, 0.5, 0.25):
        f = line_modes(_periodic_rail(h, K_SUPPORT, 6), 8).frequency_Hz
        errs.append(np.max(abs(f - ref) / ref))
    # Hermite cubics: ω² error O(h⁴) — halving h divides it by about 16 (at least 8 here)
    assert errs[0] / errs[1] > 8.0 and errs[1] / errs[2] > 8.0
    assert errs[2] < 1e-5


def test_generated_supports_keep_the_nominal_span_from_the_joint_end():
    x = generated_supports_m(117.11, 507.61, 10.0, 0.5, from_end=False)
    assert x[0] == pytest.approx(117.61) and x[-1] == pytest.approx(507.11)
    spans = np.diff(x)
    assert np.allclose(spans[:-1], 10.0)
    assert 0.0 < spans[-1] <= 10.0
    y = generated_supports_m(0.0, 120.65, 8.0, 0.5, from_end=True)
    assert y[-1] == pytest.approx(120.15) and y[0] == pytest.approx(0.5)
    assert np.allclose(np.diff(y)[1:], 8.0)


def test_joint_ends_are_raised_and_both_rails_overlap():
    a = RailSection("a", 0.0, 40.0, (0.5, 10.5, 20.5, 30.5, 39.5), raised_ends=(False, True))
    b = RailSection("b", 36.5, 80.0, (37.0, 47.0, 57.0, 67.0, 79.5), raised_ends=(True, False))
    model = build_rail_model(
        [a, b], _props(ramp_length_m=1.0, ramp_rise_m=0.01), max_element_length_m=0.2
    )
    assert contact_overlaps_m(model) == [(36.5, 40.0)]
    w0 = model.stress_free_w_m
    ra, rb = model.wires
    assert w0[ra.dof_w[-1]] == pytest.approx(0.01) and w0[rb.dof_w[0]] == pytest.approx(0.01)
    k = int(np.argmin(abs(ra.x_m - 39.0)))
    assert w0[ra.dof_w[k]] == pytest.approx(0.0) and w0[ra.dof_theta[-1]] == pytest.approx(0.02)
    eq = solve_equilibrium(model)
    # the raised tip stays above the running height of the other rail next to it
    assert eq.w_m[ra.dof_w[-1]] > eq.w_m[rb.dof_w[int(np.argmin(abs(rb.x_m - 40.0)))]]
