"""Transfer-function pantographs (6.2.4; ocl_sim/spec/transfer_function.py,
ocl_sim/model/pantograph_tf.py): the receptance of poles and zeros against the chain it was
computed from, the solver's realisation against the transfer function, and bad transfer
functions refused with a located line."""

import math

import numpy as np
import pytest
import yaml
from builders import chain_apparent_mass, located_errors

from ocl_sim.model.pantograph import (
    natural_frequencies_Hz,
    pantograph_dof_count,
    pantograph_matrices,
)
from ocl_sim.model.pantograph_tf import (
    apparent_mass_tf,
    natural_frequencies_tf_Hz,
    roots,
    transfer_function_matrices,
    transfer_function_of_chain,
)
from ocl_sim.paths import scenarios_dir
from ocl_sim.run.pantograph import load_pantograph
from ocl_sim.solve.rig import apparent_mass_linear
from ocl_sim.spec.pantograph import PantographSpec
from ocl_sim.spec.transfer_function import TransferFunctionSpec

PANTOS = scenarios_dir() / "components" / "pantographs"
LINEAR = ["annexA_ac", "annexA_dc", "annexB1", "annexB2", "ocr_p1", "ocr_p3"]
F_HZ = np.geomspace(0.1, 40.0, 120)
# the roots come from eigenvalue problems of condition ~1e3-1e5 (spread of the chain's
# frequencies and masses): relative errors ~cond·eps ≈ 1e-11 in the receptance
RTOL = 1e-9


def _spec(name: str) -> PantographSpec:
    return PantographSpec.model_validate(yaml.safe_load((PANTOS / f"{name}.yaml").read_text()))


@pytest.mark.parametrize("name", LINEAR)
def test_poles_and_zeros_of_a_chain_give_its_apparent_mass(name):
    spec = _spec(name)
    tf = transfer_function_of_chain(*pantograph_matrices(spec))
    stages = [s.model_dump() for s in spec.stages]
    expected = chain_apparent_mass(stages, F_HZ)  # from the equations of motion, in builders
    assert apparent_mass_tf(tf, F_HZ) == pytest.approx(expected, rel=RTOL)
    assert tf.head_mass_kg == spec.stages[0].mass_kg
    n = len(spec.stages)
    assert len(roots(tf.poles)) == 2 * n and len(roots(tf.zeros)) == 2 * n - 2


@pytest.mark.parametrize("name", LINEAR)
def test_the_solvers_realisation_has_the_transfer_functions_response(name):
    tf = transfer_function_of_chain(*pantograph_matrices(_spec(name)))
    M, C, K = transfer_function_matrices(tf)
    assert M.shape == (1 + 2 * (len(_spec(name).stages) - 1),) * 2
    assert np.count_nonzero(M) == 1 and M[0, 0] == tf.head_mass_kg  # only the head has mass
    assert apparent_mass_linear(M, C, K, F_HZ) == pytest.approx(
        apparent_mass_tf(tf, F_HZ), rel=RTOL
    )
    assert pantograph_dof_count(PantographSpec(name="x", transfer_function=tf)) == M.shape[0]


def test_real_roots_and_a_pole_at_the_origin_are_realised():
    # H = (s + 2)(s + 4) / (m s (s + 3)(s² + 2ζω s + ω²)): a floating raising device (pole at 0)
    tf = TransferFunctionSpec.model_validate(
        {
            "head_mass_kg": 8.0,
            "poles": [
                {"real_per_s": 0.0},
                {"real_per_s": -3.0},
                {"frequency_Hz": 5.0, "damping_ratio": 0.1},
            ],
            "zeros": [{"real_per_s": -2.0}, {"real_per_s": -4.0}],
        }
    )
    w = 2 * math.pi * 5.0
    s = 2j * np.pi * F_HZ
    H = (s + 2) * (s + 4) / (8.0 * s * (s + 3) * (s * s + 2 * 0.1 * w * s + w * w))
    assert apparent_mass_tf(tf, F_HZ) == pytest.approx(1 / (s * s * H), rel=1e-12)
    assert apparent_mass_linear(*transfer_function_matrices(tf), F_HZ) == pytest.approx(
        1 / (s * s * H), rel=1e-12
    )
    # at high frequency the head's mass alone: m_app → m_head
    assert abs(apparent_mass_tf(tf, [1e5])[0]) == pytest.approx(8.0, rel=1e-6)


@pytest.mark.parametrize("kc", [5e4, 1e6])
def test_natural_frequencies_on_a_contact_spring_are_the_chains_damped_ones(kc):
    spec = _spec("annexA_ac")
    M, C, K = pantograph_matrices(spec)
    K = K.copy()
    K[0, 0] += kc
    n = M.shape[0]
    S = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    lam = np.linalg.eigvals(S)
    expected = np.sort(np.abs(lam[lam.imag > 0])) / (2 * np.pi)
    tf = transfer_function_of_chain(*pantograph_matrices(spec))
    assert natural_frequencies_tf_Hz(tf, kc) == pytest.approx(expected, rel=1e-8)
    tf_spec = PantographSpec(name="AC", transfer_function=tf)
    assert natural_frequencies_Hz(tf_spec, kc) == pytest.approx(expected, rel=1e-8)


BAD = {
    "improper": (
        {
            "head_mass_kg": 7.5,
            "poles": [{"frequency_Hz": 5, "damping_ratio": 0.1}],
            "zeros": [{"real_per_s": -1.0}],
        },
        "2 poles and 1 zeros: improper",
    ),
    "too many poles": (
        {
            "head_mass_kg": 7.5,
            "poles": [{"frequency_Hz": 5, "damping_ratio": 0.1}, {"real_per_s": -1.0}],
        },
        "3 poles and 0 zeros: not a receptance",
    ),
    "unstable real pole": (
        {
            "head_mass_kg": 7.5,
            "poles": [{"frequency_Hz": 5, "damping_ratio": 0.1}, {"real_per_s": 2.0}],
            "zeros": [{"real_per_s": -1.0}],
        },
        "poles[1]: real_per_s = 2 lies in the right half-plane",
    ),
    "undamped pole pair": (
        {"head_mass_kg": 7.5, "poles": [{"frequency_Hz": 5, "damping_ratio": 0.0}]},
        "poles[0]: an undamped pair",
    ),
    "two poles at the origin": (
        {"head_mass_kg": 7.5, "poles": [{"real_per_s": 0.0}, {"real_per_s": 0.0}]},
        "more than one pole at s = 0",
    ),
    "zero in the right half-plane": (
        {
            "head_mass_kg": 7.5,
            "poles": [{"frequency_Hz": 5, "damping_ratio": 0.1}, {"real_per_s": -2.0}],
            "zeros": [{"real_per_s": 1.0}],
        },
        "zeros[0]: real_per_s = 1; the receptance at the contact point has no zero",
    ),
    "repeated zeros": (
        {
            "head_mass_kg": 7.5,
            "poles": [
                {"frequency_Hz": 5, "damping_ratio": 0.1},
                {"frequency_Hz": 9, "damping_ratio": 0.1},
            ],
            "zeros": [{"real_per_s": -1.0}, {"real_per_s": -1.0}],
        },
        "repeated zeros",
    ),
    "pair and real root in one": (
        {
            "head_mass_kg": 7.5,
            "poles": [{"frequency_Hz": 5, "damping_ratio": 0.1, "real_per_s": -1.0}],
        },
        "not both",
    ),
    "overdamped pair": (
        {"head_mass_kg": 7.5, "poles": [{"frequency_Hz": 5, "damping_ratio": 1.2}]},
        "less than 1",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_transfer_function_is_a_located_input_error(tmp_path, case):
    tf, message = BAD[case]
    path = tmp_path / "tf.yaml"
    path.write_text(
        yaml.safe_dump({"name": "bad", "transfer_function": tf}, sort_keys=False),
        encoding="utf-8",
    )
    [line] = located_errors(load_pantograph, path)
    assert line["file"].endswith("tf.yaml")
    assert line["path"].startswith("transfer_function")
    assert message in line["msg"]


@pytest.mark.parametrize(
    "data",
    [
        {"name": "none"},
        {
            "name": "both",
            "stages": [{"mass_kg": 1, "stiffness_N_m": 1, "damping_Ns_m": 1}],
            "transfer_function": BAD["undamped pole pair"][0]
            | {"poles": [{"frequency_Hz": 5, "damping_ratio": 0.1}]},
        },
    ],
)
def test_a_pantograph_is_a_chain_or_a_transfer_function(tmp_path, data):
    path = tmp_path / "p.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    [line] = located_errors(load_pantograph, path)
    assert "exactly one of stages" in line["msg"]
