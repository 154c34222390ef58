"""The strict base model of the scenario language.

Every model of the scenario language forbids unknown keys, is frozen once built and rejects
implicit type coercion from strings (``"55"`` is not a length). Models only describe; they never
compute (numerics live in ``ocl_sim.model`` and ``ocl_sim.solve``).
"""

from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field

#: A strictly positive finite float.
PositiveFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]
#: A finite float that is zero or positive.
NonNegativeFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]
#: Any finite float.
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]


def _integer_only(value: Any) -> Any:
    # ``Literal[1, 2]`` compares with ``==``, so ``true`` and ``1.0`` would pass as ``1``.
    if isinstance(value, (bool, float)):
        raise ValueError("expected the integer 1 or 2, not true/false or a decimal number")
    return value


#: One or two (wires, steady arms): an integer, never ``true`` or ``1.0``.
OneOrTwo = Annotated[Literal[1, 2], BeforeValidator(_integer_only)]


class StrictModel(BaseModel):
    """Base of every scenario-language model: unknown keys rejected, frozen, finite floats."""

    model_config = ConfigDict(
        extra="forbid",
        frozen=True,
        strict=True,
        allow_inf_nan=False,
        validate_default=True,
        use_attribute_docstrings=True,
        coerce_numbers_to_str=False,
    )
