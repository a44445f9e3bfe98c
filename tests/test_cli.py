"""The command line as a user meets it: presets, scenario files, JSON output and one-line errors."""

import json
import math
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import trimesh
from typer.testing import CliRunner

from boatsim import cli
from boatsim.io.output_set import RUN_ID_KEY, verified_output_set

ROOT = Path(__file__).resolve().parents[1]


def boatsim(*arguments: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", "from boatsim.cli import main; main()", *arguments],
        capture_output=True, text=True, cwd=cwd, timeout=600,
    )  # fmt: skip


def in_process(*arguments: str):
    """Run a command in this process (no interpreter start-up): exit code and standard error."""
    return CliRunner().invoke(cli.app, list(arguments))


def assert_one_line_error(result, *fragments: str) -> None:
    """Exit status 2, no traceback, and exactly one ``error:`` line (notes and warnings may precede it)."""
    code = result.returncode if hasattr(result, "returncode") else result.exit_code
    assert code == 2, result.stderr
    assert "Traceback" not in result.stderr
    lines = [line for line in result.stderr.strip().splitlines() if line.strip()]
    assert all(line.startswith(("error:", "note:", "warning:")) for line in lines), lines
    errors = [line for line in lines if line.startswith("error:")]
    assert len(errors) == 1, lines
    for fragment in fragments:
        assert fragment in errors[0]


def strict(text: str) -> dict:
    """Parse JSON as a strict parser does: NaN and Infinity are not JSON."""

    def refuse(constant: str) -> None:
        raise ValueError(f"{constant} is not JSON")

    return json.loads(text, parse_constant=refuse)


def numbers(value, path=()):
    """(key path, number) of every number in a JSON document."""
    if isinstance(value, dict):
        for key, item in value.items():
            yield from numbers(item, (*path, key))
    elif isinstance(value, list):
        for item in value:
            yield from numbers(item, path)
    elif isinstance(value, int | float) and not isinstance(value, bool):
        yield path, value


def assert_every_number_has_a_unit(summary: dict) -> None:
    units = summary["units"]
    for path, _ in numbers({key: value for key, value in summary.items() if key != "units"}):
        assert any(key in units for key in path), f"{'.'.join(path)} has no unit"


def test_race_on_the_default_preset_writes_results_and_a_json_summary(tmp_path):
    result = boatsim("race", "--preset", "1x", "--output", str(tmp_path / "out"), "--json", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    summary = strict(result.stdout)
    assert 390.0 < summary["race_time"] < 405.0
    assert summary["units"]["race_time"] == "s" and summary["units"]["work"] == "J"
    assert_every_number_has_a_unit(summary)
    files = verified_output_set(tmp_path / "out", "race")
    assert sorted(files) == ["race.nc", "race.png", "race_energy.png", "race_strokes.nc"]
    assert json.loads((tmp_path / "out" / "race.manifest.json").read_text())[RUN_ID_KEY] == summary["run_id"]
    # no temporary file is left beside the results
    assert not [p for p in (tmp_path / "out").iterdir() if p.name.startswith(".")]


def test_a_race_too_short_for_a_whole_stroke_gives_strict_json_with_null_and_its_reason(tmp_path):
    scenario = tmp_path / "short.toml"
    scenario.write_text("[boat]\npreset = '1x'\n[race]\ndistance = 1.0\n")
    result = boatsim("race", str(scenario), "--output", str(tmp_path / "out"), "--json", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    summary = strict(result.stdout)
    assert summary["mean_heave_amplitude"] is None
    assert "no complete stroke" in summary["nulls"]["mean_heave_amplitude"]
    assert 0.0 < summary["race_time"] < 5.0


def test_stroke_and_hull_commands_print_human_tables(tmp_path):
    stroke = boatsim("stroke", str(ROOT / "scenarios" / "1x.toml"), "--output", str(tmp_path / "s"), cwd=tmp_path)
    assert stroke.returncode == 0, stroke.stderr
    assert "mean speed" in stroke.stdout and "converged" in stroke.stdout
    hull = boatsim("hull", "--preset", "2x", cwd=tmp_path)
    assert hull.returncode == 0, hull.stderr
    assert "draft" in hull.stdout


def test_the_hull_summary_in_json_gives_the_unit_of_every_number(tmp_path):
    result = in_process("hull", "--preset", "2x", "--json")
    assert result.exit_code == 0, result.stderr
    summary = strict(result.stdout)
    assert summary["units"]["draft"] == "m" and summary["units"]["trim_deg"] == "deg"
    assert summary["units"]["displaced_volume"] == "m^3" and summary["units"]["faces"] == "1"
    assert_every_number_has_a_unit(summary)


def test_an_empty_scenario_file_states_the_defaults_it_rows(tmp_path):
    scenario = tmp_path / "empty.toml"
    scenario.write_text("")
    result = in_process("stroke", str(scenario), "--output", str(tmp_path / "out"), "--json")
    assert result.exit_code == 0, result.stderr
    notes = [line for line in result.stderr.splitlines() if line.startswith("note:")]
    assert [note.split(":")[1].strip().split(" ")[1] for note in notes] == ["[boat]", "[crew]", "[stroke]"]
    assert strict(result.stdout)["notes"] == [note.removeprefix("note: ") for note in notes]


@pytest.mark.parametrize(
    ("text", "fragments"),
    [
        ("[boat]\npreset = '1x'\ncolour = 'red'\n", ("unknown key 'colour'", "[boat]")),
        ("[stroke]\nrate_spm = 0.0\n", ("stroke.rate_spm = 0.0", "[6, 60] strokes/min")),
        ("[crew]\nbody_mass = -80.0\n", ("crew.body_mass = -80.0", "[30, 150] kg")),
        ("[technique]\nslide_length = 0.6\n[stroke]\ndrive_fraction = 1.3\n", ("stroke.drive_fraction", "(0, 1)")),
        ("[boat]\npreset = '9x'\n", ("boat.preset", '"9x"')),
        ("[boat\npreset = '1x'\n", ("not valid TOML",)),
        ("name = '8+ heavyweight men'\n", ("name", 'preset = "8+"')),
        ("[boat]\npreset = '1x'\nrig = 'bucket'\n", ("boat.rig", "sculled")),
        ("seats = []\n", ("seats = []",)),
        ("seats = 5\n", ("seats = 5", "array of tables")),
        ("[crew]\nbody_mass = {a = 1}\n", ("crew.body_mass = { a = 1 }", "a number")),
        ("[boat]\npreset = '2-'\n[[seats]]\nside = 'port'\n[[seats]]\nside = 'port'\n", ("seats[0].side", "dof = 6")),
        ("[solver]\nmax_strokes = inf\n", ("solver.max_strokes = inf",)),
        ("[solver]\nmax_strokes = nan\n", ("solver.max_strokes = nan",)),
        ("[solver]\nmax_strokes = -5\n", ("solver.max_strokes = -5",)),
        ("[stroke]\nrate_spm = 36.0\ndrive_fraction = 0.99\n", ("stroke.drive_fraction = 0.99", "recovery")),
        (
            "[radiation]\nmodel = 'constant'\nadded_mass = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"
            "damping = [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]\n",
            ("radiation.damping", "passive"),
        ),
        ("[boat]\npreset = '2x'\n[crew]\nbody_mass = 141.0\n", ("crew.body_mass = 141.0", "freeboard")),
        ("[stroke]\nrate_spm = 36.0\npeak_force = 1e8\n", ("stroke.peak_force = 100000000.0", "<= ")),
        ("[stroke]\nrate_spm = 36.0\ndrive_fraction = 0.01\n", ("stroke.drive_fraction = 0.01", ">= ")),
    ],
)
def test_a_wrong_scenario_value_stops_with_one_line_naming_the_field(tmp_path, text, fragments):
    scenario = tmp_path / "mine.toml"
    scenario.write_text(text)
    result = in_process("stroke", str(scenario), "--output", str(tmp_path / "out"))
    assert_one_line_error(result, *fragments)
    assert not (tmp_path / "out").exists()


def test_the_console_script_prints_a_scenario_error_and_a_warning_as_single_lines(tmp_path):
    scenario = tmp_path / "plan.toml"
    scenario.write_text(
        "name = '8+ trial'\n[boat]\npreset = '1x'\n"
        "[race]\ndistance = 2000.0\n[[race.segments]]\nstart = 0.0\nrate_spm = 0.0\npeak_force = 400.0\n"
    )
    result = boatsim("race", str(scenario), "--output", str(tmp_path / "out"), cwd=tmp_path)
    assert_one_line_error(result, "race.segments[0].rate_spm = 0.0", "[6, 60] strokes/min")
    assert any(line.startswith('warning: name = "8+ trial" names the 8+') for line in result.stderr.splitlines())


@pytest.mark.parametrize(
    ("content", "fragments"),
    [
        (b"\x89PNG\r\n\x1a\n\x00\x00", ("picture.toml", "binary")),
        ('name = "caf\xe9"\n'.encode("latin-1"), ("picture.toml", "not UTF-8")),
    ],
)
def test_a_file_that_is_not_utf8_text_is_named(tmp_path, content, fragments):
    (tmp_path / "picture.toml").write_bytes(content)
    assert_one_line_error(in_process("race", str(tmp_path / "picture.toml")), *fragments)


def test_an_output_location_that_cannot_be_written_is_refused_before_the_model_is_built(tmp_path, monkeypatch):
    def no_model(*arguments, **options):
        raise AssertionError("the model was built before the output location was checked")

    monkeypatch.setattr(cli, "_model", no_model)
    (tmp_path / "taken").write_text("a file where the directory should go")
    for output in (tmp_path / "taken", tmp_path / "taken" / "out"):
        result = in_process("race", "--preset", "1x", "--output", str(output))
        assert_one_line_error(result, str(output.name))


def test_sigterm_while_a_race_writes_its_files_leaves_the_previous_set_and_no_temporary(tmp_path):
    """The test waits until the run has staged a file (the simulation is over, the writing has begun), then
    sends SIGTERM: the run must exit with 128 + 15 and leave the previous set, whole, and nothing hidden."""
    import matplotlib.pyplot as plt
    import numpy as np
    import xarray as xr

    from boatsim.plots.figure import save_figure

    out = tmp_path / "out"
    with cli.OutputSet(out, "race") as previous:
        for name in ("race.nc", "race_strokes.nc"):
            cli.write_dataset(xr.Dataset({"x": ("t", np.zeros(3))}), previous.path(name))
        save_figure(plt.subplots()[0], previous.path("race.png"))
    before = {path.name: path.read_bytes() for path in out.iterdir()}
    scenario = tmp_path / "short.toml"
    scenario.write_text("[boat]\npreset = '1x'\n[race]\ndistance = 20.0\n")
    command = [sys.executable, "-c", "from boatsim.cli import main; main()", "race", str(scenario), "-o", str(out)]
    run = subprocess.Popen(command, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 600
    while run.poll() is None and not list(out.glob(".boatsim-race-*.partial/*")):
        assert time.monotonic() < deadline
        time.sleep(0.002)
    run.send_signal(signal.SIGTERM)
    _, stderr = run.communicate(timeout=120)
    assert run.returncode == 128 + signal.SIGTERM, stderr
    assert_one_line_error(subprocess.CompletedProcess(command, 2, "", stderr), "interrupted by SIGTERM")
    assert {path.name: path.read_bytes() for path in out.iterdir()} == before
    assert set(verified_output_set(out, "race")) == {"race.nc", "race_strokes.nc", "race.png"}


def test_a_mesh_with_inward_normals_or_a_hole_is_refused(tmp_path):
    box = trimesh.creation.box(extents=(2.0, 0.5, 0.3))
    inward = trimesh.Trimesh(vertices=box.vertices, faces=box.faces[:, ::-1], process=False)
    inward.export(tmp_path / "inward.stl")
    assert_one_line_error(boatsim("hull", str(tmp_path / "inward.stl"), cwd=tmp_path), "inwards")
    bottom = box.faces[box.face_normals[:, 2] < -0.5]
    holed = trimesh.Trimesh(vertices=box.vertices, faces=[f for f in box.faces.tolist() if f not in bottom.tolist()])
    holed.export(tmp_path / "holed.obj")
    assert_one_line_error(boatsim("hull", str(tmp_path / "holed.obj"), cwd=tmp_path), "hole")


def test_a_boat_that_sinks_is_reported(tmp_path):
    box = trimesh.creation.box(extents=(2.0, 0.5, 0.3))
    box.export(tmp_path / "small.stl")
    result = boatsim("hull", str(tmp_path / "small.stl"), "--mass", "1000", cwd=tmp_path)
    assert_one_line_error(result, "sinks")


def test_readme_starts_with_the_two_commands_and_ci_runs_the_test_command():
    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```bash\n(.*?)\n```", readme, re.S)
    assert blocks[0].strip() == "pip install . && boatsim race --preset 1x --output results"
    assert "pytest" in blocks[1]
    assert blocks[1].strip() in (ROOT / ".ci" / "run").read_text()


def test_readme_python_example_runs():
    readme = (ROOT / "README.md").read_text()
    example = re.findall(r"```python\n(.*?)\n```", readme, re.S)[0]
    namespace: dict = {}
    exec(compile(example, "README.md", "exec"), namespace)  # noqa: S102 - the documented example itself
    assert 390.0 < namespace["result"].time < 405.0


def test_a_measured_force_curve_drives_the_stroke(tmp_path):
    csv = ROOT / "src" / "boatsim" / "data" / "example_oarlock_force.csv"
    scenario = tmp_path / "measured.toml"
    scenario.write_text(f"[force_profile]\nkind = 'tabulated'\ncsv = '{csv}'\n[stroke]\nrate_spm = 30.0\n")
    result = boatsim("stroke", str(scenario), "--output", str(tmp_path / "out"), "--json", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["mean_speed"] > 3.0


def test_a_force_that_breaks_the_integration_is_reported_at_load_without_output(tmp_path):
    scenario = tmp_path / "violent.toml"
    scenario.write_text("[stroke]\nrate_spm = 30.0\npeak_force = 200000.0\n")
    result = boatsim("stroke", str(scenario), "--output", str(tmp_path / "out"), cwd=tmp_path)
    assert_one_line_error(result, "stroke.peak_force = 200000.0", "hydrostatic table")
    assert not (tmp_path / "out").exists()


def test_study_command_writes_the_report_of_a_reference_study(tmp_path):
    result = boatsim("study", "heavy-vs-light", "--output", str(tmp_path / "out"), "--json", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["study"] == "heavy_versus_light_single"
    assert (tmp_path / "out" / "heavy-vs-light.md").read_text().startswith("#")
    assert_one_line_error(boatsim("study", "sprint", cwd=tmp_path), "study", "heavy-vs-light")


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_hull_radiation_report_writes_coefficients_and_their_figure(tmp_path):
    from boatsim.geometry.shells import wigley_hull_mesh

    wigley_hull_mesh(2.0, 0.2, 0.1, freeboard=0.1, n_x=24, n_z=4).to_file(tmp_path / "wigley.obj")
    # capytaine tabulates its Green function on first use and logs it: the JSON on stdout must stay clean
    env_cache = {"BOATSIM_CACHE": str(tmp_path / "cache"), "CAPYTAINE_CACHE_DIR": str(tmp_path / "capytaine")}
    result = subprocess.run(
        [sys.executable, "-c", "from boatsim.cli import main; main()", "hull", str(tmp_path / "wigley.obj"),
         "--mass", "20", "--radiation", "--output", str(tmp_path / "out"), "--json"],
        capture_output=True, text=True, cwd=tmp_path, timeout=600, env={**os.environ, **env_cache},
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    summary = strict(result.stdout)
    assert summary["radiation_min_damping_eigenvalue"] > -1e-3
    assert_every_number_has_a_unit(summary)
    # the grid contains the fundamental of the default 36 strokes/min exactly
    assert summary["radiation_frequency"] == pytest.approx(2 * math.pi * 36 / 60, rel=1e-12)
    assert summary["units"]["added_mass_pitch"] == "kg m^2" and summary["units"]["radiation_damping_heave"] == "kg/s"
    # heave added mass of a slender hull is of the order of its displaced mass; damping is passive
    assert 0.2 * 20.0 < summary["added_mass_heave"] < 5 * 20.0
    assert all(summary[f"radiation_damping_{dof}"] >= 0.0 for dof in ("surge", "heave", "pitch"))
    assert set(verified_output_set(tmp_path / "out", "radiation")) == {"radiation.nc", "radiation.png"}


def test_a_six_dof_race_of_a_sweep_scenario_with_a_crew_table_and_bucket_rig(tmp_path):
    """``dof = 6``, ``[boat] rig``, per-seat sides and technique, ``[control]``: the race stays upright and
    on course and writes the roll/yaw/sway figure beside the results."""
    scenario = tmp_path / "pair.toml"
    scenario.write_text(
        "dof = 6\n[boat]\npreset = '2-'\n"
        "[[seats]]\nbody_mass = 88.0\nheight = 1.90\nside = 'port'\nslide_length = 0.70\n"
        "[[seats]]\nbody_mass = 96.0\nheight = 1.96\nside = 'starboard'\nforce_scale = 1.05\n"
        "[control]\nroll_gain = 1800.0\nheading_deg = 0.0\nsteering = 'per_stroke'\n"
        "[race]\ndistance = 500.0\n[[race.segments]]\nstart = 0.0\nrate_spm = 38.0\npeak_force = 650.0\n"
    )
    result = boatsim("race", str(scenario), "--output", str(tmp_path / "out"), "--json", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    assert summary["max_abs_roll"] < 0.035  # rad, 2 deg
    assert (tmp_path / "out" / "race_lateral.png").stat().st_size > 0


@pytest.mark.parametrize(
    ("arguments", "fragments"),
    [
        (("race", "--preset", "1x", "--dof", "5"), ("--dof = 5",)),
        (("race", "--preset", "9x"), ("--preset = '9x'",)),
        (("hull", "--preset", "1x", "--rate", "100"), ("--rate = 100", "[6, 60] strokes/min")),
        (("hull", "--preset", "1x", "--mass", "-3"), ("--mass = -3",)),
        (("hull", "--preset", "1x", "--length-unit", "in"), ("--length-unit = 'in'",)),
    ],
)
def test_a_wrong_model_choice_stops_with_one_line(tmp_path, arguments, fragments):
    assert_one_line_error(boatsim(*arguments, "--output", str(tmp_path / "out"), cwd=tmp_path), *fragments)


@pytest.mark.parametrize(
    ("text", "fragments"),
    [
        ("dof = 6\n[boat]\npreset = '2-'\n[[seats]]\nside = 'left'\n[[seats]]\nside = 'port'\n", ("seats[0]", "left")),
        ("[[seats]]\nside = 'port'\n", ("seats[0].side", "sculler")),
        ("dof = 6\n[control]\nroll_gain = -5.0\n", ("control.roll_gain",)),
        ("dof = 6\n[control]\nsteering = 'sometimes'\n", ("control.steering", "per_stroke")),
    ],
)
def test_a_wrong_six_dof_scenario_value_stops_with_one_line(tmp_path, text, fragments):
    scenario = tmp_path / "mine.toml"
    scenario.write_text(text)
    result = in_process("race", str(scenario), "--output", str(tmp_path / "out"))
    assert_one_line_error(result, *fragments)


def broken_meshes(directory: Path) -> dict[str, Path]:
    """Mesh files a user might pass: unread formats, garbage in a read format, NaN vertices, a line, centimetres."""
    box = trimesh.creation.box(extents=(2.0, 0.5, 0.3))
    files = {
        "hull.txt": b"0 0 0\n1 0 0\n",
        "hull.step": b"ISO-10303-21;\nHEADER;\n",
        "garbage.stl": bytes(range(256)) * 2,
        "garbage.obj": bytes(range(256)) * 2,
        "words.obj": b"v 1 2\nf a b c\n",
        "empty.stl": b"solid x\nendsolid x\n",
    }
    for name, payload in files.items():
        (directory / name).write_bytes(payload)
    vertices = box.vertices.copy()
    vertices[0, 0], vertices[3, 2] = math.nan, math.inf
    lines = [f"v {x} {y} {z}" for x, y, z in vertices] + [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in box.faces]
    (directory / "nan.obj").write_text("\n".join(lines) + "\n")
    (directory / "line.obj").write_text("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\n")
    trimesh.Trimesh(box.vertices * 100.0, box.faces).export(directory / "box_cm.stl")
    return {path.name: path for path in directory.iterdir()}


@pytest.mark.parametrize(
    ("name", "fragments"),
    [
        ("hull.txt", ("plain text format is not read", "STL, OBJ, PLY")),
        ("hull.step", ("STEP (CAD) format is not read", "STL, OBJ, PLY")),
        ("garbage.stl", ("not a valid STL file",)),
        ("garbage.obj", ("not a valid OBJ file",)),
        ("words.obj", ("not a valid OBJ file",)),
        ("empty.stl", ("holds no triangles",)),
        ("nan.obj", ("2 of 8 vertices have non-finite coordinates",)),
        ("line.obj", ("degenerate",)),
        ("box_cm.stl", ("looks like centimetres", "length_unit='cm'")),
    ],
)
def test_every_broken_mesh_is_told_in_one_line_what_is_wrong(tmp_path, name, fragments):
    path = broken_meshes(tmp_path)[name]
    assert_one_line_error(in_process("hull", str(path)), *fragments)


def test_a_mesh_over_fifty_thousand_faces_shows_its_progress(tmp_path, monkeypatch):
    from rich.console import Console

    sphere = trimesh.creation.icosphere(subdivisions=6, radius=1.0)  # 81920 faces
    sphere.export(tmp_path / "sphere.stl")
    shown = Console(file=open(tmp_path / "terminal.txt", "w"), force_terminal=True, width=120)  # noqa: SIM115
    monkeypatch.setattr(cli, "console", shown)
    result = in_process("hull", str(tmp_path / "sphere.stl"))
    shown.file.close()
    assert result.exit_code == 0, result.stderr
    terminal = (tmp_path / "terminal.txt").read_text()
    assert "81920 faces: geometric checks" in terminal and "1 / 1" in terminal
