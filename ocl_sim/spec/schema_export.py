"""Export the JSON Schemas (``ocl schema``): the scenario language and ``summary.json``."""

import json
from pathlib import Path

from pydantic import BaseModel

from ocl_sim.results.contract import Summary
from ocl_sim.spec.kinds import KINDS, schema_filename

#: Every schema written, by the stem of its file: the kinds of YAML file the tool reads
#: (:data:`~ocl_sim.spec.kinds.KINDS`) and the results it writes (``summary.json``,
#: :class:`~ocl_sim.results.contract.Summary`).
SCHEMAS: dict[str, type[BaseModel]] = {**KINDS, "summary": Summary}


def schema_text(kind: str) -> str:
    """The JSON Schema of one kind of file (a key of :data:`SCHEMAS`), as written to disk."""
    model = SCHEMAS[kind]
    schema = model.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = schema_filename(kind)
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"


def write_schemas(folder: Path) -> list[Path]:
    """Write every schema of :data:`SCHEMAS` into ``folder``; return the paths written."""
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for kind in SCHEMAS:
        path = folder / schema_filename(kind)
        path.write_text(schema_text(kind), encoding="utf-8")
        written.append(path)
    return written
