"""The value types and the base model of the results contract (``summary.json``,
docs/results.md): numbers that are ``null`` where not finite, counts, indices, hashes, and
:class:`ContractModel` (unknown keys refused, strict types, frozen)."""

import math
from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field


def _finite_or_none(value: Any) -> Any:
    return None if isinstance(value, float) and not math.isfinite(value) else value


def is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


#: A computed value: a number, or ``null`` where it is not finite.
Number = Annotated[float | None, BeforeValidator(_finite_or_none)]
#: A finite number (the scenario's inputs).
Finite = Annotated[float, Field(allow_inf_nan=False)]
Count = Annotated[int, Field(ge=0)]
Index = Annotated[int, Field(ge=1)]
Sha256 = Annotated[str, Field(pattern=r"^[0-9a-f]{64}$")]
#: By the checks; ``"none"`` without; ``"untrustworthy"``: the sanity check failed, checks void.
Verdict = Literal["pass", "fail", "none", "untrustworthy"]
#: The dynamic target of the run (scenario ``validation.dynamic.kind``).
Target = Literal["acceptance", "reference_model", "line_test", "none"]


def optional_field(**constraints: Any) -> Any:
    """A key that may be absent (and is then derived, or left out): no default in the schema."""
    return Field(None, json_schema_extra=lambda schema: schema.pop("default", None), **constraints)


CONTRACT_CONFIG = ConfigDict(
    extra="forbid", frozen=True, strict=True, use_attribute_docstrings=True
)


class ContractModel(BaseModel):
    """Base of every model of the contract: extra keys forbidden, strict types, frozen."""

    model_config = CONTRACT_CONFIG
