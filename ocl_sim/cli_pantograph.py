"""``ocl pantograph …``: the pantograph model commands (IEC 63453 / EN 50318:2018, 6.3), thin
like the rest of the command line (:mod:`ocl_sim.cli`): parse, call, exit.

Exit status: 0 success (Q passes), 1 Q fails, 2 bad input. As in :mod:`ocl_sim.cli`, each
command imports its stage when it runs, so that ``ocl --help`` loads no plotting library.
"""

from pathlib import Path
from typing import Annotated

import typer

from ocl_sim.errors import OclError

pantograph_app = typer.Typer(
    name="pantograph",
    help=(
        "Pantograph models: check against a rig measurement (6.3), show their dynamics, fit a "
        "chain to a rig curve, convert a chain to its transfer function (6.2.4)."
    ),
    no_args_is_help=True,
)


def _exit_on_error(fn, *args, **kwargs) -> int:
    """``fn(*args, **kwargs)``; an :class:`OclError` is printed line by line, and exits."""
    try:
        return fn(*args, **kwargs)
    except OclError as exc:
        for line in str(exc).splitlines():
            typer.echo(line, err=True)
        raise typer.Exit(exc.exit_code) from None


@pantograph_app.command()
def check(
    pantograph: Annotated[
        Path, typer.Argument(help="Pantograph component file (or ocl:pantographs/NAME).")
    ],
    measured: Annotated[
        Path,
        typer.Option(
            "--measured", help="Rig curve CSV: frequency_Hz,apparent_mass_kg[,phase_deg]."
        ),
    ],
    output: Annotated[
        Path | None,
        typer.Option("--output", "-o", help="Folder for the files (default results/<file stem>)."),
    ] = None,
    mean_force: Annotated[
        float | None,
        typer.Option(
            "--mean-force",
            help="Mean contact force of the rig test [N] (6.3: the predicted mean force at the "
            "maximum design speed). Required for a model with friction or bump stops.",
        ),
    ] = None,
) -> None:
    """Compare a pantograph model with a rig measurement by apparent mass (6.3, eq. (5)).

    Computes the model's apparent mass at the measured frequencies, Q over 0.5-20 Hz and
    0.5-5 Hz without the measured points below 2 kg, and writes OUTPUT/pantograph.json and
    pantograph.html. Exit status 0 when Q > 90 % in both bands, 1 when not, 2 for bad input
    (nothing written). See docs/pantograph.md.
    """
    from ocl_sim.run.pantograph import check_command

    out = output if output is not None else Path("results") / Path(str(pantograph)).stem
    raise typer.Exit(
        _exit_on_error(check_command, pantograph, measured, out, mean_force, echo=typer.echo)
    )


@pantograph_app.command()
def show(
    pantograph: Annotated[
        Path, typer.Argument(help="Pantograph component file (or ocl:pantographs/NAME).")
    ],
    output: Annotated[
        Path | None,
        typer.Option("--output", "-o", help="Also write OUTPUT/pantograph.html (the plot)."),
    ] = None,
    contact_stiffness: Annotated[
        float | None,
        typer.Option(
            "--contact-stiffness",
            help="Contact spring of the coupled frequencies [N/m] (default 50000, source 004).",
        ),
    ] = None,
) -> None:
    """Natural frequencies of a pantograph model, free and on a contact spring.

    With -o, also OUTPUT/pantograph.html: the model's apparent mass over 0.5-20 Hz (6.3).
    Exit status 0, 2 bad input.
    """
    from ocl_sim.run.pantograph import show_command

    kwargs = {"echo": typer.echo}
    if contact_stiffness is not None:
        kwargs["contact_stiffness_N_m"] = contact_stiffness
    raise typer.Exit(_exit_on_error(show_command, pantograph, output, **kwargs))


@pantograph_app.command()
def fit(
    measured: Annotated[
        Path, typer.Argument(help="Rig curve: CSV frequency_Hz,apparent_mass_kg[,phase_deg].")
    ],
    stages: Annotated[int, typer.Option("--stages", help="Masses of the chain.")] = 3,
    output: Annotated[
        Path, typer.Option("--output", "-o", help="Pantograph file to write (YAML).")
    ] = Path("pantograph.yaml"),
) -> None:
    """Fit a lumped chain (masses, springs, dampers; head first) to a rig's apparent mass.

    Least squares on ln m_app (and the phase where the CSV has it), parameters in log space
    within documented bounds, a start read off the curve and seeded restarts; prints the fitted
    parameters and Q of eq. (5) and writes OUTPUT as a pantograph component file. Exit status 0,
    2 bad input. See docs/pantograph.md.
    """
    from ocl_sim.run.pantograph_fit import fit_command

    raise typer.Exit(_exit_on_error(fit_command, measured, stages, output))


@pantograph_app.command()
def convert(
    pantograph: Annotated[
        str, typer.Argument(help="Lumped pantograph file or ocl:pantographs/NAME.")
    ],
    output: Annotated[
        Path, typer.Option("--output", "-o", help="Transfer-function pantograph file to write.")
    ] = Path("pantograph_tf.yaml"),
) -> None:
    """Write a linear lumped chain as its transfer function (6.2.4): the receptance at the head
    by its poles (free modes), zeros (head held) and the head mass. The file runs wherever the
    chain runs (ocl run, ocl pantograph check). Exit status 0, 2 bad input."""
    from ocl_sim.run.pantograph_convert import convert_command

    raise typer.Exit(_exit_on_error(convert_command, pantograph, output, echo=typer.echo))
