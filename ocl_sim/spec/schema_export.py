"""Export the JSON Schemas of the scenario language (``ocl schema``)."""

import json
from pathlib import Path

from ocl_sim.spec.kinds import KINDS, schema_filename


def schema_text(kind: str) -> str:
    """The JSON Schema of one kind of file, as the text written to disk."""
    model = KINDS[kind]
    schema = model.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = schema_filename(kind)
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"


def write_schemas(folder: Path) -> list[Path]:
    """Write every kind's schema into ``folder``; return the paths written."""
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for kind in KINDS:
        path = folder / schema_filename(kind)
        path.write_text(schema_text(kind), encoding="utf-8")
        written.append(path)
    return written
