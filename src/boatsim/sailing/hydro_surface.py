"""The hydrodynamic surface of a sailing yacht: forces and moments over (speed, leeway, heel), splined.

Following Roux et al. (2004), section 4, the hydrodynamic forces that a velocity prediction needs -- resistance
along the course, side force, heel and yaw moments -- are computed once on a grid of speed, leeway and heel
and synthesised by cubic splines, so that the coupling with the sails reads them instead of solving the flow.
Two methods fill the grid:

- ``"panel"``: the Neumann-Kelvin panel method of :mod:`boatsim.hydro.neumann_kelvin` on the yacht's panels
  (:mod:`boatsim.sailing.yacht_panels`): wave resistance from the Kochin function, induced resistance in the
  Trefftz plane, side force and moments from the pressure and the appendages' lift, plus ITTC-57 friction
  (Roux et al. 2004, Eq. 7) on the canoe body and appendages;
- ``"dsyhs"``: the Delft series regressions of :mod:`boatsim.hydro.dsyhs`, from main dimensions alone.

Surfaces are :class:`xarray.Dataset` objects on the coordinates ``speed`` [m/s], ``leeway`` [rad] and
``heel`` [rad]; :class:`HydroSurface` interpolates them with the tensor-product cubic spline that is not-a-knot
along each axis, evaluated at many points at once and with its first derivatives, and
:func:`interpolation_error` measures the spline against direct solves off the grid. Caching a surface on disk
is the edge's business (:mod:`boatsim.io.surface_cache`), as are yacht files (:mod:`boatsim.io.yacht`) and
figures (:mod:`boatsim.plots.sailing`); the report's computation is a study (:mod:`boatsim.studies.yacht_hydro`).

Frames and signs: the course frame has x along the velocity, y to port, z up; leeway turns the bow to
port of the course, heel lifts the port side (:func:`~boatsim.geometry.frames.course_rotation`).
Moments are about the course axes through the design-frame origin (midship on the design waterline).

References
----------
.. [1] Roux et al. (2004), "Sailing boat performance prediction", sections 2 and 4, Eq. 7 and 17-18,
   Figure 3; its domain 0 <= U <= 6 m/s, 0 <= leeway <= 10 deg, -10 <= heel <= 10 deg.
"""

from __future__ import annotations

import functools
import json
import multiprocessing
import time
import warnings
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass

import numpy as np
import xarray as xr
from scipy.interpolate import NdBSpline, make_interp_spline

from boatsim import __version__
from boatsim.errors import InputError
from boatsim.geometry.yacht import Yacht
from boatsim.hydro.dsyhs import CANOE_REYNOLDS_LENGTH_FACTOR, DsyhsModel, RegressionRangeWarning, ittc57_friction
from boatsim.hydro.neumann_kelvin import NeumannKelvinSolution, PanelModel, solve_neumann_kelvin
from boatsim.sailing.yacht_dsyhs import dsyhs_parameters
from boatsim.sailing.yacht_panels import yacht_panel_model
from boatsim.water import Water

SURFACE_FORCES = ("resistance", "side_force", "heel_moment", "yaw_moment")
"""The four quantities of the hypersurface of Roux et al. (2004), section 4."""

VARIABLES = {
    "resistance": ("N", "total resistance along the course, opposing the motion"),
    "side_force": ("N", "side force along the course-frame Y axis (to port)"),
    "heel_moment": ("N m", "moment about the course-frame X axis through the design-frame origin"),
    "yaw_moment": ("N m", "moment about the course-frame Z axis through the design-frame origin"),
    "wave_resistance": ("N", "wave resistance (panel: Kochin far field; DSYHS: residuary)"),
    "induced_resistance": ("N", "induced resistance"),
    "viscous_resistance": ("N", "ITTC-57 friction of canoe body and appendages"),
}
"""Variables of a surface dataset: units and long names."""

METHODS = ("panel", "dsyhs")
"""Methods that fill a surface."""

SURFACE_AXES = ("speed", "leeway", "heel")
"""Coordinates of a surface dataset, in the order of :meth:`HydroSurface.evaluate`'s arguments (m/s, rad, rad)."""


# --------------------------------------------------------------------------------------------- settings
@dataclass(frozen=True, kw_only=True)
class SurfaceGrid:
    """Grid of a hydrodynamic surface.

    Parameters
    ----------
    speeds : tuple of float
        Speeds [m/s], >= 0, strictly increasing, at least 2.
    leeways : tuple of float
        Leeway angles [rad], strictly increasing, at least 2.
    heels : tuple of float
        Heel angles [rad], strictly increasing, at least 2.
    """

    speeds: tuple[float, ...]
    leeways: tuple[float, ...]
    heels: tuple[float, ...]

    def __post_init__(self) -> None:
        for name, low, high in (("speeds", 0.0, 20.0), ("leeways", -0.5, 0.5), ("heels", -1.0, 1.0)):
            values = tuple(float(v) for v in getattr(self, name))
            if len(values) < 2 or any(b <= a for a, b in zip(values[:-1], values[1:], strict=True)):
                raise InputError(f"grid.{name}", values, "at least 2 strictly increasing values")
            if values[0] < low or values[-1] > high:
                unit = "m/s" if name == "speeds" else "rad"
                raise InputError(f"grid.{name}", values, f"values in [{low:g}, {high:g}] {unit}")
            object.__setattr__(self, name, values)

    @classmethod
    def coarse(cls) -> SurfaceGrid:
        """The reference domain on 4 speeds, 2 leeways and 3 heels (24 points, 18 solves), for trying things."""
        return cls.reference(n_speeds=4, n_leeways=2, n_heels=3)

    @classmethod
    def reference(cls, n_speeds: int = 7, n_leeways: int = 3, n_heels: int = 5) -> SurfaceGrid:
        """The domain of Roux et al. (2004): 0-6 m/s, 0-10 deg leeway, -10 to 10 deg heel, uniform."""
        return cls(
            speeds=tuple(np.linspace(0.0, 6.0, n_speeds)),
            leeways=tuple(np.radians(np.linspace(0.0, 10.0, n_leeways))),
            heels=tuple(np.radians(np.linspace(-10.0, 10.0, n_heels))),
        )


@dataclass(frozen=True, kw_only=True)
class PanelSettings:
    """Discretisation of a yacht for the panel method.

    Parameters
    ----------
    n_stations, n_below : int
        Canoe-body mesh: stations and intervals below the waterline (4 n_stations n_below triangles).
    keel_panels, rudder_panels : tuple of int
        (chordwise, spanwise) doublet panels.
    skeleton_rows : int
        Rows of the hull's lifting skeleton (0: none, the appendages carried through the hull instead).
    submergence : float
        The submergence of the hull below the free surface [m] (Roux et al. 2004, section 2: 0.05 m); at least
        MINIMUM_KELVIN_SUBMERGENCE with the Kelvin free surface.
    free_surface : {"kelvin", "rigid", "none"}
        Green function.

    Notes
    -----
    Measured on the First Class 8 upright at 2.5 m/s (Fn 0.30), one solve on two idle cores (CPU time of both
    threads), the far-field wave resistance against the 80.09 N of the finest mesh (64 x 8, 2016 hull panels):

    ======================  ===========  ========  ==========  =================
    n_stations x n_below    hull panels  R_w [N]   error       CPU per solve [s]
    ======================  ===========  ========  ==========  =================
    16 x 4                  240          100.53    +25.5 %     2.7
    24 x 4                  368          83.18     +3.9 %      4.1
    28 x 4                  432          82.22     +2.7 %      4.8
    32 x 4 (the default)    496          81.28     +1.5 %      5.4
    40 x 4                  624          80.15     +0.1 %      7.2
    64 x 4                  1008         78.97     -1.4 %      14.9
    32 x 8                  992          81.28     +1.5 %      17.0
    48 x 8                  1504         80.34     +0.3 %      31.5
    64 x 8                  2016         80.09     (finest)    53.8
    ======================  ===========  ========  ==========  =================

    The stations along the hull set the error (16 cosine-spaced stations put about eight on the 4 m wave of
    2.5 m/s); the intervals below the waterline move it by about 1 %. The 90 solves of the 105-point
    reference surface at the default take 288 s on two idle cores, 572 s of CPU
    (``benchmarks/bench_wave_resistance.py``).
    Slow test: ``test_yacht_wave_resistance_converges_with_panel_count``.
    """

    n_stations: int = 32
    n_below: int = 4
    keel_panels: tuple[int, int] = (6, 4)
    rudder_panels: tuple[int, int] = (3, 3)
    skeleton_rows: int = 4
    submergence: float = 0.05
    free_surface: str = "kelvin"

    def __post_init__(self) -> None:
        for name in ("n_stations", "n_below"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 2:
                raise InputError(f"panels.{name}", value, "an integer >= 2")
        for name in ("keel_panels", "rudder_panels"):
            value = tuple(int(v) for v in getattr(self, name))
            if len(value) != 2 or min(value) < 1:
                raise InputError(f"panels.{name}", value, "two integers >= 1 (chordwise, spanwise)")
            object.__setattr__(self, name, value)
        if isinstance(self.skeleton_rows, bool) or not isinstance(self.skeleton_rows, (int, np.integer)):
            raise InputError("panels.skeleton_rows", self.skeleton_rows, "an integer in [0, 20]")
        if not 0 <= self.skeleton_rows <= 20:
            raise InputError("panels.skeleton_rows", self.skeleton_rows, "an integer in [0, 20]")
        if self.free_surface not in ("kelvin", "rigid", "none"):
            raise InputError("panels.free_surface", self.free_surface, "'kelvin', 'rigid' or 'none'")
        if not 0.0 <= self.submergence <= 0.5:
            raise InputError("panels.submergence", self.submergence, "in [0, 0.5] m")
        if self.free_surface == "kelvin" and self.submergence < MINIMUM_KELVIN_SUBMERGENCE:
            raise InputError(
                "panels.submergence",
                self.submergence,
                f">= {MINIMUM_KELVIN_SUBMERGENCE} m with the Kelvin free surface (the shallow ends of a yacht's"
                " canoe body make the surface-piercing problem ill-conditioned)",
            )


MINIMUM_KELVIN_SUBMERGENCE = 0.01
"""Least submergence of the yacht [m] with the Kelvin Green function. Piercing the surface, the nearly
horizontal panels of the canoe body's shallow ends lie where the source and its image -1/r1 cancel: the
influence matrix's condition number rises from 1e4 to 7e6 with refinement and the wave resistance is wrong by
orders of magnitude, which is why Roux et al. (2004, section 2) submerge the hull by 0.05 m."""


COARSE_PANELS = PanelSettings(n_stations=8, n_below=2, keel_panels=(3, 2), rudder_panels=(2, 1), skeleton_rows=2)
"""A coarse discretisation (64 hull panels) for trying things: its surface's forces are labelled coarse
(``attrs["resolution"]``); its wave resistance is not converged (the default's notes)."""


def panel_resolution(settings: PanelSettings) -> str:
    """``"coarse"`` for :data:`COARSE_PANELS`, ``"default"`` for :class:`PanelSettings` (), else ``"custom"``."""
    if settings == COARSE_PANELS:
        return "coarse"
    return "default" if settings == PanelSettings() else "custom"


# --------------------------------------------------------------------------------------------- direct solves
def _friction(yacht: Yacht, speed: float, water: Water, canoe_area: float) -> float:
    """ITTC-57 friction (Roux et al. 2004, Eq. 7) of the canoe body (0.7 L_wl) and appendages (mean chords) [N]."""
    if speed == 0.0:
        return 0.0
    total = 0.0
    for area, length in (
        (canoe_area, CANOE_REYNOLDS_LENGTH_FACTOR * yacht.canoe_body.length_waterline),
        (yacht.keel.wetted_area, yacht.keel.mean_chord),
        (yacht.rudder.wetted_area, yacht.rudder.mean_chord),
    ):
        reynolds = speed * length / water.kinematic_viscosity
        total += 0.5 * water.density * speed**2 * area * float(ittc57_friction(reynolds))
    return total


def panel_solution(
    yacht: Yacht, speed: float, leeway: float, heel: float, water: Water, settings: PanelSettings
) -> tuple[PanelModel, NeumannKelvinSolution]:
    """Panel model of the yacht at (leeway, heel) [rad] and its Neumann-Kelvin solution at ``speed`` [m/s].

    Parameters
    ----------
    yacht : Yacht
        The yacht.
    speed : float
        Speed through the water [m/s], > 0.
    leeway, heel : float
        Attitude [rad].
    water : Water
        Deep water.
    settings : PanelSettings
        Discretisation.
    """
    model = yacht_panel_model(
        yacht,
        leeway=leeway,
        heel=heel,
        n_stations=settings.n_stations,
        n_below=settings.n_below,
        keel_panels=settings.keel_panels,
        rudder_panels=settings.rudder_panels,
        skeleton_rows=settings.skeleton_rows,
        submergence=settings.submergence,
    )
    return model, solve_neumann_kelvin(model, speed, water, free_surface=settings.free_surface)


def panel_forces(yacht: Yacht, speed: float, leeway: float, heel: float, water: Water, settings: PanelSettings) -> dict:
    """Forces and moments of one Neumann-Kelvin solve plus ITTC-57 friction.

    Parameters
    ----------
    yacht : Yacht
        The yacht.
    speed : float
        Speed [m/s], >= 0 (zero gives zero forces).
    leeway, heel : float
        Attitude [rad].
    water : Water
        Deep water.
    settings : PanelSettings
        Discretisation.

    Returns
    -------
    dict
        The :data:`VARIABLES` [N, N m], ``near_field_resistance`` [N], ``success``, ``message`` and the
        solver's ``costs``.
    """
    if speed == 0.0:
        values = {name: 0.0 for name in VARIABLES}
        return {**values, "near_field_resistance": 0.0, "success": True, "message": "at rest", "costs": {}}
    model, solution = panel_solution(yacht, speed, leeway, heel, water, settings)
    triangles = model.triangles
    canoe_area = float(
        0.5
        * np.linalg.norm(np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0]), axis=1).sum()
    )
    viscous = _friction(yacht, speed, water, canoe_area)
    origin = np.array([0.0, 0.0, -settings.submergence])
    moment = solution.moment - np.cross(origin, solution.force)
    wave, induced = solution.wave_resistance, solution.induced_resistance
    return {
        "resistance": wave + induced + viscous,
        "side_force": float(solution.force[1]),
        "heel_moment": float(moment[0]),
        "yaw_moment": float(moment[2]),
        "wave_resistance": wave,
        "induced_resistance": induced,
        "viscous_resistance": viscous,
        "near_field_resistance": solution.near_field_resistance,
        "success": solution.success,
        "message": solution.message,
        "costs": solution.costs,
    }


def dsyhs_forces(yacht: Yacht, speed: float, leeway: float, heel: float, water: Water) -> dict:
    """The same quantities from the DSYHS regressions (:mod:`boatsim.hydro.dsyhs`)."""
    model = DsyhsModel(parameters=dsyhs_parameters(yacht), water=water)
    values = model.forces(speed, leeway, heel)
    return {
        "resistance": values["resistance"],
        "side_force": values["side_force"],
        "heel_moment": values["heel_moment"],
        "yaw_moment": values["yaw_moment"],
        "wave_resistance": values["residuary"] + values["heel_residuary"] + values["keel_residuary"],
        "induced_resistance": values["induced"],
        "viscous_resistance": values["friction"],
        "success": True,
        "message": "regression",
    }


# --------------------------------------------------------------------------------------------- the surface
SurfaceProgress = Callable[[int, int], None]
"""Called with (grid points done, grid points in all) after each point of a surface."""


def _grid_point(yacht: Yacht, water: Water, method: str, settings: PanelSettings, point: tuple) -> tuple:
    """Forces at one (speed, leeway, heel) point and the regression-range warnings it raised."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RegressionRangeWarning)
        if method == "panel":
            values = panel_forces(yacht, *point, water, settings)
        else:
            values = dsyhs_forces(yacht, *point, water)
    messages = {str(w.message) for w in caught if issubclass(w.category, RegressionRangeWarning)}
    return values, messages


def _single_threaded_worker() -> None:
    """A grid worker's compiled kernels on one thread: the processes, not the threads, share the cores."""
    import numba

    numba.set_num_threads(1)


def _solve_points(solve: Callable, points: list, workers: int, progress: SurfaceProgress | None) -> list:
    """``solve`` at every point, in this process (numba's threads inside each solve) or over ``workers``."""
    results: list = [None] * len(points)
    if workers == 1:
        for n, point in enumerate(points):
            results[n] = solve(point)
            if progress is not None:
                progress(n + 1, len(points))
        return results
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(workers, mp_context=context, initializer=_single_threaded_worker) as pool:
        futures = {pool.submit(solve, point): n for n, point in enumerate(points)}
        for done, future in enumerate(as_completed(futures), start=1):
            results[futures[future]] = future.result()
            if progress is not None:
                progress(done, len(points))
    return results


def compute_surface(
    yacht: Yacht,
    grid: SurfaceGrid,
    water: Water,
    *,
    method: str = "panel",
    settings: PanelSettings | None = None,
    workers: int = 1,
    progress: SurfaceProgress | None = None,
) -> xr.Dataset:
    """Fill a (speed, leeway, heel) grid with forces and moments.

    Parameters
    ----------
    yacht : Yacht
        The yacht.
    grid : SurfaceGrid
        The grid.
    water : Water
        Deep water.
    method : {"panel", "dsyhs"}
        Method (module docstring).
    settings : PanelSettings, optional
        Panel discretisation; default :class:`PanelSettings` ().
    workers : int
        Processes that share the grid points, each solve's kernels on one thread; 1 (default): the points
        in turn in this process, each solve's kernels on all of numba's threads. The same CPU time either way
        (12 solves at the default panels: 53.5 s in two processes, 51.4 s on two threads); on two cores
        shared with other work (load 9 to 10) the processes took 114 s and the threads 147 s, since a
        parallel region waits for its slower thread, and earlier runs under a load of 4 to 6 measured them
        alike (8 points: 103 to 128 s and 99 to 112 s). ``boatsim yacht-hydro`` uses two processes.
    progress : callable, optional
        Called with (points done, points in all) after each grid point.

    Returns
    -------
    xarray.Dataset
        :data:`VARIABLES` on (speed, leeway, heel). A failed solve is NaN, its reason listed in
        ``attrs["failures"]``; ``attrs`` also hold the method, settings, costs and provenance.
    """
    if method not in METHODS:
        raise InputError("method", method, f"one of {METHODS}")
    if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1:
        raise InputError("workers", workers, "an integer >= 1")
    settings = PanelSettings() if settings is None else settings
    shape = (len(grid.speeds), len(grid.leeways), len(grid.heels))
    data = {name: np.full(shape, np.nan) for name in VARIABLES}
    failures, messages = [], set()
    start = time.perf_counter()
    evaluations = 0
    indices = list(np.ndindex(shape))
    points = [(grid.speeds[i], grid.leeways[j], grid.heels[k]) for i, j, k in indices]
    solve = functools.partial(_grid_point, yacht, water, method, settings)
    for (i, j, k), (values, raised) in zip(indices, _solve_points(solve, points, workers, progress), strict=True):
        messages |= raised
        evaluations += values["costs"].get("green_evaluations", 0) if method == "panel" else 0
        if not values["success"]:
            speed, leeway, heel = grid.speeds[i], grid.leeways[j], grid.heels[k]
            failures.append(f"U={speed:g} m/s, leeway={leeway:g} rad, heel={heel:g} rad: {values['message']}")
            continue
        for name in VARIABLES:
            data[name][i, j, k] = values[name]
    messages = sorted(messages)
    elapsed = time.perf_counter() - start
    dataset = xr.Dataset(
        {
            name: (SURFACE_AXES, values, {"units": VARIABLES[name][0], "long_name": VARIABLES[name][1]})
            for name, values in data.items()
        },
        coords={
            "speed": ("speed", np.array(grid.speeds), {"units": "m/s", "long_name": "speed through the water"}),
            "leeway": (
                "leeway",
                np.array(grid.leeways),
                {"units": "rad", "long_name": "leeway, bow to port of the course"},
            ),
            "heel": ("heel", np.array(grid.heels), {"units": "rad", "long_name": "heel, port side up"}),
        },
        attrs={
            "title": f"hydrodynamic surface of {yacht.name}",
            "method": method,
            "boatsim_version": __version__,
            "yacht": yacht.name,
            "panel_settings": json.dumps(asdict(settings)) if method == "panel" else "none",
            "resolution": panel_resolution(settings) if method == "panel" else "regression",
            "water_density_kg_m3": water.density,
            "kinematic_viscosity_m2_s": water.kinematic_viscosity,
            "gravity_m_s2": water.gravity,
            "moment_reference_point": "design-frame origin: midship on the design waterline",
            "failures": "; ".join(failures) if failures else "none",
            "regression_warnings": "; ".join(messages) if messages else "none",
            "compute_seconds": elapsed,
            "green_evaluations": evaluations,
            "references": "Roux et al. (2004), sections 2 and 4",
        },
    )
    return dataset


def _not_a_knot_spline(axes: Sequence[np.ndarray], values: np.ndarray) -> NdBSpline:
    """The tensor-product spline of degree min(3, n - 1) per axis, not-a-knot, interpolating ``values``.

    Interpolating along one axis is a linear map of the samples to B-spline coefficients (the collocation
    system of :func:`scipy.interpolate.make_interp_spline`); applying it along each axis in turn gives the
    coefficients of the tensor-product interpolant, which equals the one-axis-after-the-other not-a-knot
    cubic splines (a parabola on 3 nodes, a line on 2) at every point.
    """
    coefficients = values
    knots, degrees = [], []
    for axis, nodes in enumerate(axes):
        degree = min(3, len(nodes) - 1)
        spline = make_interp_spline(nodes, coefficients, k=degree, axis=axis)
        coefficients = np.moveaxis(spline.c, 0, axis)  # a BSpline holds its own axis first
        knots.append(spline.t)
        degrees.append(degree)
    return NdBSpline(tuple(knots), coefficients, tuple(degrees), extrapolate=True)


class HydroSurface:
    """Tensor-product cubic-spline interpolation of a surface dataset, vectorised, with first derivatives.

    The interpolant is the not-a-knot cubic spline along each axis (a parabola on 3 nodes, a line on 2), the
    spline of Roux et al. (2004, section 4), precomputed once as tensor-product B-spline coefficients of all
    the variables; outside the grid the end polynomials are extrapolated.

    Parameters
    ----------
    dataset : xarray.Dataset
        A surface from :func:`compute_surface` (no NaN in the interpolated variables).
    names : sequence of str
        Variables to interpolate; default :data:`SURFACE_FORCES`.

    References
    ----------
    .. [1] Roux et al. (2004), section 4: "cubic splines to describe the variation of any couples of the
       dynamic variables".
    """

    def __init__(self, dataset: xr.Dataset, names: Sequence[str] = SURFACE_FORCES) -> None:
        self.names = tuple(names)
        for name in self.names:
            if name not in dataset or bool(np.isnan(dataset[name].values).any()):
                raise InputError(f"surface.{name}", "missing or NaN values", "a complete surface")
        self.dataset = dataset
        axes = [np.asarray(dataset[axis].values, dtype=float) for axis in SURFACE_AXES]
        values = np.stack([dataset[name].transpose(*SURFACE_AXES).values for name in self.names], axis=-1)
        self._spline = _not_a_knot_spline(axes, values)
        self._column = {name: index for index, name in enumerate(self.names)}

    def evaluate(
        self,
        names: Sequence[str] | None,
        speed: np.ndarray,
        leeway: np.ndarray,
        heel: np.ndarray,
        *,
        derivatives: bool = False,
    ) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
        """Interpolated variables at many points, optionally with their gradients.

        Parameters
        ----------
        names : sequence of str, optional
            Variables, in the order of the result's last axis; default all of :attr:`names`.
        speed : array_like
            Speed through the water [m/s].
        leeway, heel : array_like
            Leeway and heel [rad]; the three arrays broadcast together.
        derivatives : bool
            Also return the first derivatives.

        Returns
        -------
        values : ndarray, shape (*shape, len(names))
            The variables (their units, :data:`VARIABLES`).
        gradient : ndarray, shape (*shape, len(names), 3)
            With ``derivatives``: d/d speed [per m/s], d/d leeway and d/d heel [per rad] of each variable.
        """
        names = self.names if names is None else tuple(names)
        unknown = [name for name in names if name not in self._column]
        if unknown:
            raise InputError("names", unknown, f"variables of the surface: {', '.join(self.names)}")
        columns = [self._column[name] for name in names]
        arrays = np.broadcast_arrays(*(np.asarray(value, dtype=float) for value in (speed, leeway, heel)))
        shape = arrays[0].shape
        points = np.stack([array.ravel() for array in arrays], axis=-1)
        values = self._spline(points)[:, columns].reshape(*shape, len(columns))
        if not derivatives:
            return values
        gradient = np.stack(
            [self._spline(points, nu=order)[:, columns] for order in ((1, 0, 0), (0, 1, 0), (0, 0, 1))], axis=-1
        )
        return values, gradient.reshape(*shape, len(columns), 3)

    def __call__(self, speed: float, leeway: float, heel: float, name: str = "resistance") -> float:
        """Interpolated value of ``name`` at (speed [m/s], leeway [rad], heel [rad])."""
        return float(self.evaluate((name,), speed, leeway, heel)[0])

    def forces(self, speed: float, leeway: float, heel: float) -> dict[str, float]:
        """All four :data:`SURFACE_FORCES` at one point."""
        values = self.evaluate(SURFACE_FORCES, speed, leeway, heel)
        return {name: float(value) for name, value in zip(SURFACE_FORCES, values, strict=True)}


def interpolation_error(
    surface: HydroSurface,
    yacht: Yacht,
    water: Water,
    points: np.ndarray,
    *,
    method: str = "panel",
    settings: PanelSettings | None = None,
) -> xr.Dataset:
    """Spline against direct solves at points off the grid.

    Parameters
    ----------
    surface : HydroSurface
        The splined surface.
    yacht, water : Yacht, Water
        As for :func:`compute_surface`.
    points : ndarray, shape (n, 3)
        (speed [m/s], leeway [rad], heel [rad]) rows.
    method, settings
        As the surface was computed.

    Returns
    -------
    xarray.Dataset
        ``direct``, ``spline`` and ``error`` (spline - direct) of each :data:`SURFACE_FORCES` on ``point``,
        with ``relative_error`` scaled by the surface's largest magnitude of that variable.
    """
    settings = PanelSettings() if settings is None else settings
    points = np.atleast_2d(np.asarray(points, dtype=float))
    direct = {name: np.zeros(len(points)) for name in SURFACE_FORCES}
    spline = {name: np.zeros(len(points)) for name in SURFACE_FORCES}
    for index, (speed, leeway, heel) in enumerate(points):
        if method == "panel":
            values = panel_forces(yacht, speed, leeway, heel, water, settings)
        else:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RegressionRangeWarning)
                values = dsyhs_forces(yacht, speed, leeway, heel, water)
        for name in SURFACE_FORCES:
            direct[name][index] = values[name]
            spline[name][index] = surface(speed, leeway, heel, name)
    variables = {}
    for name in SURFACE_FORCES:
        unit = VARIABLES[name][0]
        scale = float(np.max(np.abs(surface.dataset[name].values)))
        error = spline[name] - direct[name]
        variables[f"{name}_direct"] = ("point", direct[name], {"units": unit, "long_name": f"{name} by direct solve"})
        variables[f"{name}_spline"] = ("point", spline[name], {"units": unit, "long_name": f"{name} from the spline"})
        variables[f"{name}_error"] = ("point", error, {"units": unit, "long_name": f"{name}: spline - direct"})
        variables[f"{name}_relative_error"] = (
            "point",
            np.abs(error) / max(scale, 1e-300),
            {"units": "1", "long_name": f"|{name} error| over the surface's largest |{name}|"},
        )
    return xr.Dataset(
        variables,
        coords={
            "point": ("point", np.arange(len(points)), {"units": "1", "long_name": "check point"}),
            "speed": ("point", points[:, 0], {"units": "m/s", "long_name": "speed"}),
            "leeway": ("point", points[:, 1], {"units": "rad", "long_name": "leeway"}),
            "heel": ("point", points[:, 2], {"units": "rad", "long_name": "heel"}),
        },
        attrs={"method": method, "boatsim_version": __version__},
    )


def midpoints(grid: SurfaceGrid, count: int) -> np.ndarray:
    """Up to ``count`` check points at the centres of grid cells (the farthest from the grid nodes)."""
    centres = [0.5 * (np.array(axis[:-1]) + np.array(axis[1:])) for axis in (grid.speeds, grid.leeways, grid.heels)]
    mesh = np.stack(np.meshgrid(*centres, indexing="ij"), axis=-1).reshape(-1, 3)
    mesh = mesh[mesh[:, 0] > 0.0]
    if len(mesh) <= count:
        return mesh
    return mesh[np.linspace(0, len(mesh) - 1, count).round().astype(int)]
