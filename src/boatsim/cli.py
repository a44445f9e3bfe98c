"""The ``boatsim`` command line.

``boatsim race``, ``stroke``, ``hull``, ``study`` (reference studies by name, or a study file), ``calibrate``
and ``yacht-hydro``. Inputs come from a scenario file or a
preset, checked completely before any work (:mod:`boatsim.io.scenario`); results go to ``--output`` as netCDF
and PNG, written as a whole set or not at all (:mod:`boatsim.io.output_set`), and a summary to the terminal
(a table) or, with ``--json``, to standard output as strict JSON with the unit of every number
(:mod:`boatsim.io.json_summary`). Any error a user can cause prints one line, ``error: ...``, and exits with
status 2; SIGINT, SIGTERM and SIGHUP remove the unfinished output and exit with status 128 + the signal's
number. Defaults a scenario file leaves to boatsim print as ``note: ...`` lines, and adjustments as
``warning: ...`` lines, on standard error.
"""

from __future__ import annotations

import logging
import math
import sys
import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager, nullcontext
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import numpy as np
import typer
from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)
from rich.table import Table
from rich.text import Text

from boatsim import __version__
from boatsim.errors import BoatsimError, RunInterrupted, ScenarioError
from boatsim.geometry.shells import BOAT_CLASSES
from boatsim.io.json_summary import strict_json
from boatsim.io.output_set import OutputSet, signals_raise

if TYPE_CHECKING:
    import xarray as xr

    from boatsim.io.scenario import Scenario

app = typer.Typer(
    add_completion=False,
    pretty_exceptions_enable=False,
    no_args_is_help=True,
    help="boatsim: how racing rowing shells and sailing yachts move. Rowing presets: " + ", ".join(BOAT_CLASSES),
)
console = Console(stderr=True)

ScenarioArgument = Annotated[
    Path | None, typer.Argument(help="Scenario file (TOML); omit to use --preset.", show_default=False)
]
PresetOption = Annotated[str, typer.Option("--preset", "-p", help="Built-in boat class when no scenario file.")]
OutputOption = Annotated[Path, typer.Option("--output", "-o", help="Directory for netCDF results and PNG figures.")]
JsonOption = Annotated[bool, typer.Option("--json", help="Print a machine-readable summary on standard output.")]
DofOption = Annotated[
    int | None,
    typer.Option("--dof", help="3: planar (surge, heave, pitch); 6: six degrees of freedom. Default: the scenario's."),
]

LARGE_MESH_FACES = 50_000
"""Meshes with more faces show a progress bar through their checks and solves (a 200 000-face hull takes
tens of seconds)."""


def write_dataset(dataset: xr.Dataset, path: Path) -> None:
    """Write ``dataset`` as netCDF (:func:`boatsim.io.netcdf.write_dataset`, which imports xarray when first
    needed: a command that writes no dataset, and the part of one before its first dataset, run without it)."""
    from boatsim.io.netcdf import write_dataset as write_netcdf

    write_netcdf(dataset, path)


def _fail(message: str, code: int = 2) -> None:
    # a Text object, not markup: messages contain brackets such as [boat]
    console.print(Text.assemble(("error: ", "bold red"), message), highlight=False, soft_wrap=True)
    raise typer.Exit(code=code)


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Print a warning as one line, ``warning: ...`` (the signature of :func:`warnings.showwarning`)."""
    console.print(Text.assemble(("warning: ", "bold yellow"), str(message)), highlight=False, soft_wrap=True)


def _print_notes(notes: list[str]) -> None:
    for note in notes:
        console.print(Text.assemble(("note: ", "bold"), note), highlight=False, soft_wrap=True)


def _scenario(path: Path | None, preset: str, dof: int | None) -> Scenario:
    from boatsim.io.scenario import load_scenario, preset_scenario

    if dof not in (None, 3, 6):
        _fail(f"--dof = {dof} is invalid: allowed 3 (surge, heave, pitch) or 6")
    if path is None and preset not in BOAT_CLASSES:
        _fail(f"--preset = {preset!r} is invalid: allowed one of {', '.join(BOAT_CLASSES)}")
    return load_scenario(path, dof=dof) if path is not None else preset_scenario(preset, dof=dof)


def _working(message: str, *, quiet: bool):
    """A spinner with a message on the terminal while a long step runs (nothing when ``quiet``)."""
    return nullcontext() if quiet else console.status(message, spinner="dots")


def _loaded(path: Path | None, preset: str, dof: int | None, *, quiet: bool) -> Scenario:
    """The checked scenario; checking a file rows each of its stroke types briefly, which takes seconds."""
    with _working(f"checking {path}: four strokes of each stroke type in a coarse model", quiet=quiet or not path):
        return _scenario(path, preset, dof)


def _prepared_model(loaded: Scenario, *, drive_fraction: float, stroke_rate: float, quiet: bool, dof: int | None):
    """The model of :func:`_model`, with a spinner while its offline data are built."""
    from boatsim.rowing.boat import HullRadiation

    # the hull radiation solve shows its own progress bar, and rich shows one live display at a time
    silent = quiet or isinstance(loaded.boat.radiation, HullRadiation)
    with _working("preparing the model: floating equilibrium and hydrostatic table", quiet=silent):
        return _model(loaded, drive_fraction=drive_fraction, stroke_rate=stroke_rate, quiet=quiet, dof=dof)


def _output_set(output: Path, name: str, loaded: Scenario | None = None, source: str = "") -> OutputSet:
    if loaded is None:
        return OutputSet(output, name, source=source)
    return OutputSet(output, name, source=loaded.source, source_sha256=loaded.source_sha256)


def _model(loaded: Scenario, *, drive_fraction: float, stroke_rate: float, quiet: bool, dof: int | None):
    """The model of a scenario, with the radiation of its own hull when the scenario asks for it."""
    from boatsim.rowing.assembly import rowing_model
    from boatsim.rowing.boat import HullRadiation

    radiation = loaded.boat.radiation
    if isinstance(radiation, HullRadiation) and not quiet:
        console.print(f"radiation: {radiation.model} model from the hull (boundary elements, cached)")
    return rowing_model(
        loaded.boat,
        dof=loaded.dof if dof is None else dof,
        drive_fraction=drive_fraction,
        control=loaded.control,
        stroke_rate=stroke_rate,
        progress=not quiet,
    )


def _environment_summary(loaded: Scenario) -> dict:
    """The scenario's wind and current for a summary (SI, the wind's direction in degrees)."""
    environment = loaded.environment
    return {
        "wind_speed": environment.wind_speed,
        "wind_direction_deg": math.degrees(environment.wind_direction),
        "current": environment.current,
        "air_drag": environment.air_drag,
    }


def _minutes(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "-"
    minutes, rest = divmod(seconds, 60.0)
    return f"{int(minutes)}:{rest:05.2f}"


def _print_table(title: str, rows: list[tuple[str, str]]) -> None:
    table = Table(title=f"boatsim {__version__}: {title}")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    for name, value in rows:
        table.add_row(name, value)
    Console().print(table)


def _emit_json(summary: dict, reasons: dict[str, str] | None = None) -> None:
    sys.stdout.write(strict_json(summary, reasons=reasons) + "\n")


def _run(action) -> None:
    try:
        action()
    except RunInterrupted as error:
        _fail(str(error), code=128 + error.signal_number)
    except BoatsimError as error:
        _fail(str(error))
    except (OSError, ValueError) as error:
        _fail(f"{type(error).__name__}: {error}")


NO_STROKE = "no complete stroke: the race ended before the second catch"
"""Why a per-stroke mean of a very short race is null."""


@app.command()
def race(
    scenario: ScenarioArgument = None,
    preset: PresetOption = "1x",
    output: OutputOption = Path("boatsim-output"),
    as_json: JsonOption = False,
    dof: DofOption = None,
) -> None:
    """Row a race from a standing start: race time, 500 m splits, energy account."""

    def action() -> None:
        from boatsim.rowing.race import race as run_race

        loaded = _loaded(scenario, preset, dof, quiet=as_json)
        notes = loaded.notes_for("boat", "crew", "race")
        _print_notes(notes)
        with _output_set(output, "race", loaded) as outputs:
            model = _prepared_model(
                loaded,
                drive_fraction=loaded.race.segments[0].effective_drive_fraction,
                stroke_rate=loaded.race.main_segment.rate,
                quiet=as_json,
                dof=dof,
            )
            with Progress(
                TextColumn("[bold]race[/bold]"),
                BarColumn(),
                TextColumn("{task.completed:.0f} / {task.total:.0f} m"),
                TimeElapsedColumn(),
                console=console,
                disable=as_json or not console.is_terminal,
            ) as bar:
                task = bar.add_task("race", total=loaded.race.distance)
                result = run_race(
                    loaded.boat,
                    loaded.race,
                    loaded.solver,
                    model=model,
                    progress=lambda distance: bar.update(task, completed=min(distance, loaded.race.distance)),
                    extra={"scenario": loaded.source},
                    environment=loaded.environment,
                )
            write_dataset(result.dataset, outputs.path("race.nc"))
            write_dataset(result.strokes, outputs.path("race_strokes.nc"))
            from boatsim.plots import rowing as plots

            plots.race_figure(result.dataset, result.strokes, result.splits, outputs.path("race.png"))
            plots.energy_figure(result.energy, outputs.path("race_energy.png"), title=f"{loaded.name}: race energy")
            if "roll" in result.dataset:
                plots.lateral_figure(result.dataset, outputs.path("race_lateral.png"))
        summary = {"scenario": loaded.source, "boat": loaded.name, **_environment_summary(loaded), **result.summary(),
                   "output": str(output), "run_id": outputs.run_id, "notes": notes}  # fmt: skip
        if as_json:
            reasons = {} if result.strokes.stroke.size else {"mean_heave_amplitude": NO_STROKE,
                                                             "mean_pitch_amplitude": NO_STROKE}  # fmt: skip
            _emit_json(summary, reasons)
            return
        energy = result.energy
        rows = [("race time", _minutes(result.time))]
        rows += [(f"split {index + 1}", _minutes(split)) for index, split in enumerate(result.splits)]
        rows += [
            ("mean speed", f"{result.mean_speed:.3f} m/s"),
            ("strokes", f"{result.trajectory.catch_times.size}"),
            ("mean handle power per rower", f"{result.mean_power:.0f} W ({result.power_per_kg:.2f} W/kg)"),
            ("of it lost to blade slip", f"{result.mean_slip_power:.0f} W"),
            ("propulsive efficiency", f"{100 * energy['propulsive_efficiency']:.1f} %"),
            ("mean handle force per rower", f"{result.mean_handle_force:.0f} N over the drive"),
            *[
                (f"{segment['name'] or 'segment'} steady stroke",
                 f"{segment['power']:.0f} W at {segment['peak_force']:.0f} N, {_minutes(segment['split'])} /500 m")
                for segment in result.segments
            ],
            ("air's share of the dissipation", f"{100 * energy['air_share']:.1f} %"),
            ("mean blade power", f"{energy['mean_blade_power']:.0f} W"),
            ("crew internal power", f"{energy['work']['crew'] / energy['duration']:.0f} W"),
            ("secondary-motion dissipation", f"{100 * energy['secondary_share']:.1f} %"),
            ("energy balance residual", f"{energy['relative_residual']:.1e} (relative)"),
        ]
        lateral = result.lateral_summary()
        if lateral:
            rows += [
                ("largest roll", f"{np.degrees(lateral['max_abs_roll']):.2f} deg"),
                ("largest yaw", f"{np.degrees(lateral['max_abs_yaw']):.2f} deg"),
                ("largest sway from the lane centre", f"{lateral['max_abs_sway']:.2f} m"),
            ]
        rows.append(("results", str(output)))
        _print_table(f"{loaded.name} race, {loaded.race.distance:g} m", rows)

    _run(action)


@app.command()
def stroke(
    scenario: ScenarioArgument = None,
    preset: PresetOption = "1x",
    output: OutputOption = Path("boatsim-output"),
    as_json: JsonOption = False,
    dof: DofOption = None,
) -> None:
    """Row to the periodic steady state and report the stroke: speed, heave, pitch, energy."""

    def action() -> None:
        from boatsim.plots import rowing as plots
        from boatsim.rowing.race import drive_fraction_for_rate, periodic_stroke

        loaded = _loaded(scenario, preset, dof, quiet=as_json)
        notes = loaded.notes_for("boat", "crew", "stroke")
        _print_notes(notes)
        with _output_set(output, "stroke", loaded) as outputs:
            fraction = loaded.stroke_drive_fraction or drive_fraction_for_rate(loaded.stroke_rate)
            model = _prepared_model(
                loaded, drive_fraction=fraction, stroke_rate=loaded.stroke_rate, quiet=as_json, dof=dof
            )
            status = console.status("rowing to the periodic steady state", spinner="dots")
            with status if not as_json else nullcontext():
                target, value = loaded.stroke.target
                result = periodic_stroke(
                    loaded.boat,
                    rate=loaded.stroke_rate,
                    **{target: value},
                    drive_fraction=loaded.stroke_drive_fraction,
                    settings=loaded.solver,
                    model=model,
                    extra={"scenario": loaded.source},
                    environment=loaded.environment,
                )
            write_dataset(result.dataset, outputs.path("stroke.nc"))
            write_dataset(result.strokes, outputs.path("stroke_approach.nc"))
            plots.stroke_figure(result.dataset, outputs.path("stroke.png"))
            plots.force_profile_figure(result.dataset, outputs.path("force_profile.png"))
            if "roll" in result.dataset:
                plots.lateral_figure(result.dataset, outputs.path("stroke_lateral.png"))
            title = f"{loaded.name}: one steady stroke"
            plots.energy_figure(result.energy, outputs.path("stroke_energy.png"), title=title)
        summary = {"scenario": loaded.source, "boat": loaded.name, "rate_spm": 60 * loaded.stroke_rate,
                   **_environment_summary(loaded), **result.summary(), "output": str(output),
                   "run_id": outputs.run_id, "notes": notes}  # fmt: skip
        if as_json:
            _emit_json(summary)
            return
        info = result.summary()
        rows = [
            ("converged", f"{info['converged']} (change {info['stroke_to_stroke_change']:.1e})"),
            ("mean speed", f"{info['mean_speed']:.3f} m/s"),
            ("speed range", f"{info['min_speed']:.2f} - {info['max_speed']:.2f} m/s"),
            ("heave amplitude", f"{1000 * info['heave_amplitude']:.1f} mm"),
            ("pitch amplitude", f"{np.degrees(info['pitch_amplitude']):.3f} deg"),
            ("2000 m at this pace", _minutes(info["time_for_2000m"])),
            ("split", f"{_minutes(info['split_500m'])} /500 m"),
            ("mean handle power per rower", f"{info['mean_power']:.0f} W ({info['power_per_kg']:.2f} W/kg)"),
            ("of it lost to blade slip", f"{info['slip_power']:.0f} W"),
            ("propulsive efficiency", f"{100 * info['propulsive_efficiency']:.1f} %"),
            ("mean handle force per rower", f"{info['handle_force']:.0f} N over the drive"),
            ("peak oarlock force", f"{info['peak_force']:.0f} N"),
            *(
                [
                    ("roll amplitude", f"{np.degrees(info['roll_amplitude']):.3f} deg"),
                    ("yaw amplitude", f"{np.degrees(info['yaw_amplitude']):.3f} deg"),
                    ("sway amplitude", f"{1000 * info['sway_amplitude']:.1f} mm"),
                ]
                if "roll_amplitude" in info
                else []
            ),
            ("secondary-motion dissipation", f"{100 * result.energy['secondary_share']:.1f} %"),
            ("results", str(output)),
        ]
        _print_table(f"{loaded.name} steady stroke at {60 * loaded.stroke_rate:.1f}/min", rows)

    _run(action)


def _check_hull_options(mesh: Path | None, mass: float | None, rate: float, radiation: bool) -> None:
    """Refuse command-line values before any work, in the command line's words."""
    if mass is not None and not (math.isfinite(mass) and mass > 0.0):
        _fail(f"--mass = {mass:g} is invalid: allowed > 0 kg")
    if not (math.isfinite(rate) and 6.0 <= rate <= 60.0):
        _fail(f"--rate = {rate:g} is invalid: allowed in [6, 60] strokes/min")
    if radiation and mesh is not None and mass is None:
        _fail("--radiation needs --mass for a mesh file: the radiation is solved at the floating attitude")


@app.command()
def hull(
    mesh: Annotated[Path | None, typer.Argument(help="Mesh file (STL, OBJ, PLY); omit to use --preset.")] = None,
    preset: PresetOption = "1x",
    length_unit: Annotated[str, typer.Option(help="Unit of the mesh file's coordinates: m, cm or mm.")] = "m",
    mass: Annotated[float | None, typer.Option(help="Floating mass for the equilibrium [kg].")] = None,
    radiation: Annotated[
        bool, typer.Option("--radiation", help="Solve the radiation problem (added mass, damping) at rest.")
    ] = False,
    rate: Annotated[float, typer.Option(help="Stroke rate whose harmonics the radiation grid covers [1/min].")] = 36.0,
    output: OutputOption = Path("boatsim-output"),
    as_json: JsonOption = False,
) -> None:
    """Check a hull mesh and report its hydrostatics at the floating equilibrium (and its radiation)."""

    def action() -> None:
        from boatsim.geometry.mesh import LENGTH_UNITS, HullMesh
        from boatsim.hydro.hydrostatics import floating_equilibrium
        from boatsim.rowing.presets import boat_preset
        from boatsim.water import FRESH_WATER_15C

        _check_hull_options(mesh, mass, rate, radiation)
        if preset not in BOAT_CLASSES:
            _fail(f"--preset = {preset!r} is invalid: allowed one of {', '.join(BOAT_CLASSES)}")
        if length_unit not in LENGTH_UNITS:
            _fail(f"--length-unit = {length_unit!r} is invalid: allowed one of {', '.join(LENGTH_UNITS)}")
        if mesh is not None:
            surface = HullMesh.from_file(mesh, length_unit=length_unit)
            floating = mass
        else:
            boat = boat_preset(preset)
            surface = boat.hull
            floating = mass if mass is not None else boat.hull_mass + boat.crew_mass
        label = str(mesh) if mesh is not None else f"preset {preset}"
        stages = ["geometric checks"] + (["floating equilibrium"] if floating is not None else [])
        stages += ["radiation (boundary elements)"] if radiation else []
        large = len(surface.faces) > LARGE_MESH_FACES and not as_json and console.is_terminal
        with _stage_bar(f"{len(surface.faces)} faces", len(stages), enabled=large) as advance:
            advance(stages[0])
            surface.validated()
            report = surface.report()
            summary = {
                "mesh": label,
                "vertices": report.n_vertices,
                "faces": report.n_faces,
                "length": report.length,
                "beam": report.beam,
                "height": report.height,
                "area": report.area,
                "enclosed_volume": report.enclosed_volume,
                "closed": report.closed,
            }
            if floating is not None:
                advance(stages[1])
                equilibrium = floating_equilibrium(
                    surface, mass=floating, centre_of_gravity_x=0.0, water=FRESH_WATER_15C
                )
                state = equilibrium.state
                summary.update(
                    {
                        "floating_mass": floating,
                        "draft": equilibrium.draft,
                        "trim_deg": float(np.degrees(equilibrium.pitch)),
                        "displaced_volume": state.volume,
                        "wetted_area": state.wetted_area,
                        "transverse_projection": state.transverse_projection,
                        "horizontal_projection": state.horizontal_projection,
                        "wetted_length": state.wetted_length,
                    }
                )
                if radiation:
                    advance(stages[2])
                    summary.update(_radiation_report(surface, equilibrium, rate / 60.0, output, label, quiet=as_json))
        if as_json:
            _emit_json(summary)
            return
        rows = [(key.replace("_", " "), _format_value(value)) for key, value in summary.items()]
        _print_table(f"hull {summary['mesh']}", rows)

    _run(action)


@contextmanager
def _stage_bar(label: str, total: int, *, enabled: bool) -> Iterator[Callable[[str], None]]:
    """A progress bar through the stages of a long hull check; yields the function that starts the next stage."""
    with Progress(
        TextColumn("[bold]hull[/bold] {task.description}"),
        BarColumn(),
        TextColumn("{task.completed:.0f} / {task.total:.0f}"),
        TimeElapsedColumn(),
        console=console,
        disable=not enabled,
    ) as progress:
        task = progress.add_task(label, total=total)
        started: list[str] = []

        def advance(stage: str) -> None:
            if started:
                progress.advance(task)
            started.append(stage)
            progress.update(task, description=f"{label}: {stage}")

        yield advance
        progress.update(task, completed=total)


@app.command("yacht-hydro")
def yacht_hydro(
    yacht: Annotated[Path | None, typer.Argument(help="Yacht file (TOML); omit for the First Class 8.")] = None,
    output: OutputOption = Path("boatsim-output"),
    quick: Annotated[
        bool,
        typer.Option(
            "--quick", help="A coarse surface for trying things (4 x 2 x 3 points, 64 hull panels), labelled coarse."
        ),
    ] = False,
    workers: Annotated[
        int,
        typer.Option(
            "--workers",
            min=1,
            help="Processes sharing the grid points, one core each (1: numba's threads within each solve).",
        ),
    ] = 2,
    as_json: JsonOption = False,
) -> None:
    """Hydrodynamic surface of a sailing yacht (panel method and DSYHS), its wave-resistance curve, figures.

    The grid points are spread over two processes by default: on the two shared cores, 12 solves at the
    default panels took 114 s in two processes against 147 s on numba's two threads (load 9 to 10, the same
    CPU time, 53 s), a parallel region waiting for its slower thread whenever the other work takes a core.
    """

    def action() -> None:
        import time
        import warnings

        from boatsim.geometry.yacht import first_class_8
        from boatsim.hydro.dsyhs import RegressionRangeWarning
        from boatsim.io.surface_cache import default_cache_directory, load_or_compute_surface
        from boatsim.io.yacht import load_yacht
        from boatsim.plots.sailing import hydro_surface_figure, pressure_and_waves_figure, wave_resistance_figure
        from boatsim.sailing.hydro_surface import COARSE_PANELS, PanelSettings, SurfaceGrid
        from boatsim.studies.yacht_hydro import DEFAULT_FROUDE_NUMBERS, QUICK_FROUDE_NUMBERS, yacht_hydro_study
        from boatsim.water import SEA_WATER_15C

        boat = load_yacht(yacht) if yacht is not None else first_class_8()
        if quick:
            grid, settings, froude_numbers = SurfaceGrid.coarse(), COARSE_PANELS, QUICK_FROUDE_NUMBERS
        else:
            grid, settings, froude_numbers = SurfaceGrid.reference(), PanelSettings(), DEFAULT_FROUDE_NUMBERS
        names = {
            "check": "interpolation_check.nc",
            "curve": "wave_resistance_curve.nc",
            "pressure_and_waves": "pressure_and_waves.nc",
            "wave_resistance_figure": "wave_resistance_curve.png",
            "surface_figure": "hydro_surface.png",
            "pressure_and_waves_figure": "pressure_and_waves.png",
        }
        with _output_set(output, "yacht-hydro", source=str(yacht or "First Class 8")) as outputs:
            start = time.perf_counter()
            cache = default_cache_directory() / "yacht-hydro"
            with _surface_bar(f"{'coarse' if quick else 'reference'} surface", enabled=not as_json) as progress:
                panel, panel_path, cached = load_or_compute_surface(
                    boat, grid, SEA_WATER_15C, cache, settings=settings, workers=workers, progress=progress
                )
            status = console.status("the surface's checks, wave-resistance curve and waves", spinner="dots")
            with status if not as_json else nullcontext():
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RegressionRangeWarning)
                    dsyhs, dsyhs_path, _ = load_or_compute_surface(boat, grid, SEA_WATER_15C, cache, method="dsyhs")
                surface_seconds = time.perf_counter() - start
                study = yacht_hydro_study(
                    boat, panel, dsyhs, water=SEA_WATER_15C, settings=settings, froude_numbers=froude_numbers
                )
            write_dataset(study.check, outputs.path(names["check"]))
            write_dataset(study.curve, outputs.path(names["curve"]))
            write_dataset(study.waves, outputs.path(names["pressure_and_waves"]))
            wave_resistance_figure(study.curve, outputs.path(names["wave_resistance_figure"]))
            hydro_surface_figure(panel, dsyhs, outputs.path(names["surface_figure"]))
            pressure_and_waves_figure(study.waves, outputs.path(names["pressure_and_waves_figure"]))
        files = {"surface": str(panel_path), "dsyhs_surface": str(dsyhs_path)}
        files.update({kind: str(outputs.final_path(name)) for kind, name in names.items()})
        summary = {
            **study.summary(),
            "files": files,
            "surface_from_cache": cached,
            "surface_seconds": surface_seconds,
            "run_id": outputs.run_id,
        }
        if as_json:
            _emit_json(summary)
            return
        rows = [(key.replace("_", " "), _format_value(value)) for key, value in summary.items()]
        title = f"yacht hydrodynamics, {yacht or 'First Class 8'}" + (" (coarse: --quick)" if quick else "")
        _print_table(title, rows)

    _run(action)


@contextmanager
def _surface_bar(label: str, *, enabled: bool) -> Iterator[Callable[[int, int], None]]:
    """A progress bar through a surface's grid points, with the time left; yields the surface's progress callback."""
    with Progress(
        TextColumn("[bold]yacht-hydro[/bold] {task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("points"),
        TimeElapsedColumn(),
        TextColumn("left"),
        TimeRemainingColumn(),
        console=console,
        disable=not enabled,
    ) as progress:
        task = progress.add_task(label, total=None)

        def advance(done: int, total: int) -> None:
            progress.update(task, completed=done, total=total)

        yield advance


def _format_value(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.5g}"
    if isinstance(value, dict):
        return ", ".join(f"{key}: {_format_value(item)}" for key, item in value.items())
    return str(value)


STUDIES = ("heavy-vs-light", "quad-position", "yaw-steering", "roux-2004", "classes")
"""Reference studies the ``study`` command runs (Formaggia et al. 2009 examples; slide 20 of Mola et al. 2013;
every class's race time in still air and wind beside the world best times)."""


@app.command()
def study(
    name: Annotated[
        str,
        typer.Argument(
            help="A study file (STUDY.toml), or a reference study: heavy-vs-light (80 vs 106 kg single), "
            "quad-position, yaw-steering (6-DOF per-stroke steering), roux-2004, classes (every class in still air "
            "and wind beside the world best times)."
        ),
    ],
    output: OutputOption = Path("boatsim-output"),
    as_json: JsonOption = False,
    dof: DofOption = None,
    hydro: Annotated[
        str, typer.Option("--hydro", help="roux-2004: the hull's surface, panel (the reference's, cached) or dsyhs.")
    ] = "panel",
    scheduler: Annotated[
        str | None, typer.Option("--scheduler", help="Study file: address of a running Dask scheduler.")
    ] = None,
    workers: Annotated[
        int, typer.Option("--workers", help="Study file: worker processes of a local Dask cluster (0: serially).")
    ] = 0,
    resume: Annotated[
        bool, typer.Option("--resume", help="Study file: continue from the cases already in the output's store.")
    ] = False,
) -> None:
    """Run a study file or a reference study; write its dataset, Markdown report, figures and JSON summary."""

    def action() -> None:
        from boatsim.studies import heavy_versus_light_single, quad_crew_position, report_text, yaw_steering_study

        if name.endswith(".toml") or Path(name).is_file():
            _study_file(Path(name), output, scheduler=scheduler, workers=workers, resume=resume, as_json=as_json)
            return
        if name not in STUDIES:
            _fail(f"study = {name!r} is invalid: allowed a study file (.toml) or one of {', '.join(STUDIES)}")
        if name == "roux-2004":
            _roux_2004_study(output, hydro, as_json=as_json)
            return
        if dof not in (None, 3, 6):
            _fail(f"--dof = {dof} is invalid: allowed 3 (surge, heave, pitch) or 6")
        if name == "yaw-steering" and dof not in (None, 6):
            _fail(f"dof = {dof} is invalid for the yaw-steering study: allowed 6")
        with _output_set(output, name, source=f"study {name}") as outputs:
            with console.status(f"running the {name} study", spinner="dots") if not as_json else nullcontext():
                if name == "yaw-steering":
                    result = yaw_steering_study()
                elif name == "classes":
                    from boatsim.studies.classes import class_table

                    result = class_table()
                else:
                    run = heavy_versus_light_single if name == "heavy-vs-light" else quad_crew_position
                    result = run(dof=3 if dof is None else dof)
            if name == "classes":
                from boatsim.studies.classes import class_table_text

                text = class_table_text(result)
            else:
                text = report_text(result)
            outputs.path(f"{name}.md").write_text(text)
            outputs.path(f"{name}.json").write_text(strict_json(result, units=False) + "\n")
        if as_json:
            sys.stdout.write(strict_json(result, units=False) + "\n")
        else:
            Console().print(text)

    _run(action)


def _set_name(path: Path) -> str:
    import re

    return re.sub(r"[^A-Za-z0-9_-]", "_", path.stem) or "study"


def _study_figures(study, dataset, analyses, outputs: OutputSet, set_name: str) -> dict[str, str]:
    """The figures of a study file's result, staged in the output set; their final paths by label."""
    from boatsim.plots import studies as plots

    parameters = [p.name for p in study.parameters]
    figures = {}
    for output in study.outputs:
        filename = f"{set_name}_{output}_response.png"
        plots.response_figure(dataset, output, parameters, outputs.path(filename))
        figures[f"{output} response"] = filename
        analysis = analyses.get(output)
        if analysis is not None and "total" in analysis:
            filename = f"{set_name}_{output}_sobol.png"
            plots.sobol_figure(analysis, outputs.path(filename))
            figures[f"{output} Sobol indices"] = filename
        elif analysis is not None and "mu_star" in analysis:
            filename = f"{set_name}_{output}_morris.png"
            plots.morris_figure(analysis, outputs.path(filename))
            figures[f"{output} Morris screening"] = filename
    return figures


def _optimisation_study(study, path: Path, output: Path, set_name: str, *, scheduler, workers, as_json) -> None:
    """A study file with ``[optimisation]``: the optimum, the history of evaluations and its convergence figure."""
    from boatsim.io.study_file import run_optimisation
    from boatsim.io.study_report import optimisation_report
    from boatsim.plots import studies as plots
    from boatsim.studies.runner import dask_client

    with OutputSet(output, set_name, source=str(path)) as outputs:
        with _working(f"optimising {', '.join(study.variables)}", quiet=as_json):
            if scheduler or workers:
                with dask_client("local", scheduler, max(workers, 1)) as (client, _):
                    result = run_optimisation(study, client=client)
            else:
                result = run_optimisation(study)
        write_dataset(result.history, outputs.path(f"{set_name}_history.nc"))
        figure = f"{set_name}_convergence.png"
        plots.convergence_figure(result.history, outputs.path(figure))
        text = optimisation_report(study, result, {"convergence": figure})
        outputs.path(f"{set_name}.md").write_text(text)
        summary = {"study": study.name, "source": str(path), "optimum": result.values, "objective": result.objective,
                   "evaluations": result.history.sizes["evaluation"], "success": result.success,
                   "message": result.message, "output": str(output)}  # fmt: skip
        outputs.path(f"{set_name}.json").write_text(strict_json(summary, units=False) + "\n")
    if as_json:
        sys.stdout.write(strict_json(summary, units=False) + "\n")
    else:
        Console().print(text, markup=False, highlight=False)


def _study_file(path: Path, output: Path, *, scheduler: str | None, workers: int, resume: bool, as_json: bool) -> None:
    """``boatsim study STUDY.toml``: the cases into a resumable store, then the dataset, report and figures."""
    from boatsim.io.study_file import load_study, run_study, study_store_path
    from boatsim.io.study_report import study_analyses, study_report

    if workers < 0:
        _fail(f"--workers = {workers} is invalid: allowed >= 0 (0 runs the cases in this process)")
    if workers and scheduler:
        _fail(f"--workers = {workers} is invalid with --scheduler: allowed 0 (the scheduler has its workers)")
    try:
        study = load_study(path)
    except ScenarioError as error:
        # a study file's problems are all reported, one line each
        for line in str(error).splitlines()[:-1]:
            console.print(Text.assemble(("error: ", "bold red"), line), highlight=False, soft_wrap=True)
        _fail(str(error).splitlines()[-1])
    set_name = _set_name(path)
    if study.optimisation is not None:
        _optimisation_study(study, path, output, set_name, scheduler=scheduler, workers=workers, as_json=as_json)
        return
    with OutputSet(output, set_name, source=str(path)) as outputs:
        store = study_store_path(study, output)
        dataset = run_study(
            study,
            store_path=store,
            resume=resume,
            client="local" if workers else None,
            scheduler_address=scheduler,
            n_workers=max(workers, 1),
            progress=not as_json and console.is_terminal,
        )
        analyses = study_analyses(study, dataset)
        write_dataset(dataset, outputs.path(f"{set_name}.nc"))
        for output_name, analysis in analyses.items():
            write_dataset(analysis, outputs.path(f"{set_name}_{output_name}_analysis.nc"))
        figures = _study_figures(study, dataset, analyses, outputs, set_name)
        text = study_report(study, dataset, analyses, figures)
        outputs.path(f"{set_name}.md").write_text(text)
        summary = {
            "study": study.name,
            "source": str(path),
            "design": study.design.kind,
            "cases": study.design.cases,
            "failed_cases": int(dataset.attrs["failed_cases"]),
            "executor": dataset.attrs["executor"],
            "store": str(store),
            "output": str(output),
        }
        outputs.path(f"{set_name}.json").write_text(strict_json(summary, units=False) + "\n")
    if as_json:
        sys.stdout.write(strict_json(summary, units=False) + "\n")
    else:
        Console().print(text, markup=False, highlight=False)


@app.command()
def calibrate(
    measured: Annotated[
        Path, typer.Argument(help="Measured boat velocity (and oarlock force, oar angle): CSV, 'name [unit]' header.")
    ],
    scenario: ScenarioArgument = None,
    preset: PresetOption = "1x",
    output: OutputOption = Path("boatsim-output"),
    as_json: JsonOption = False,
    coefficients: Annotated[
        str,
        typer.Option("--coefficients", help="Comma-separated: friction_factor, shape, force_scale, peak_position."),
    ] = "friction_factor,force_scale",
    steps: Annotated[int, typer.Option("--steps", help="Posterior sampler steps per walker.")] = 80,
) -> None:
    """Fit resistance and force coefficients to a measured boat velocity (and oarlock force); posterior and
    validation metrics."""

    def action() -> None:
        from boatsim.io.measurement import read_measurement
        from boatsim.io.study_report import calibration_report
        from boatsim.plots import studies as plots
        from boatsim.studies.calibration import CalibrationProblem, calibrate, plan_covering

        measurement = read_measurement(measured)
        loaded = _loaded(scenario, preset, 3, quiet=as_json)
        time, speed = measurement.time.values, measurement.boat_speed.values
        plan = plan_covering(loaded.race, time, speed)
        if steps < 40:
            _fail(f"--steps = {steps} is invalid: allowed >= 40 (30 are discarded as burn-in)")
        with _output_set(output, "calibration", loaded) as outputs:
            model = _prepared_model(
                loaded, drive_fraction=plan.segments[0].effective_drive_fraction, stroke_rate=plan.main_segment.rate,
                quiet=as_json, dof=3,
            )  # fmt: skip
            logged = {name: measurement[name].values for name in ("oarlock_force", "oar_angle") if name in measurement}
            problem = CalibrationProblem(
                boat=loaded.boat, model=model, plan=plan, settings=loaded.solver, time=time, boat_speed=speed,
                coefficients=tuple(name.strip() for name in coefficients.split(",") if name.strip()), **logged,
            )  # fmt: skip
            with _working("least squares, then sampling the posterior", quiet=as_json):
                result = calibrate(problem, steps=steps)
            write_dataset(result.dataset(), outputs.path("calibration.nc"))
            write_dataset(result.posterior[["samples"]], outputs.path("calibration_posterior.nc"))
            plots.calibration_figure(measurement, result.velocities(), outputs.path("calibration_fit.png"))
            names = list(problem.coefficients)
            plots.corner_figure(result.posterior.samples.values, names, outputs.path("calibration_corner.png"))
            figures = {"measured and calibrated velocity": "calibration_fit.png", "posterior": "calibration_corner.png"}
            text = calibration_report(result, str(measured), loaded.source, figures)
            outputs.path("calibration.md").write_text(text)
            dataset = result.dataset()
            summary = {
                "measurement": str(measured),
                "scenario": loaded.source,
                "least_squares": dict(zip(names, dataset.least_squares.values.tolist(), strict=True)),
                "standard_error": dict(zip(names, dataset.standard_error.values.tolist(), strict=True)),
                "posterior_low": dict(zip(names, dataset.low.values.tolist(), strict=True)),
                "posterior_high": dict(zip(names, dataset.high.values.tolist(), strict=True)),
                **result.metrics,
                "output": str(output),
            }
            outputs.path("calibration.json").write_text(strict_json(summary, units=False) + "\n")
        if as_json:
            sys.stdout.write(strict_json(summary, units=False) + "\n")
        else:
            Console().print(text, markup=False, highlight=False)

    _run(action)


def _stroke_frequencies(stroke_rate: float) -> tuple[float, ...]:
    """The radiation grid of a stroke rate, with the stroke's fundamental 2 pi f among its frequencies [rad/s]."""
    from boatsim.hydro.bem import stroke_frequency_grid
    from boatsim.rowing.hull_radiation import FREQUENCIES, HARMONICS

    low, high, count = stroke_frequency_grid(stroke_rate, n_harmonics=HARMONICS, n=FREQUENCIES)
    fundamental = 2.0 * math.pi * stroke_rate
    return tuple(np.union1d(np.linspace(low, high, count), [fundamental]).tolist())


def _radiation_report(surface, equilibrium, stroke_rate: float, output: Path, label: str, *, quiet: bool) -> dict:
    """Solve, cache and plot the radiation coefficients of a floating hull; return a summary.

    The summary gives the added mass and damping of surge, heave and pitch (the diagonal terms) at the stroke's
    fundamental frequency, which the frequency grid contains, and the passivity and Kramers-Kronig checks.
    """
    from boatsim.hydro.bem import RadiationSettings, solve_radiation
    from boatsim.hydro.memory import kramers_kronig_error, min_damping_eigenvalue
    from boatsim.plots import rowing as plots
    from boatsim.rowing.model_cache import boatsim_cache_directory
    from boatsim.water import FRESH_WATER_15C

    settings = RadiationSettings(frequencies=_stroke_frequencies(stroke_rate), dofs="6dof")
    fundamental = 2.0 * math.pi * stroke_rate
    with _output_set(output, "radiation", source=label) as outputs:
        dataset = solve_radiation(
            surface, heave=equilibrium.heave, pitch=equilibrium.pitch, water=FRESH_WATER_15C, settings=settings,
            cache_dir=boatsim_cache_directory(), progress=not quiet,
        )  # fmt: skip
        write_dataset(dataset, outputs.path("radiation.nc"))
        plots.radiation_figure(dataset, outputs.path("radiation.png"))
    at_fundamental = dataset.sel(omega=fundamental, method="nearest")
    summary = {
        "radiation_frequencies": int(dataset.omega.size),
        "radiation_frequency": float(at_fundamental.omega),
    }
    for dof in ("surge", "heave", "pitch"):
        pair = {"radiating_dof": dof, "influenced_dof": dof}
        summary[f"added_mass_{dof}"] = float(at_fundamental.added_mass.sel(pair))
        summary[f"radiation_damping_{dof}"] = float(at_fundamental.radiation_damping.sel(pair))
    summary.update(
        {
            "radiation_min_damping_eigenvalue": float(np.min(min_damping_eigenvalue(dataset.radiation_damping.values))),
            "radiation_kramers_kronig_error": float(kramers_kronig_error(dataset)),
            "radiation_output": str(output / "radiation.nc"),
            "radiation_run_id": outputs.run_id,
        }
    )
    return summary


# --------------------------------------------------------------------------------------------- sailing: VPP
KNOT = 1852.0 / 3600.0
"""One knot [m/s]; knots and degrees exist only at this edge."""

YachtArgument = Annotated[
    Path | None, typer.Argument(help="Yacht file (TOML) with a [rig] table; omit for the First Class 8.")
]
HydroOption = Annotated[str, typer.Option("--hydro", help="Hydrodynamic surface: dsyhs (instant) or panel (cached).")]
SailsOption = Annotated[
    str, typer.Option("--sails", help="Sail model: empirical (ORC coefficients) or panel (vortex lattice, cached).")
]
SAIL_MODEL_NAMES = ("empirical", "panel")


def _sail_table_source(cache: Path, *, quiet: bool):
    """The panel sails' table from the cache, computed on first use with a progress bar and its time estimate."""
    from boatsim.aero.sail_table import SailTableGrid
    from boatsim.io.sail_table_cache import cached_sail_tables

    solves = SailTableGrid.default().size
    if not quiet:
        console.print(f"panel sails: table of {solves} steady solves (about 20 min on one core the first time, then"
                      f" cached in {cache})")  # fmt: skip
    progress = Progress(TextColumn("sail table"), BarColumn(), TextColumn("{task.completed}/{task.total} angles"),
                        TimeElapsedColumn(), console=console, disable=quiet)  # fmt: skip
    task = progress.add_task("sail table", total=None)

    def advance(done: int, total: int) -> None:
        progress.start()
        progress.update(task, completed=done, total=total)
        if done == total:
            progress.stop()

    return cached_sail_tables(cache, progress=advance)


def _velocity_prediction(yacht_path: Path | None, hydro: str, sails: str, *, quiet: bool):
    """The yacht (file or preset) with its sails and its hydrodynamic surface from the cache that
    ``boatsim yacht-hydro`` fills (``$BOATSIM_CACHE/yacht-hydro``)."""
    from boatsim.geometry.yacht import first_class_8
    from boatsim.io.surface_cache import cached_surfaces, default_cache_directory
    from boatsim.io.yacht import load_yacht
    from boatsim.sailing.sail_loads import EmpiricalSails, PanelSails
    from boatsim.sailing.vpp import VelocityPrediction

    if hydro not in ("dsyhs", "panel"):
        _fail(f"hydro = {hydro!r} is invalid: allowed 'dsyhs' or 'panel'")
    if sails not in SAIL_MODEL_NAMES:
        _fail(f"sails = {sails!r} is invalid: allowed one of {', '.join(SAIL_MODEL_NAMES)}")
    yacht = first_class_8() if yacht_path is None else load_yacht(yacht_path)
    if sails == "panel":
        source = _sail_table_source(default_cache_directory() / "sail-tables", quiet=quiet)
        sail_model = PanelSails(yacht, tables=source)
    else:
        sail_model = EmpiricalSails(yacht)
    cache = default_cache_directory() / "yacht-hydro"
    message = (
        f"hydrodynamic surface: panel method (about 30 min on two cores the first time, then cached in {cache})"
        if hydro == "panel"
        else f"hydrodynamic surface: DSYHS (cached in {cache})"
    )
    if not quiet:
        console.print(message)
    status = console.status("reading or computing the hydrodynamic surface", spinner="dots")
    with status if not quiet else nullcontext():
        return VelocityPrediction.for_yacht(yacht, hydro=hydro, sails=sail_model, surfaces=cached_surfaces(cache))


def _edge_summary(dataset) -> dict:
    """An equilibrium's scalars with knots and degrees in the key names."""
    out = {}
    for name, array in dataset.data_vars.items():
        unit, value = array.attrs.get("units", ""), float(array.values)
        if unit == "m/s":
            out[f"{name}_kn"] = value / KNOT
        elif unit == "rad":
            out[f"{name}_deg"] = float(np.degrees(value))
        else:
            out[f"{name}_{unit.replace(' ', '_').replace('/', '_per_')}" if unit not in ("", "1") else name] = value
    return out


@app.command()
def sail(
    yacht: YachtArgument = None,
    tws: Annotated[float, typer.Option("--tws", help="True wind speed at 10 m [kn].")] = 8.0,
    twa: Annotated[float, typer.Option("--twa", help="True wind angle [deg], 0-180.")] = 60.0,
    heel: Annotated[float | None, typer.Option("--heel", help="Prescribed heel [deg]: solve the crew mass.")] = None,
    crew_mass: Annotated[float | None, typer.Option("--crew-mass", help="Fixed crew mass [kg]: solve heel.")] = None,
    unsteady: Annotated[bool, typer.Option("--unsteady", help="Pseudo-unsteady run from rest (Eq. 18).")] = False,
    hydro: HydroOption = "dsyhs",
    sails: SailsOption = "empirical",
    output: OutputOption = Path("boatsim-output"),
    as_json: JsonOption = False,
) -> None:
    """One equilibrium of a sailing yacht: speed, leeway, heel, crew, sail forces, apparent wind."""

    def action() -> None:
        import dataclasses
        import math

        from boatsim.sailing.coupling import NO_START_UP, pseudo_unsteady
        from boatsim.sailing.vpp import check_wind

        if heel is not None and crew_mass is not None:
            _fail("--heel and --crew-mass exclude each other: a prescribed heel solves the crew mass")
        check_wind(tws * KNOT, math.radians(twa))
        with _output_set(output, "sail", source=str(yacht or "First Class 8")) as outputs:
            prediction = _velocity_prediction(yacht, hydro, sails, quiet=as_json)
            if crew_mass is not None:
                crew = dataclasses.replace(prediction.crew, mass=crew_mass)
                prediction = type(prediction)(prediction.hull, prediction.sails, crew, prediction.domain)
            mode = "prescribed_heel" if heel is not None else ("fixed_crew" if crew_mass is not None else "hiking")
            heel_rad = None if heel is None else math.radians(heel)
            result = prediction.equilibrium(tws * KNOT, math.radians(twa), mode=mode, heel=heel_rad)
            summary = {"true_wind_speed_kn": tws, "true_wind_angle_deg": twa, "mode": mode,
                       "sail_set": result.attrs["sail_set"], "sail_model": prediction.sails.label,
                       "hydrodynamic_surface": prediction.hull.method, "success": bool(result.attrs["success"]),
                       "reason": result.attrs["reason"], **_edge_summary(result)}  # fmt: skip
            if unsteady:
                course_mode = "prescribed_heel" if heel is not None else "fixed_crew"
                history = pseudo_unsteady(prediction, tws * KNOT, math.radians(twa), mode=course_mode,
                                          heel=heel_rad, start_up=NO_START_UP, sail_set="upwind")  # fmt: skip
                write_dataset(history, outputs.path("sail_history.nc"))
                summary["unsteady"] = {"history": str(outputs.final_path("sail_history.nc")),
                                       "reason": history.attrs["reason"],
                                       "final_boat_speed_kn": float(history.boat_speed[-1]) / KNOT,
                                       "final_leeway_deg": float(np.degrees(history.leeway[-1])),
                                       "final_heel_deg": float(np.degrees(history.heel[-1]))}  # fmt: skip
            write_dataset(result, outputs.path("sail_equilibrium.nc"))
            summary["equilibrium_file"] = str(outputs.final_path("sail_equilibrium.nc"))
        summary["run_id"] = outputs.run_id
        if as_json:
            _emit_json(summary)
            return
        rows = [(key.replace("_", " "), _format_value(value)) for key, value in summary.items()]
        _print_table(f"equilibrium, {tws:g} kn at {twa:g} deg", rows)

    _run(action)


def _number_list(text: str, field: str) -> np.ndarray:
    """'6,8,10' or 'start:stop:step' (stop included) as floats."""
    try:
        if ":" in text:
            start, stop, step = (float(part) for part in text.split(":"))
            if step <= 0:
                raise ValueError("step must be > 0")
            return np.arange(start, stop + 0.5 * step, step)
        return np.array([float(part) for part in text.split(",") if part.strip()])
    except ValueError as error:
        _fail(f"{field} = {text!r} is invalid: allowed a list '6,8,10' or a range 'start:stop:step' ({error})")


@app.command()
def polar(
    yacht: YachtArgument = None,
    tws: Annotated[str, typer.Option("--tws", help="True wind speeds at 10 m [kn]: '6,8,10' or '6:20:2'.")] = (
        "6,8,10,12,14,16,20"
    ),
    twa: Annotated[str, typer.Option("--twa", help="True wind angles [deg]: '40:180:10' or a list.")] = "40:180:10",
    hydro: HydroOption = "dsyhs",
    sails: SailsOption = "empirical",
    output: OutputOption = Path("boatsim-output"),
    as_json: JsonOption = False,
) -> None:
    """Velocity polar: netCDF, CSV, the TWA x TWS polar file of navigation software, and the polar diagram."""

    def action() -> None:
        from boatsim.io.polar import write_navigation_polar, write_polar_csv
        from boatsim.plots.polar import polar_figure
        from boatsim.sailing.polar import velocity_polar
        from boatsim.sailing.vpp import check_wind

        speeds, angles = _number_list(tws, "tws") * KNOT, np.radians(_number_list(twa, "twa"))
        check_wind(speeds, angles)
        with _output_set(output, "polar", source=str(yacht or "First Class 8")) as outputs:
            prediction = _velocity_prediction(yacht, hydro, sails, quiet=as_json)
            progress = Progress(TextColumn("polar"), BarColumn(), TextColumn("{task.completed}/{task.total} stages"),
                                TimeElapsedColumn(), console=console, disable=as_json)  # fmt: skip
            with progress:
                task = progress.add_task("polar", total=1)

                def advance(done: int, total: int) -> None:
                    progress.update(task, completed=done, total=total)

                result = velocity_polar(prediction, speeds, angles, progress=advance)
            write_dataset(result, outputs.path("polar.nc"))
            write_polar_csv(result, outputs.path("polar.csv"))
            write_navigation_polar(result, outputs.path("polar.pol"))
            polar_figure(result, outputs.path("polar.png"))
        names = {"netcdf": "polar.nc", "csv": "polar.csv", "navigation_polar": "polar.pol", "figure": "polar.png"}
        files = {kind: str(outputs.final_path(name)) for kind, name in names.items()}
        failed = int(np.sum(result.reason.values != "converged"))
        summary = {"yacht": result.attrs["yacht"], "hydrodynamic_surface": result.attrs["hydrodynamic_surface"],
                   "sail_model": result.attrs["sail_model"],
                   "empirical_sail_sets": result.attrs["empirical_sail_sets"],
                   "cases": int(result.boat_speed.size), "cases_without_equilibrium": failed,
                   "true_wind_speed_kn": (result.true_wind_speed.values / KNOT).tolist(),
                   "beat_angle_deg": np.degrees(result.beat_angle.values).tolist(),
                   "beat_vmg_kn": (result.beat_vmg.values / KNOT).tolist(),
                   "run_angle_deg": np.degrees(result.run_angle.values).tolist(),
                   "run_vmg_kn": (result.run_vmg.values / KNOT).tolist(),
                   "compute_seconds": result.attrs["compute_seconds"], "files": files,
                   "run_id": outputs.run_id}  # fmt: skip
        if as_json:
            _emit_json(summary)
            return
        rows = [(key.replace("_", " "), _format_value(value)) for key, value in summary.items()]
        _print_table("velocity polar", rows)

    _run(action)


def _roux_2004_study(output: Path, hydro: str, *, as_json: bool) -> None:
    """``boatsim study roux-2004``: the reference's First Class 8 case, its figures and report."""
    from boatsim.io.surface_cache import cached_surfaces, default_cache_directory
    from boatsim.plots.polar import roux_2004_figures
    from boatsim.studies.roux2004 import roux_2004_case, roux_2004_report

    if hydro not in ("dsyhs", "panel"):
        _fail(f"hydro = {hydro!r} is invalid: allowed 'dsyhs' or 'panel'")
    tables = _sail_table_source(default_cache_directory() / "sail-tables", quiet=as_json)
    with _output_set(output, "roux-2004", source=f"study roux-2004 --hydro {hydro}") as outputs:
        with console.status("running the Roux et al. (2004) case", spinner="dots") if not as_json else nullcontext():
            case = roux_2004_case(hydro=hydro, surfaces=cached_surfaces(), sail_tables=tables)
        for name, dataset in case["datasets"].items():
            write_dataset(dataset, outputs.path(f"roux_2004_{name}.nc"))
        staged = roux_2004_figures(case, outputs.staging)
        figures = {name: str(outputs.final_path(outputs.path(Path(path).name).name)) for name, path in staged.items()}
        text = roux_2004_report(case, figures)
        outputs.path("roux-2004.md").write_text(text)
        outputs.path("roux-2004.json").write_text(strict_json(case["summary"]) + "\n")
    if as_json:
        _emit_json(case["summary"])
    else:
        Console().print(text)


def _log_to_standard_error() -> None:
    """Send the libraries' log records to standard error, one line each.

    A root logger without handlers lets capytaine's import install one on standard output, whose records
    (such as its first-use tabulation notice) would then interleave with the JSON the commands print there.
    """
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
    logging.basicConfig(level=logging.WARNING, handlers=[handler])


def main() -> None:
    """Entry point of the console script: one-line warnings and log records on standard error, and signals
    that clean up before exiting."""
    warnings.showwarning = _show_warning
    _log_to_standard_error()
    with signals_raise():
        app()
