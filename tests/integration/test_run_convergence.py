"""Convergence of the default settings (docs/dynamic.md, docs/validation.md): halving the
element length and the time step, doubling the contact stiffness and lengthening the Annex A
line by ten spans each change the clause-9 values by less than 2 % (issue 4 item 6, issue 5)."""

import pytest

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.paths import scenarios_dir
from ocl_sim.run.postprocess import postprocess
from ocl_sim.run.prepare import prepare, simulate_scenario

#: The discretisation criterion: relative change of every σ [-].
SIGMA_RTOL = 0.02
SIGMA_KEYS = ("std_N", "std_0_5_N", "std_5_20_N", "std_0_20_N")


def _results(scenario):
    prep = prepare(scenario)
    sim = simulate_scenario(prep)
    return postprocess(sim.series, scenario, prep.equilibrium.model, prep.plan)


def _scenario(name):
    return load_scenario(scenarios_dir() / f"{name}.yaml").scenario


def _with_solver(sc, **changes):
    return sc.model_copy(update={"solver": sc.solver.model_copy(update=changes)})


def _assert_sigmas_close(base, other):
    for b, h in zip(base, other, strict=True):
        for key in SIGMA_KEYS:
            assert abs(h[key] - b[key]) < SIGMA_RTOL * h[key], (b["index"], key, b[key], h[key])


@pytest.mark.slow
def test_halving_element_and_step_changes_sigma_by_less_than_2_percent():
    sc = _scenario("annexA_id1")
    fine = _with_solver(
        sc,
        element_length_m=sc.solver.element_length_m / 2,
        time_step_s=sc.solver.time_step_s / 2,
    )
    base, half = _results(sc), _results(fine)
    _assert_sigmas_close(base, half)
    for b, h in zip(base, half, strict=True):
        assert abs(h["mean_N"] - b["mean_N"]) < 0.5


@pytest.mark.slow
def test_default_contact_stiffness_is_converged():
    # The A.3 pantograph models have no contact compliance: the penalty spring must be stiff
    # enough that doubling it changes the clause-9 values by less than the discretisation
    # criterion (docs/validation.md, contact stiffness). annexA_id2 (320 km/h) is the case
    # most sensitive to it.
    sc = _scenario("annexA_id2")
    stiffer = _with_solver(sc, contact_stiffness_N_m=2.0 * sc.solver.contact_stiffness_N_m)
    base, stiff = _results(sc), _results(stiffer)
    _assert_sigmas_close(base, stiff)
    for b, h in zip(base, stiff, strict=True):
        assert abs(h["max_N"] - b["max_N"]) < SIGMA_RTOL * h["max_N"]
        assert abs(h["min_N"] - b["min_N"]) < SIGMA_RTOL * h["max_N"]


@pytest.mark.slow
def test_annex_a_line_is_long_enough():
    # Clause 8: the analysis section must not be influenced by start-up transients or end
    # effects. Ten more spans (a longer run-in and run-out) change the clause-9 values of the
    # stitched line — the one most sensitive to its run-in (docs/validation.md) — by less than
    # the discretisation criterion.
    sc = _scenario("annexA_id3")
    uniform = sc.catenary.uniform
    longer = sc.model_copy(
        update={
            "catenary": sc.catenary.model_copy(
                update={"uniform": uniform.model_copy(update={"n_spans": uniform.n_spans + 10})}
            )
        }
    )
    _assert_sigmas_close(_results(sc), _results(longer))
