"""The hydrodynamic surface: grids, splines (vectorised, with derivatives), the cache and the yacht-hydro study."""

import dataclasses
import math
import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from scipy.interpolate import CubicSpline

from boatsim.errors import CacheError, InputError
from boatsim.geometry.yacht import first_class_8
from boatsim.hydro.dsyhs import RegressionRangeWarning
from boatsim.io.netcdf import write_dataset
from boatsim.io.surface_cache import load_or_compute_surface, surface_cache_key
from boatsim.io.yacht import load_yacht
from boatsim.plots.sailing import hydro_surface_figure, pressure_and_waves_figure, wave_resistance_figure
from boatsim.sailing import HydroSurface, PanelSettings, SurfaceGrid, compute_surface, interpolation_error
from boatsim.sailing.hydro_surface import COARSE_PANELS, SURFACE_FORCES, panel_forces, panel_resolution
from boatsim.studies.yacht_hydro import yacht_hydro_study
from boatsim.water import SEA_WATER_15C

WATER = SEA_WATER_15C
SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "yachts" / "first_class_8.toml"
COARSE = PanelSettings(n_stations=8, n_below=2, keel_panels=(3, 2), rudder_panels=(2, 1))
TINY_GRID = SurfaceGrid(
    speeds=(0.0, 2.5), leeways=(0.0, math.radians(5.0)), heels=(math.radians(-5.0), math.radians(5.0))
)


def test_reference_grid_spans_the_reference_domain():
    # Roux et al. (2004), section 5: 0 <= U <= 6 m/s, 0 <= leeway <= 10 deg, -10 <= heel <= 10 deg
    grid = SurfaceGrid.reference()
    assert grid.speeds[0] == 0.0 and grid.speeds[-1] == 6.0
    assert math.degrees(grid.leeways[-1]) == pytest.approx(10.0)
    assert math.degrees(grid.heels[0]) == pytest.approx(-10.0)
    with pytest.raises(InputError, match="grid.speeds"):
        SurfaceGrid(speeds=(2.0, 1.0), leeways=(0.0, 0.1), heels=(0.0, 0.1))
    with pytest.raises(InputError, match="grid.heels"):
        SurfaceGrid(speeds=(0.0, 1.0), leeways=(0.0, 0.1), heels=(0.0, 5.0))
    with pytest.raises(InputError, match="panels.submergence"):
        PanelSettings(submergence=-0.1)


def test_spline_reproduces_the_nodes_and_cubic_functions_exactly():
    # not-a-knot cubic splines reproduce a cubic in speed and quadratics in the angles exactly
    grid = SurfaceGrid(
        speeds=tuple(np.linspace(0.0, 6.0, 5)),
        leeways=tuple(np.radians([0.0, 4.0, 8.0, 10.0])),
        heels=(-0.2, 0.0, 0.1, 0.2),
    )
    s, b, h = np.meshgrid(grid.speeds, grid.leeways, grid.heels, indexing="ij")

    def field(s, b, h):
        return 3.0 * s**3 - s * b + 20.0 * b**2 * s + 5.0 * h**2 - h

    values = field(s, b, h)
    data = {
        name: (("speed", "leeway", "heel"), values)
        for name in ("resistance", "side_force", "heel_moment", "yaw_moment")
    }
    dataset = xr.Dataset(
        data, coords={"speed": list(grid.speeds), "leeway": list(grid.leeways), "heel": list(grid.heels)}
    )
    spline = HydroSurface(dataset)
    assert spline(grid.speeds[2], grid.leeways[1], grid.heels[3]) == pytest.approx(values[2, 1, 3], rel=1e-12)
    for point in ((1.3, 0.05, -0.07), (4.9, 0.16, 0.15)):
        assert spline(*point) == pytest.approx(field(*point), rel=1e-10)


def sequential_splines(dataset: xr.Dataset, name: str, speed: float, leeway: float, heel: float) -> float:
    """The definition of the surface's spline: not-a-knot cubic splines along heel, then leeway, then speed."""
    axes = [dataset[axis].values for axis in ("speed", "leeway", "heel")]
    along_heel = CubicSpline(axes[2], dataset[name].values, axis=2)(heel)
    along_leeway = CubicSpline(axes[1], along_heel, axis=1)(leeway)
    return float(CubicSpline(axes[0], along_leeway, axis=0)(speed))


@pytest.mark.parametrize("shape", [(7, 3, 5), (2, 4, 3), (5, 2, 2)])
def test_vectorised_spline_is_the_sequential_not_a_knot_splines_to_rounding(shape):
    """The precomputed tensor-product B-spline equals the one-axis-after-the-other cubic splines (a parabola on 3
    nodes, a line on 2) at random points in and beyond the grid, to rounding (1e-12 of the largest value)."""
    rng = np.random.default_rng(7)
    coords = {
        "speed": np.sort(rng.uniform(0.0, 6.0, shape[0])),
        "leeway": np.sort(rng.uniform(0.0, 0.18, shape[1])),
        "heel": np.sort(rng.uniform(-0.18, 0.18, shape[2])),
    }
    dataset = xr.Dataset(
        {name: (tuple(coords), rng.normal(size=shape) * 100.0) for name in SURFACE_FORCES}, coords=coords
    )
    surface = HydroSurface(dataset)
    points = np.column_stack(
        [rng.uniform(-0.2 * np.ptp(v) + v[0], v[-1] + 0.2 * np.ptp(v), 40) for v in coords.values()]
    )
    values = surface.evaluate(None, points[:, 0], points[:, 1], points[:, 2])
    assert values.shape == (40, len(SURFACE_FORCES))
    for column, name in enumerate(SURFACE_FORCES):
        scale = np.abs(dataset[name].values).max()
        expected = np.array([sequential_splines(dataset, name, *point) for point in points])
        assert np.abs(values[:, column] - expected).max() < 1e-12 * scale
        assert surface(*points[3], name) == pytest.approx(expected[3], rel=1e-12, abs=1e-12 * scale)


def test_spline_derivatives_are_those_of_the_polynomial_it_reproduces():
    """On a field cubic in speed and quadratic in the angles the spline is exact, so are its first derivatives."""
    speeds, leeways = np.linspace(0.0, 6.0, 5), np.radians([0.0, 4.0, 8.0, 10.0])
    heels = np.array([-0.2, 0.0, 0.1, 0.2])
    s, b, h = np.meshgrid(speeds, leeways, heels, indexing="ij")
    field = 3.0 * s**3 - s * b + 20.0 * b**2 * s + 5.0 * h**2 - h
    dataset = xr.Dataset(
        {"resistance": (("speed", "leeway", "heel"), field), "side_force": (("speed", "leeway", "heel"), -field)},
        coords={"speed": speeds, "leeway": leeways, "heel": heels},
    )
    surface = HydroSurface(dataset, names=("resistance", "side_force"))
    speed, leeway, heel = np.array([1.3, 4.9, 7.0]), np.array([0.05, 0.16, 0.2]), np.array([-0.07, 0.15, 0.3])
    values, gradient = surface.evaluate(("side_force", "resistance"), speed, leeway, heel, derivatives=True)
    assert values.shape == (3, 2) and gradient.shape == (3, 2, 3)
    exact = np.stack(
        [9.0 * speed**2 - leeway + 20.0 * leeway**2, -speed + 40.0 * leeway * speed, 10.0 * heel - 1.0], axis=-1
    )
    scale = np.abs(exact).max()
    assert np.abs(gradient[:, 1] - exact).max() < 1e-10 * scale
    assert np.abs(gradient[:, 0] + exact).max() < 1e-10 * scale
    with pytest.raises(InputError, match="names"):
        surface.evaluate(("yaw_moment",), 1.0, 0.0, 0.0)


def test_dsyhs_surface_interpolation_error_off_the_grid():
    # the DSYHS forces are smooth in leeway and heel: a 7 x 3 x 5 grid splines them to a few percent
    yacht = first_class_8()
    grid = SurfaceGrid.reference()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RegressionRangeWarning)
        surface = compute_surface(yacht, grid, WATER, method="dsyhs")
    assert set(surface.data_vars) >= {"resistance", "side_force", "heel_moment", "yaw_moment"}
    for variable in surface.data_vars.values():
        assert variable.attrs["units"] and variable.attrs["long_name"]
    check = interpolation_error(
        HydroSurface(surface), yacht, WATER, np.array([[2.5, 0.09, 0.09], [4.5, 0.04, -0.13]]), method="dsyhs"
    )
    # the side force is linear in leeway and smooth in speed: spline error below 2 % of the surface's largest
    assert float(check.side_force_relative_error.max()) < 0.02
    assert float(check.resistance_relative_error.max()) < 0.05


def test_panel_surface_symmetries_and_cache(tmp_path):
    yacht = first_class_8()
    surface, path, cached = load_or_compute_surface(yacht, TINY_GRID, WATER, tmp_path, settings=COARSE)
    assert not cached and path.is_file() and surface.attrs["failures"] == "none"
    assert surface.attrs["resolution"] == "custom"  # neither the default panels nor the --quick ones
    # at rest every force vanishes; at zero leeway the heel to port and to starboard are mirror images
    assert np.all(surface.resistance.sel(speed=0.0).values == 0.0)
    upright = surface.isel(speed=1, leeway=0)
    # (to 1e-4: the Green function's local quadrature marches from -u to +u, not mirror-symmetrically)
    assert upright.side_force.values[0] == pytest.approx(-upright.side_force.values[1], rel=1e-4)
    assert upright.resistance.values[0] == pytest.approx(upright.resistance.values[1], rel=1e-4)
    # the bow to port makes the keel lift to port
    assert float(surface.side_force.isel(speed=1, leeway=1).mean()) > 0.0
    again, _, cached = load_or_compute_surface(yacht, TINY_GRID, WATER, tmp_path, settings=COARSE)
    assert cached and again.identical(surface)
    # a cache file with another key is refused
    surface.attrs["cache_key"] = "0" * 64
    surface.to_netcdf(path, engine="netcdf4")
    with pytest.raises(CacheError, match="key"):
        load_or_compute_surface(yacht, TINY_GRID, WATER, tmp_path, settings=COARSE)


def test_surface_over_two_worker_processes_is_the_one_process_surface():
    # the grid points shared by two processes give the same numbers and warnings (6 m/s is beyond the DSYHS
    # range), and the progress reaches every point
    yacht, grid = first_class_8(), SurfaceGrid.coarse()
    reports = []
    alone = compute_surface(yacht, grid, WATER, method="dsyhs")
    shared = compute_surface(yacht, grid, WATER, method="dsyhs", workers=2, progress=lambda *done: reports.append(done))
    for name in SURFACE_FORCES:
        np.testing.assert_array_equal(shared[name].values, alone[name].values)
    assert shared.attrs["regression_warnings"] == alone.attrs["regression_warnings"] != "none"
    assert reports == [(done, 24) for done in range(1, 25)]
    with pytest.raises(InputError, match="workers"):
        compute_surface(yacht, grid, WATER, method="dsyhs", workers=0)


def test_quick_panels_are_labelled_coarse():
    assert panel_resolution(COARSE_PANELS) == "coarse"
    assert panel_resolution(PanelSettings()) == "default"
    assert panel_resolution(COARSE) == "custom"
    grid = SurfaceGrid.coarse()
    assert (grid.speeds[0], grid.speeds[-1], len(grid.speeds) * len(grid.leeways) * len(grid.heels)) == (0.0, 6.0, 24)


def test_surface_cache_key_holds_the_hull_and_not_the_sails():
    # the water's forces on the hull do not depend on the sails: new sails keep a panel surface of tens of minutes
    yacht = first_class_8()
    key = surface_cache_key(yacht, TINY_GRID, WATER, "panel", COARSE)
    rig = yacht.rig
    resailed = dataclasses.replace(yacht, rig=dataclasses.replace(rig, mainsail=rig.mainsail.scaled(0.8)))
    assert surface_cache_key(resailed, TINY_GRID, WATER, "panel", COARSE) == key
    assert surface_cache_key(dataclasses.replace(yacht, rig=None), TINY_GRID, WATER, "panel", COARSE) == key
    heavier = dataclasses.replace(yacht, keel_mass=yacht.keel_mass + 10.0)
    assert surface_cache_key(heavier, TINY_GRID, WATER, "panel", COARSE) != key


@pytest.mark.slow
def test_yacht_hydro_study_writes_everything(tmp_path):
    """The yacht-hydro command's pieces on a tiny grid: cached surfaces, the study, its files and figures."""
    yacht = load_yacht(SCENARIO)
    panel, _, cached = load_or_compute_surface(yacht, TINY_GRID, WATER, tmp_path, settings=COARSE)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RegressionRangeWarning)
        dsyhs, _, _ = load_or_compute_surface(yacht, TINY_GRID, WATER, tmp_path, method="dsyhs")
    froude = np.array([0.3, 0.45])
    study = yacht_hydro_study(yacht, panel, dsyhs, settings=COARSE, froude_numbers=froude, check_points=1)
    for name in ("check", "curve", "waves"):
        path = write_dataset(getattr(study, name), tmp_path / f"{name}.nc")
        assert xr.open_dataset(path, engine="netcdf4").attrs["boatsim_version"]
    figures = [
        wave_resistance_figure(study.curve, tmp_path / "curve.png"),
        hydro_surface_figure(panel, dsyhs, tmp_path / "surface.png"),
        pressure_and_waves_figure(study.waves, tmp_path / "waves.png"),
    ]
    for figure in figures:
        assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    summary = study.summary()
    assert summary["failures"] == "none"
    assert summary["panel_side_force_N"] > 0.0 and summary["dsyhs_side_force_N"] > 0.0
    waves = summary["figure_3_case"]
    assert 0.0 < waves["max_free_wave_elevation_m"] < np.inf and 0.0 < waves["max_near_field_elevation_m"] < np.inf
    assert not list(tmp_path.glob(".*"))  # no temporary files left behind
    _, _, cached = load_or_compute_surface(yacht, TINY_GRID, WATER, tmp_path, settings=COARSE)
    assert cached


@pytest.mark.slow
def test_yacht_wave_resistance_converges_with_panel_count():
    """The First Class 8 upright at 2.5 m/s (Fn 0.30): 240 hull panels (16 x 4), the default 496 (32 x 4), 1504
    (48 x 8) and 2016 (64 x 8). The far-field wave resistance settles (measured 100.53, 81.28, 80.34 and
    80.09 N): the default within 3 % of the finest, as PanelSettings states (1.5 %), 16 stations a quarter
    high; the near-field pressure drag closes on it (the gap shrinks with refinement, as it does at first order
    on the sphere)."""
    yacht = first_class_8()
    wave, near = [], []
    for n_stations, n_below in ((16, 4), (32, 4), (48, 8), (64, 8)):
        settings = PanelSettings(n_stations=n_stations, n_below=n_below)
        forces = panel_forces(yacht, 2.5, 0.0, 0.0, SEA_WATER_15C, settings)
        wave.append(forces["wave_resistance"])
        near.append(forces["near_field_resistance"])
    assert PanelSettings() == PanelSettings(n_stations=32, n_below=4)
    assert wave[1] == pytest.approx(wave[3], rel=0.03)
    assert wave[2] == pytest.approx(wave[3], rel=0.01)
    assert wave[0] > 1.2 * wave[3]
    gaps = [abs(w - n) / w for w, n in zip(wave, near, strict=True)]
    assert gaps[3] < gaps[0]
