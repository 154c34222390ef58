"""The pantographs of the rigid-conductor-rail study (shared/seeds/004_9c547ff346c76387.txt):
their natural frequencies against the source's Table 3, free and on a 50 kN/m contact spring on
a fixed point ("connected to the OCR with a contact stiffness of 50000 N/m"), and P2's
nonlinear elements as given in its Table 2."""

import pytest
import yaml
from builders import COMPONENTS

from ocl_sim.model.pantograph import natural_frequencies_Hz, pantograph_chain
from ocl_sim.spec.pantograph import PantographSpec

#: 004, Table 3: free f_r1..f_r3 and coupled f_p1..f_p3 [Hz], printed to 0.01 Hz ("---": none).
TABLE_3_HZ = {
    "ocr_p1": ((0.42, 5.69, 10.98), (3.15, 10.74, 14.03)),
    "ocr_p2": ((0.00, 5.65), (2.58, 15.37)),
    "ocr_p3": ((0.33, 6.57, 12.31), (3.85, 11.55, 14.98)),
}
#: The contact spring of Table 3's coupled frequencies [N/m].
CONTACT_STIFFNESS_N_M = 50_000.0
#: One unit of the table's last printed digit [Hz]. A value printed 5.69 lies within half a
#: unit of the exact one if the source rounded; its rounding convention is not stated, so every
#: value must agree within one unit, and within half a unit except where listed below.
PRINTED_UNIT_HZ = 0.01
#: Where our eigenvalue misses the printed value by more than half a unit (and less than one):
#: P1's third coupled frequency, 14.0245 Hz against 14.03 (0.04 %). The source computed its
#: frequencies in its own FE package (Ansys) from the data of its Table 2, which reproduce the
#: other 15 values at printed precision; a finding recorded here, not a tolerance widened.
LAST_DIGIT_DIFFERENCES = {("ocr_p1", "coupled", 2)}


def _spec(name: str) -> PantographSpec:
    text = (COMPONENTS / "pantographs" / f"{name}.yaml").read_text(encoding="utf-8")
    return PantographSpec.model_validate(yaml.safe_load(text))


@pytest.mark.parametrize("name", sorted(TABLE_3_HZ))
def test_natural_frequencies_are_those_of_table_3(name):
    free, coupled = TABLE_3_HZ[name]
    spec = _spec(name)
    ours = {
        "free": natural_frequencies_Hz(spec),
        "coupled": natural_frequencies_Hz(spec, contact_stiffness_N_m=CONTACT_STIFFNESS_N_M),
    }
    beyond_half_unit = set()
    for kind, printed in (("free", free), ("coupled", coupled)):
        assert len(ours[kind]) == len(printed)
        for i, (f, p) in enumerate(zip(ours[kind], printed, strict=True)):
            assert abs(f - p) <= PRINTED_UNIT_HZ, (kind, i, f, p)
            if abs(f - p) > PRINTED_UNIT_HZ / 2 + 1e-12:
                beyond_half_unit.add((name, kind, i))
    assert beyond_half_unit == {k for k in LAST_DIGIT_DIFFERENCES if k[0] == name}


@pytest.mark.parametrize("name", sorted(TABLE_3_HZ))
def test_the_head_is_named_as_the_source_names_it(name):
    assert _spec(name).stages[0].label == "m1 (pan-head)"


def test_p2_has_two_friction_saturations_and_a_bump_stop():
    chain = pantograph_chain(_spec("ocr_p2"))
    assert chain.friction_N.tolist() == [4.0, 3.0]  # Table 2: F_1 ±4 N, F_2 ±3 N
    (stop,) = chain.bump_stops
    assert (stop.gap_m, stop.stiffness_N_m) == (0.053, 1.0e6)  # d_s, k_s
