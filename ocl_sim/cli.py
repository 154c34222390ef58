"""The ``ocl`` command line: thin wrappers that parse, call the pipeline, print and exit.

Exit status: 0 success (every check passed), 1 a check failed, 2 bad input, 3 solver failure
or untrustworthy results (verdict "untrustworthy": written, but they neither pass nor fail).

Each command imports the stage it calls when it runs — the one place in the package where
imports sit inside functions (docs/architecture.md): loading every stage up front (scipy.signal,
matplotlib, …) made ``ocl --help`` take 1.9 s instead of 0.2 s and ``ocl validate`` pay for
plotting libraries it never uses.
"""

from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Literal, NoReturn, TypeVar

import typer

from ocl_sim import __version__
from ocl_sim.cli_pantograph import pantograph_app
from ocl_sim.errors import OclError, ScenarioError

T = TypeVar("T")

app = typer.Typer(
    name="ocl",
    help="Simulate pantograph–overhead contact line interaction and validate it against "
    "IEC 63453 / EN 50318:2018.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _print_error(error: OclError) -> None:
    for line in str(error).splitlines():
        typer.echo(line, err=True)


def _fail(error: OclError) -> NoReturn:
    """Print an error's lines to stderr and exit with its status."""
    _print_error(error)
    raise typer.Exit(error.exit_code)


def _call(fn: Callable[..., T], *args, **kwargs) -> T:
    """``fn(*args, **kwargs)``; an :class:`OclError` it raises is printed, and exits."""
    try:
        return fn(*args, **kwargs)
    except OclError as exc:
        _fail(exc)


@app.callback(invoke_without_command=True)
def _main(
    version: Annotated[bool, typer.Option("--version", help="Print the version and exit.")] = False,
) -> None:
    if version:
        typer.echo(f"ocl-sim {__version__}")
        raise typer.Exit(0)


@app.command()
def validate(
    paths: Annotated[list[Path], typer.Argument(help="Scenario or component files, or folders.")],
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="Print errors only.")] = False,
) -> None:
    """Check scenario and component files against the schema and the cross-field rules.

    Folders are searched for *.yaml files; a component names its kind in its schema comment.
    """
    from ocl_sim.assess.inputs import validate_file
    from ocl_sim.batch.cases import yaml_files

    files = yaml_files(paths)
    if not files:
        _fail(ScenarioError(f"{' '.join(map(str, paths))}: no YAML files found"))
    errors: list[str] = []
    for file in files:
        try:
            kind = validate_file(file)
        except ScenarioError as exc:
            errors.extend(exc.messages)
            continue
        if not quiet:
            typer.echo(f"ok  {file}  ({kind})")
    for line in errors:
        typer.echo(line, err=True)
    if errors:
        raise typer.Exit(2)


@app.command()
def show(
    scenario: Annotated[Path, typer.Argument(help="Scenario file.")],
) -> None:
    """Print the fully resolved scenario (includes merged, defaults filled, layouts generated)."""
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.spec.files import resolved_yaml

    typer.echo(resolved_yaml(_call(load_scenario, scenario).scenario), nl=False)


@app.command()
def schema(
    output: Annotated[
        Path, typer.Option("--output", "-o", help="Folder for the *.schema.json files.")
    ] = Path("schemas"),
) -> None:
    """Write the JSON Schemas of scenario and component files (for editors and checks)."""
    from ocl_sim.spec.schema_export import write_schemas

    for path in write_schemas(output):
        typer.echo(f"wrote {path}")


@app.command(name="list")
def list_scenarios(
    components: Annotated[
        bool, typer.Option("--components", help="List the shipped components (include: ocl:NAME).")
    ] = False,
) -> None:
    """List the scenarios shipped with the tool (or, with --components, its components)."""
    from ocl_sim.spec.library import components_listing, scenarios_listing

    typer.echo((components_listing if components else scenarios_listing)(), nl=False)


@app.command(name="compile")
def compile_(
    scenario: Annotated[Path, typer.Argument(help="Scenario file.")],
) -> None:
    """Compile a scenario into its finite-element model and print a summary.

    Nodes, DOFs, elements, droppers; the wires' wave speeds c = √(T/m′) and, at the scenario
    speed, v/c, the Doppler factor α, the reflection coefficient r and the amplification γ = r/α;
    a warning when v > 0.7·c.
    """
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.model.compile import compile_model
    from ocl_sim.model.summary import model_summary

    loaded = _call(load_scenario, scenario)
    model = _call(compile_model, loaded.scenario)
    typer.echo(f"{loaded.scenario.name}:")
    for line in model_summary(model, loaded.scenario).lines():
        typer.echo(f"  {line}")


@app.command()
def static(
    scenario: Annotated[Path, typer.Argument(help="Scenario file.")],
    output: Annotated[Path, typer.Option("--output", "-o", help="Results folder.")] = Path(
        "results"
    ),
) -> None:
    """Static design outputs and check (clause 7.3): equilibrium, droppers, elasticity.

    Writes OUTPUT/<scenario name>/static.json and static.html for any line: the dropper
    schedule, the contact-wire height at rest and the elasticity along the analysis section with
    each span's uniformity; the checks of Table 1 where validation.static names a reference
    table. Exit status 0 when every check passes or none is made, 1 when one fails.
    """
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.report.static import static_table_text, write_static_results
    from ocl_sim.results.atomic import check_output_folder
    from ocl_sim.run.static import run_static

    loaded = _call(load_scenario, scenario)
    _call(check_output_folder, output, [loaded.scenario.name])
    result = _call(run_static, loaded.scenario)
    folder = write_static_results(result, result["table"], output)
    typer.echo(static_table_text(result))
    typer.echo(f"wrote {folder / 'static.json'} and static.html")
    raise typer.Exit(1 if result["verdict"] == "fail" else 0)


@app.command()
def modes(
    scenario: Annotated[Path, typer.Argument(help="Scenario file.")],
    count: Annotated[int, typer.Option("--count", "-n", help="Number of modes (1-500).")] = 20,
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON instead of a table.")] = False,
) -> None:
    """Natural frequencies of the line about its static equilibrium (modal analysis).

    The line the dynamic solver runs on, without pantographs and with every dropper taut; for
    each mode its frequency, where its kinetic energy is (contact, messenger, stitch wires) and
    the chainage of its largest contact-wire displacement. Exit status 0, 2 bad input.
    """
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.run.modes import modes_json, modes_text, scenario_modes

    if not 1 <= count <= 500:
        _fail(ScenarioError(f"--count: {count} is out of range, expected 1 to 500"))
    sc = _call(load_scenario, scenario).scenario
    found = _call(scenario_modes, sc, count)
    typer.echo((modes_json if as_json else modes_text)(sc.name, found), nl=False)


@app.command()
def run(
    scenarios: Annotated[list[Path], typer.Argument(help="Scenario files.")],
    output: Annotated[Path, typer.Option("--output", "-o", help="Results folder.")] = Path(
        "results"
    ),
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar.")] = False,
    jobs: Annotated[
        int | None,
        typer.Option(
            "--jobs", "-j", help="Batch: scenarios run at once (default: the number of cores)."
        ),
    ] = None,
    executor: Annotated[
        str, typer.Option("--executor", help="Batch: local (process pool) or dask.")
    ] = "local",
    address: Annotated[
        str | None, typer.Option("--address", help="Batch: dask scheduler (tcp://host:8786).")
    ] = None,
    check_convergence: Annotated[
        bool,
        typer.Option(
            "--check-convergence",
            help="After the run, rerun at half the time step and at half the element length "
            "and report the change of every clause-9 value (OUTPUT/<name>/convergence.json).",
        ),
    ] = False,
) -> None:
    """Dynamic run (clauses 8, 9, 11): the pantographs pass the line at speed.

    Writes OUTPUT/<scenario name>/ with scenario.resolved.yaml, summary.json, timeseries.h5
    and report.txt. Exit status 0 when every check passed (or there were none), 1 when a check
    failed, 2 for bad input, 3 for a solver failure or untrustworthy results. Every scenario is
    loaded and validated, the names checked to be distinct and OUTPUT to be a folder this
    process can write (or create) before the first one runs; hidden .tmp-* folders that killed
    runs left in OUTPUT are removed. With a folder, --jobs or --executor: a batch (every scenario
    under the folders, in parallel; see docs/sweeps.md). --check-convergence (not in a batch):
    two more passages per scenario, at solver.time_step_s/2 and solver.element_length_m/2 with
    the run's uplift, printed as a table and written to convergence.json; verdict and exit
    status stay those of the run (docs/results.md).
    """
    from ocl_sim.batch.commands import run_command

    args = (scenarios, output, quiet, jobs, executor, address, check_convergence, typer.echo)
    raise typer.Exit(_call(run_command, *args))


@app.command()
def report(
    run_dirs: Annotated[list[Path], typer.Argument(help="Run folders written by ocl run.")],
    pdf: Annotated[
        bool, typer.Option("--pdf", help="Also print report.pdf beside it (headless Chromium).")
    ] = False,
) -> None:
    """Render report.html of finished runs again from their own files (no simulation).

    Each RUN_DIR must hold scenario.resolved.yaml, summary.json and timeseries.h5 of one run,
    unchanged: each file must have the SHA-256 recorded in the folder's manifest.json, and
    summary.json the structure of docs/results.md. Every folder is checked before any is
    written. Exit status 0, or 2 for a folder that is not a complete, unchanged run folder
    (one line per problem; nothing is written). With --pdf, report.pdf is printed from it by
    headless Chromium (chromium, chromium-browser or google-chrome on PATH; none found: exit 2,
    nothing written).
    """
    from ocl_sim.report.pdf import require_chromium
    from ocl_sim.run.rerender import report_pdf, rerender_report, verify_run_folder

    if pdf:
        _call(require_chromium)
    refused = []
    for run_dir in run_dirs:
        try:
            verify_run_folder(run_dir)
        except OclError as exc:
            refused.append(exc)
    for exc in refused:
        _print_error(exc)
    if refused:
        raise typer.Exit(max(exc.exit_code for exc in refused))
    for run_dir in run_dirs:
        typer.echo(f"wrote {_call(rerender_report, run_dir)}")
        if pdf:
            typer.echo(f"wrote {_call(report_pdf, run_dir)}")
    raise typer.Exit(0)


@app.command()
def sweep(
    file: Annotated[Path, typer.Argument(help="Sweep file (docs/sweeps.md).")],
    output: Annotated[Path, typer.Option("--output", "-o", help="Results folder.")] = Path(
        "results"
    ),
    jobs: Annotated[
        int | None,
        typer.Option("--jobs", "-j", help="Cases run at once (default: the number of cores)."),
    ] = None,
    executor: Annotated[
        str, typer.Option("--executor", help="local (process pool) or dask (dask.distributed).")
    ] = "local",
    address: Annotated[
        str | None,
        typer.Option("--address", help="Dask scheduler, tcp://host:8786 (default: LocalCluster)."),
    ] = None,
    dry_run: Annotated[
        bool, typer.Option("--dry-run", help="Validate and list the cases; run nothing.")
    ] = False,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress lines.")] = False,
) -> None:
    """Run a parameter sweep: a base scenario and a grid of field values (docs/sweeps.md).

    Writes OUTPUT/<sweep name>/ with one results folder per case, summary.csv, index.html and
    sweep.json. Cases whose complete results are already there (same cache key) are skipped, so
    an interrupted sweep resumes. Exit status: 2 for a bad sweep file or case, else the highest
    of the cases (0 pass or no checks, 1 a check failed, 2 model error, 3 solver failure).
    """
    from ocl_sim.batch.commands import sweep_command

    args = (file, output, jobs, executor, address, quiet, dry_run, typer.echo)
    raise typer.Exit(_call(sweep_command, *args))


@app.command()
def certify(
    scenarios: Annotated[
        list[Path] | None,
        typer.Argument(help="Scenario files (default: the validation suite)."),
    ] = None,
    output: Annotated[Path, typer.Option("--output", "-o", help="Certificate folder.")] = Path(
        "certificate"
    ),
    jobs: Annotated[
        int | None, typer.Option("--jobs", "-j", help="Worker processes (default: one per CPU).")
    ] = None,
    pantograph: Annotated[
        list[str] | None,
        typer.Option(
            help="PANTO.yaml=RIG.csv[@MEAN_FORCE_N]: a rig curve of a pantograph of "
            "the cases (6.3, docs/pantograph.md); repeatable."
        ),
    ] = None,
    method: Annotated[
        Literal["direct", "window"] | None,
        typer.Option(help="solver.method of every dynamic case (default: each scenario's own)."),
    ] = None,
) -> None:
    """Validation certificate (Figure 1): pantograph models against rig curves (6.3), static
    checks (7.3), desktop assessment (11) and line-test validation (10), run in parallel.

    Without scenarios: the validation suite (Annex A combinations 1-5, annexB1, annexB2 and the
    static checks of their lines). Writes OUTPUT/certificate.html and certificate.json beside
    one results folder per case; exit status 0 only when every case passes, 1 otherwise, 2 for
    bad input.
    """
    from ocl_sim.batch.certify import write_certificate

    args = (scenarios or None, output, jobs, typer.echo, pantograph or (), method)
    cert = _call(write_certificate, *args)
    n_pass = sum(1 for c in cert["cases"] if c["passed"])
    typer.echo(
        f"certificate: {cert['verdict'].upper()} ({n_pass}/{len(cert['cases'])} cases passed)"
        f"  -> {output / 'certificate.html'}, certificate.json"
    )
    raise typer.Exit(0 if cert["verdict"] == "pass" else 1)


@app.command()
def envelope(
    scenario: Annotated[Path, typer.Argument(help="Scenario file.")],
    validated: Annotated[
        Path | None,
        typer.Option(
            "--validated",
            help="Results that validate: an ocl certify folder (certificate.json) or ocl run "
            "folders (*/summary.json); only line tests whose checks pass count (default: "
            "./certificate if it holds certificate.json, else nothing is validated).",
        ),
    ] = None,
) -> None:
    """Limits of validation (clause 10.3): is SCENARIO within those of a validated case?

    A validated case is a line test (clause 10.2) whose results pass: from --validated DIR (the
    output of ocl certify -o DIR, or ocl run folders), by default from ./certificate (ocl
    certify's default output) where it exists. Without results nothing is validated: run
    ocl certify -o DIR, then ocl envelope SCENARIO --validated DIR. A failed line test is listed
    as not validated with its failed checks. Compares speed (validation speed + 5 % of the
    contact wire's wave speed), the numbers of contact, messenger and stitch wires, the
    pantograph configuration, one vs several pantographs and the frequency range, and says why
    not where not. Exit status 0 within, 1 outside (also when nothing is validated), 2 bad input.
    """
    from ocl_sim.batch.envelope import envelope_command

    raise typer.Exit(_call(envelope_command, scenario, validated, typer.echo))


# ocl pantograph check | show (ocl_sim/cli_pantograph.py; the lead adds fit there)
app.add_typer(pantograph_app, name="pantograph")

if __name__ == "__main__":  # pragma: no cover
    app()
