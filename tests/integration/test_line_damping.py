"""A.2.1: the damping of the reference line is a damping rate of 0.1 % to 0.15 % — measured on
the assembled line's own modes, not on the Rayleigh formula."""

import numpy as np
import pytest
import scipy.sparse.linalg as sla

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.paths import scenarios_dir
from ocl_sim.run.prepare import prepare
from ocl_sim.solve.line_system import LineSystem
from ocl_sim.standards.reference_model import rayleigh_damping


@pytest.mark.parametrize("case", ["annexA_id1", "annexA_id3", "annexA_id5"])
def test_modal_damping_of_the_assembled_line_is_that_of_a21(case):
    sc = load_scenario(scenarios_dir() / f"{case}.yaml").scenario
    prep = prepare(sc)
    line = LineSystem.build(prep.equilibrium.model, prep.settings)
    K, M, C = line.K.tocsc(), line.M.tocsc(), line.C.tocsc()
    lam, phi = sla.eigsh(K, k=6, M=M, sigma=(2 * np.pi * 2.0) ** 2, which="LM")
    omega = np.sqrt(lam)
    zeta = np.einsum("ik,ik->k", phi, C @ phi) / (2 * omega * np.einsum("ik,ik->k", phi, M @ phi))
    assert np.all((omega / (2 * np.pi) > 1.0) & (omega / (2 * np.pi) < 3.0))
    lo, hi = rayleigh_damping().target_damping_ratio  # A.2.1: 0,1 % to 0,15 %
    if case == "annexA_id1":
        # AC simple: the messenger-support dampers (1000 N·s/m, Table A.1) add to the line's
        # own damping; the rate must not fall below A.2.1's.
        assert np.all(zeta >= lo), zeta
    else:
        assert np.all((zeta >= lo) & (zeta <= hi)), zeta
