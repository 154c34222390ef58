"""``ocl pantograph convert``: a lumped chain written as its transfer function (6.2.4).

6.3 closes with "a comparison between different pantograph models for the same pantograph may be
performed by comparing the transfer function calculated from the different models"; this command
calculates it — the receptance at the head by its poles (the free chain's modes) and zeros (the
modes with the head held), :func:`~ocl_sim.model.pantograph_tf.transfer_function_of_chain` — and
writes it as a pantograph component file that every command takes in place of the chain. Only a
linear chain has a transfer function: friction and bump stops are refused (exit 2).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from pathlib import Path

import yaml

from ocl_sim.errors import ScenarioError
from ocl_sim.model.pantograph import pantograph_matrices
from ocl_sim.model.pantograph_tf import transfer_function_of_chain
from ocl_sim.paths import schemas_dir
from ocl_sim.results.atomic import write_text_atomic
from ocl_sim.run.pantograph import is_linear, load_pantograph
from ocl_sim.spec.loader import SCHEMA_COMMENT
from ocl_sim.spec.pantograph import PantographSpec
from ocl_sim.spec.transfer_function import RootSpec, root_count

__all__ = ["convert_command", "pantograph_file_head", "transfer_function_yaml"]


def pantograph_file_head(
    name: str, source: str, out_path: Path, comments: Sequence[str]
) -> list[str]:
    """First lines of a written pantograph component file: the schema comment (relative to
    ``out_path``), ``comments``, ``name`` and ``source`` quoted for YAML."""
    schema = schemas_dir() / "pantograph.schema.json"
    try:
        schema_ref = os.path.relpath(schema, Path(out_path).resolve().parent)
    except ValueError:  # another drive (Windows)
        schema_ref = str(schema)
    dump = {"default_style": '"', "width": 10_000, "allow_unicode": True}
    return [
        f"{SCHEMA_COMMENT}{schema_ref}",
        *comments,
        f"name: {yaml.safe_dump(name, **dump).strip()}",
        f"source: {yaml.safe_dump(source, **dump).strip()}",
    ]


def _root(r: RootSpec) -> str:
    if r.is_pair:
        return f"{{frequency_Hz: {r.frequency_Hz!r}, damping_ratio: {r.damping_ratio!r}}}"
    return f"{{real_per_s: {r.real_per_s!r}}}"


def transfer_function_yaml(spec: PantographSpec, source: str, out_path: Path) -> str:
    """The component file of a transfer-function pantograph (all digits: ``repr`` of floats)."""
    tf = spec.transfer_function
    head = [
        "# Receptance at the head, H(s) = (1/m_head) Π(s − z)/Π(s − p) (6.2.4), by",
        '# `ocl pantograph convert` (docs/pantograph.md, "Transfer-function pantographs").',
    ]
    lines = [
        *pantograph_file_head(spec.name, source, out_path, head),
        "transfer_function:",
        f"  head_mass_kg: {tf.head_mass_kg!r}",
        "  poles:",
        *(f"    - {_root(r)}" for r in tf.poles),
        "  zeros:" + ("" if tf.zeros else " []"),
        *(f"    - {_root(r)}" for r in tf.zeros),
    ]
    return "\n".join(lines) + "\n"


def convert_command(
    pantograph_path: str | Path, out_path: str | Path, *, echo: Callable[[str], None] = print
) -> int:
    """Write the transfer function of a linear lumped pantograph; print its poles and zeros.

    Returns
    -------
    int
        0 (bad input raises).

    Raises
    ------
    ScenarioError
        A pantograph file that does not load, one that is already a transfer function or has
        friction or bump stops, or an output that cannot be written.
    """
    spec, files = load_pantograph(pantograph_path)
    where = f"{pantograph_path}:1:1: (document)"
    if spec.is_transfer_function:
        raise ScenarioError(f"{where}: already a transfer function, expected a lumped chain")
    if not is_linear(spec):
        raise ScenarioError(
            f"{where}: {spec.name!r} has friction or bump stops; only a linear chain has a "
            "transfer function (6.2.4)"
        )
    tf = transfer_function_of_chain(*pantograph_matrices(spec))
    name = f"{spec.name} (transfer function)"
    source = f"ocl pantograph convert of {Path(files[0]).name} ({spec.source or spec.name})"
    converted = PantographSpec(name=name, source=source, transfer_function=tf)
    out = Path(out_path)
    text = transfer_function_yaml(converted, source, out)
    PantographSpec.model_validate(yaml.safe_load(text))  # what is written reads back
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomic(out, text)
    except OSError as exc:
        raise ScenarioError(f"{out}: cannot write it ({exc.strerror or exc})") from None
    echo(
        f"{name}: {root_count(tf.poles)} poles, {root_count(tf.zeros)} zeros, head mass "
        f"{tf.head_mass_kg:g} kg"
    )
    for kind, rs in (("pole", tf.poles), ("zero", tf.zeros)):
        for r in rs:
            if r.is_pair:
                echo(f"  {kind} pair  f = {r.frequency_Hz:.4f} Hz, ζ = {r.damping_ratio:.4f}")
            else:
                echo(f"  {kind}       s = {r.real_per_s:.6g} 1/s")
    echo(f"wrote {out}")
    return 0
