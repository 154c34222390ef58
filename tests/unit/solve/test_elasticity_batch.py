"""Many contact responses in one solve give the uplift of one at a time."""

import numpy as np
from builders import simple_line

from ocl_sim.solve.elasticity import PerturbationSolver
from ocl_sim.solve.equilibrium import solve_equilibrium


def test_batched_responses_are_the_single_ones():
    eq = solve_equilibrium(simple_line(5))
    solver = PerturbationSolver(eq.model, eq.dropper_reference_tension_N)
    contacts = [(0, x) for x in np.linspace(110.0, 165.0, 23)]
    Y = solver.contact_responses(contacts, chunk=5)
    for j, (wire, x) in enumerate(contacts):
        one = solver.solve(solver.contact_vector(wire, x))
        # the same triangular solves, several right-hand sides at once: round-off only
        np.testing.assert_allclose(Y[:, j], one, rtol=1e-12, atol=1e-12 * np.abs(one).max())
        alone = solver.uplift([(wire, x)], force_N=200.0)
        batched = solver.uplift([(wire, x)], force_N=200.0, responses=Y[:, j : j + 1])
        assert np.isclose(batched.elasticity_mm_N, alone.elasticity_mm_N, rtol=1e-12, atol=0)
