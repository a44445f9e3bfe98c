"""One offline assembly for both rowing models: what a boat needs before it is rowed, computed once.

For the planar (``dof = 3``) or the 6-DOF (``dof = 6``) model of a boat, in this order (the offline stage of
Formaggia, Miglio, Mola & Montano 2009, extended to six dofs as Mola, Miglio, Giannini & DeSimone 2013
extend the model):

1. the floating equilibrium of hull and crew, the crew at its mean position over a stroke (buoyancy balancing
   the weight, and their pitch moments each other);
2. the hydrostatic table over the attitudes the model moves in, (heave, pitch) for the planar model and
   (heave, roll, pitch) for the 6-DOF model, with its error against the direct clipped integrals;
3. at the rest attitude: the waterplane's cross-flow stations, the depth of the wetted surface's centroid
   (the arm of the mean resistance) and, when the boat asks for it, Michell's wave-resistance curve;
4. the radiation operator on the model's dofs: none, the boat's explicit matrices, or a model computed from
   the hull by boundary elements at the rest waterline (:class:`~boatsim.rowing.boat.HullRadiation`);
5. for the 6-DOF model: the hull's inertia tensor, the lateral cross-flow weights, the hull's manoeuvring
   derivatives, the fin and the crew's balance control.

References
----------
.. [1] L. Formaggia, E. Miglio, A. Mola and A. Montano, "A model for the dynamics of rowing boats",
   Int. J. Numer. Meth. Fluids 61(2):119-143, 2009.
.. [2] A. Mola, E. Miglio, C. Giannini and A. DeSimone, "A Model for the Simulation of Rowing Boats Dynamics
   in Race Conditions", slides, 2013.
.. [3] docs/rowing-planar.md, Eq. (26) (the rest attitude); docs/hydrostatics-and-resistance.md, Eqs. (6)-(10)
   (the tables) and (15) (the cross-flow stations); docs/radiation.md, Section 3 (the boundary-element solve).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from boatsim.aero.rower_air_drag import (
    COXSWAIN_CENTRE_ABOVE_SEAT,
    COXSWAIN_FRONTAL_AREA,
    RIGGER_DRAG_COEFFICIENT,
    RIGGER_FRONTAL_AREA,
    ROWER_CENTRE_ABOVE_SEAT,
    TOPSIDES_HEIGHT,
    AirDragPart,
    loom_drag_area,
    rower_parts,
    topsides_drag_areas,
)
from boatsim.errors import InputError
from boatsim.geometry.mesh import HullMesh
from boatsim.hydro.attitude_table import ATTITUDE_QUANTITIES, AttitudeTable
from boatsim.hydro.fin import Fin
from boatsim.hydro.hydrostatics import (
    TABLE_QUANTITIES,
    FloatingEquilibrium,
    HydrostaticTable,
    floating_equilibrium,
    waterplane_breadth,
    wetted_centroid,
)
from boatsim.hydro.radiation import LinearRadiationOperator
from boatsim.hydro.resistance import WaveCurve, slender_body_form_factor, waterplane_stations
from boatsim.rowing.boat import HIP_ABOVE_SEAT, HullRadiation, RowingBoat, mean_crew_centre
from boatsim.rowing.model_cache import MODEL_CACHE, UndigestibleInput, content_key
from boatsim.rowing.planar import PlanarModel
from boatsim.rowing.six_dof import (
    DOF_NAMES,
    PLANAR_DOF_INDICES,
    BalanceControl,
    SixDofModel,
    hull_derivatives,
    lateral_station_weights,
)
from boatsim.water import Water

DOFS = (3, 6)
"""Model choices: the planar model (surge, heave, pitch) or the 6-DOF model."""

TABLE_POINTS = {3: 33, 6: 17}
"""Default hydrostatic-table points per axis of each model: 33 x 33 over (heave, pitch), 17^3 over (heave,
roll, pitch)."""

HEAVE_MARGIN = 0.06
"""Half-width of the hydrostatic table in heave around the equilibrium [m]."""

PITCH_MARGIN = 0.05
"""Half-width of the hydrostatic table in pitch around the equilibrium [rad]."""

ROLL_MARGIN = 0.3
"""Half-width of the 6-DOF model's table in roll [rad]; a roll beyond most of it is reported as a capsize."""

TABLE_ERROR_SAMPLES = 20
"""Random attitudes on which the hydrostatic table is checked against the direct integrals."""

MICHELL_TOP_SPEED = 8.0
"""Highest speed of the Michell wave-resistance curve of a rowing shell [m/s]; held constant above."""


@dataclass(frozen=True, kw_only=True, eq=False)
class BoatAtRest:
    """What both models know of a loaded hull at rest (steps 1 to 3 of the module docstring).

    Attributes
    ----------
    equilibrium : FloatingEquilibrium
        Rest attitude with the crew at its mean position.
    table : HydrostaticTable or AttitudeTable
        Hydrostatics over the attitudes of the model.
    station_x, station_breadth : ndarray
        Cross-flow stations along the waterplane [m] and their breadth-weights [m^2].
    resistance_arm : float
        z of the wetted surface's centroid relative to G [m].
    beam : float
        Largest waterplane breadth [m].
    waterline_middle : float
        x of the middle of the wetted waterline relative to G [m].
    wave_curve : WaveCurve, optional
        Michell's wave-resistance curve, when the boat's wave model asks for it.
    metadata : dict
        The table's size and its error against the direct integrals.
    """

    equilibrium: FloatingEquilibrium
    table: HydrostaticTable | AttitudeTable
    station_x: np.ndarray
    station_breadth: np.ndarray
    resistance_arm: float
    beam: float
    waterline_middle: float
    wave_curve: WaveCurve | None
    metadata: dict


def hydrostatic_table(
    hull: HullMesh, equilibrium: FloatingEquilibrium, water: Water, *, dofs: int, points: int
) -> HydrostaticTable | AttitudeTable:
    """The hydrostatic table of a model of ``dofs`` around the rest attitude, ``points`` per axis."""
    heave_range = (equilibrium.heave - HEAVE_MARGIN, equilibrium.heave + HEAVE_MARGIN)
    pitch_range = (equilibrium.pitch - PITCH_MARGIN, equilibrium.pitch + PITCH_MARGIN)
    if dofs == 3:
        return HydrostaticTable.build(
            hull, water=water, heave_range=heave_range, pitch_range=pitch_range, n_heave=points, n_pitch=points
        )
    return AttitudeTable.build(
        hull,
        water=water,
        heave_range=heave_range,
        roll_range=(-ROLL_MARGIN, ROLL_MARGIN),
        pitch_range=pitch_range,
        n_heave=points,
        n_roll=points,
        n_pitch=points,
    )


def table_accuracy(table: HydrostaticTable | AttitudeTable, hull: HullMesh, water: Water, *, dofs: int) -> dict:
    """Provenance of a hydrostatic table: its points and its relative error in the vertical force, the pitch
    moment and the wetted area (dimensionless)."""
    quantities = TABLE_QUANTITIES if dofs == 3 else ATTITUDE_QUANTITIES
    error = table.max_relative_error(hull, water=water, n_samples=TABLE_ERROR_SAMPLES)
    return {
        "hydrostatic_table_points": len(table.heave),
        "hydrostatic_table_error_force": float(error[quantities.index("force_z")]),
        "hydrostatic_table_error_moment": float(error[quantities.index("moment_y")]),
        "hydrostatic_table_error_wetted_area": float(error[quantities.index("wetted_area")]),
    }


def resolved_lambda_max(speed: float, station_spacing: float, water: Water) -> float:
    """Largest lambda = sec(theta) of the steady waves that offsets sampled ``station_spacing`` apart resolve.

    A wave at angle theta to the course has the longitudinal wavenumber k_x = k0 lambda, k0 = g / U^2
    (Michell 1898; docs/hydrostatics-and-resistance.md, Eqs. (17)-(18)); the bilinear offsets resolve k_x up to
    pi / dx, two stations a wavelength. Beyond it the integrand is the sampling's, not the hull's: at 0.1 m/s
    it would take 0.8 million nodes for a resistance of 5e-7 N. Below the speed sqrt(g dx / pi) (0.35 m/s for
    the 8.2 m single's 0.04 m stations) no wave is resolved and the result is below 1, meaning none.
    """
    k0 = water.gravity / speed**2
    return math.pi / (station_spacing * k0)


def michell_wave_curve(hull: HullMesh, equilibrium: FloatingEquilibrium, water: Water) -> WaveCurve:
    """Wave-resistance coefficient of a hull at its rest attitude from Michell's integral, 0-8 m/s.

    The wave resistance is computed once per boat on 81 speeds (0.1 m/s apart) and read by the kernel as C_dw(V)
    on the instantaneous A_Z (the wave term of the mean-resistance law of Formaggia, Miglio, Mola & Montano
    2009; Michell 1898, see :mod:`boatsim.hydro.michell`; docs/hydrostatics-and-resistance.md, Eqs. (11), (13) and
    (17)). The integral over the wave directions stops at the waves the sampled offsets resolve, those whose
    length along the course is at least two station spacings (:func:`resolved_lambda_max`).
    """
    from boatsim.hydro.michell import DEFAULT_LAMBDA_MAX, MichellHull

    thin = MichellHull.from_mesh(hull, heave=equilibrium.heave, pitch=equilibrium.pitch)
    speeds = np.linspace(0.0, MICHELL_TOP_SPEED, 81)
    resistance = np.zeros_like(speeds)
    station_spacing = float(np.max(np.diff(thin.x)))
    # one speed at a time: each call is a few milliseconds, while one call on all speeds grows much larger arrays
    for i, speed in enumerate(speeds[1:], start=1):
        lambda_max = min(DEFAULT_LAMBDA_MAX, resolved_lambda_max(speed, station_spacing, water))
        if lambda_max > 1.0:
            resistance[i] = float(thin.resistance(speed, water, lambda_max=lambda_max))
    return WaveCurve.from_resistance(
        speeds,
        resistance,
        horizontal_projection=equilibrium.state.horizontal_projection,
        density=water.density,
        source="Michell's integral",
    )


def boat_at_rest(boat: RowingBoat, *, dofs: int, crew_centre: tuple[float, float], table_points: int) -> BoatAtRest:
    """Steps 1 to 3 of the module docstring for a boat whose crew's mean centre of mass is ``crew_centre``.

    Parameters
    ----------
    boat : RowingBoat
        The boat.
    dofs : {3, 6}
        The model's dofs, which set the table's attitudes.
    crew_centre : (float, float)
        Mean hull-frame (x, z) of the crew's centre of mass [m].
    table_points : int
        Hydrostatic-table points per axis.
    """
    hull, water = boat.hull, boat.water
    total = boat.hull_mass + boat.crew_mass
    equilibrium = floating_equilibrium(
        hull,
        mass=total,
        centre_of_gravity_x=boat.crew_mass * crew_centre[0] / total,
        centre_of_gravity_z=boat.crew_mass * crew_centre[1] / total,
        water=water,
    )
    table = hydrostatic_table(hull, equilibrium, water, dofs=dofs, points=table_points)
    x_samples, breadth = waterplane_breadth(hull, heave=equilibrium.heave, pitch=equilibrium.pitch)
    station_x, station_breadth = waterplane_stations(x_samples, breadth)
    wetted = x_samples[breadth > 0.0]
    wave_curve = None if boat.wave_model == "coefficient" else michell_wave_curve(hull, equilibrium, water)
    return BoatAtRest(
        equilibrium=equilibrium,
        table=table,
        station_x=station_x,
        station_breadth=station_breadth,
        resistance_arm=float(wetted_centroid(hull, heave=equilibrium.heave, pitch=equilibrium.pitch)[2]),
        beam=float(breadth.max()),
        waterline_middle=float(0.5 * (wetted.min() + wetted.max())),
        wave_curve=wave_curve,
        metadata=table_accuracy(table, hull, water, dofs=dofs),
    )


def model_radiation(
    boat: RowingBoat, equilibrium: FloatingEquilibrium, *, dofs: int, stroke_rate: float | None, progress: bool
) -> LinearRadiationOperator:
    """Step 4: the boat's radiation choice as an operator on the model's dofs.

    An explicit operator on (surge, heave, pitch) acts on those dofs of the 6-DOF model, leaving sway, roll and
    yaw without radiation; a 6-dof operator is for the 6-DOF model only. A model computed from the hull is
    solved on the model's own dofs at ``stroke_rate``.
    """
    choice = boat.radiation
    if isinstance(choice, HullRadiation):
        if stroke_rate is None:
            raise InputError(
                "stroke_rate", stroke_rate, "the stroke rate [strokes/s] of the radiation computed from the hull"
            )
        from boatsim.rowing.hull_radiation import hull_radiation_operator

        return hull_radiation_operator(
            boat.hull, equilibrium, boat.water, choice.model, stroke_rate=stroke_rate, dofs=dofs, progress=progress
        )
    if dofs == 6 and choice.n_dof == len(PLANAR_DOF_INDICES):
        return choice.embedded(PLANAR_DOF_INDICES, len(DOF_NAMES))
    if choice.n_dof != dofs:
        dof_names = "surge, heave, pitch" if dofs == 3 else ", ".join(DOF_NAMES)
        raise InputError("radiation", f"{choice.n_dof} dofs", f"an operator on {dofs} dofs ({dof_names})")
    return choice


def hull_inertia_tensor(boat: RowingBoat) -> np.ndarray:
    """The hull's inertia tensor about G [kg m^2]: a uniform thin shell of the hull's mass, with its pitch
    inertia replaced by the boat's ``hull_pitch_inertia``."""
    inertia = boat.hull.shell_inertia(boat.hull_mass)
    inertia[1, 1] = boat.hull_pitch_inertia
    if not np.allclose(inertia, inertia.T) or np.linalg.eigvalsh(inertia).min() <= 0.0:
        raise InputError("hull_inertia", inertia.tolist(), "a symmetric positive-definite 3 x 3 tensor [kg m^2]")
    return inertia


def boat_air_parts(boat: RowingBoat, *, heave: float, beam: float, length: float) -> tuple[AirDragPart, ...]:
    """The parts of a boat in the wind: every rower, the oars' looms and the riggers at each seat, a coxswain,
    and the hull's topsides.

    Parameters
    ----------
    boat : RowingBoat
        The boat and crew (seat stations, hip heights, rigging, coxswain).
    heave : float
        Inertial z of the hull's centre of mass at rest, the waterline at z = 0 [m] (hull-frame z + heave is the
        height above the water).
    beam, length : float
        Waterline beam and wetted length at rest [m].

    The rowers sit at mid-slide, :data:`~boatsim.aero.rower_air_drag.ROWER_CENTRE_ABOVE_SEAT` above the seat; the
    looms and riggers at each pin (:mod:`boatsim.aero.rower_air_drag` has the areas and their sources).
    """
    seats = boat.seats
    seat_top = [seat.hip_height - HIP_ABOVE_SEAT for seat in seats]
    xs = np.array([seat.station_x + 0.5 * seat.technique.slide_length for seat in seats])
    z_rower = float(np.mean(seat_top)) + ROWER_CENTRE_ABOVE_SEAT
    parts = rower_parts(xs, z_rower, z_rower + heave)
    for seat, x, top in zip(seats, xs, seat_top, strict=True):
        rigging = seat.rigging
        pin_z = top + rigging.pin_height
        looms = loom_drag_area(rigging.oar_length - rigging.inboard, rigging.oarlocks)
        rigger = RIGGER_DRAG_COEFFICIENT * RIGGER_FRONTAL_AREA
        for name, area in (("looms", looms), ("riggers", rigger)):
            parts.append(
                AirDragPart(name=name, drag_area_x=area, drag_area_y=0.0, x=float(x), z=pin_z, height=pin_z + heave)
            )
    if boat.coxswain_mass > 0.0:
        cox_x, _, cox_z = boat.coxswain_position
        cox_z += COXSWAIN_CENTRE_ABOVE_SEAT
        parts += rower_parts(
            np.array([cox_x]), cox_z, cox_z + heave, frontal_area=COXSWAIN_FRONTAL_AREA, name="coxswain"
        )
    ahead, side = topsides_drag_areas(beam, length, TOPSIDES_HEIGHT)
    parts.append(
        AirDragPart(
            name="topsides", drag_area_x=ahead, drag_area_y=side, x=0.0, z=0.5 * TOPSIDES_HEIGHT - heave,
            height=0.5 * TOPSIDES_HEIGHT,
        )
    )
    return tuple(parts)



def rowing_model(
    boat: RowingBoat,
    *,
    dof: int = 3,
    drive_fraction: float = 0.5,
    control: BalanceControl | None = None,
    stroke_rate: float | None = None,
    crew_centre: tuple[float, float] | None = None,
    table_points: int | None = None,
    progress: bool = False,
) -> PlanarModel | SixDofModel:
    """The planar (``dof = 3``) or 6-DOF (``dof = 6``) offline data of a boat, from the model cache
    (:mod:`boatsim.rowing.model_cache`) or built by :func:`build_rowing_model` (the parameters are its).

    The key holds every input of the build but ``progress``; a radiation computed from the hull is cached by its
    own cache in any case, and its stroke rate is part of the key.
    """
    options = dict(
        dof=dof,
        drive_fraction=float(drive_fraction),
        control=control,
        stroke_rate=stroke_rate,
        crew_centre=crew_centre,
        table_points=table_points,
    )

    def build() -> PlanarModel | SixDofModel:
        return build_rowing_model(boat, **options, progress=progress)

    try:
        key = content_key("rowing_model", boat, options)
    except UndigestibleInput:
        return build()
    return MODEL_CACHE.get(key, build)


def build_rowing_model(
    boat: RowingBoat,
    *,
    dof: int = 3,
    drive_fraction: float = 0.5,
    control: BalanceControl | None = None,
    stroke_rate: float | None = None,
    crew_centre: tuple[float, float] | None = None,
    table_points: int | None = None,
    progress: bool = False,
) -> PlanarModel | SixDofModel:
    """The planar (``dof = 3``) or 6-DOF (``dof = 6``) offline data of a boat, its radiation included.

    Parameters
    ----------
    boat : RowingBoat
        The boat, crew and radiation choice.
    dof : {3, 6}
        The model.
    drive_fraction : float
        Drive fraction whose stroke-averaged crew position sets the equilibrium (dimensionless).
    control : BalanceControl, optional
        The crew's balance control of the 6-DOF model; the defaults of :class:`BalanceControl` if omitted.
    stroke_rate : float, optional
        Stroke rate of a radiation computed from the hull [strokes/s] (its fundamental and harmonics); needed
        only when the boat's radiation is a :class:`~boatsim.rowing.boat.HullRadiation`.
    crew_centre : (float, float), optional
        Mean hull-frame (x, z) of the crew's centre of mass [m]; by default the stroke average at
        ``drive_fraction``.
    table_points : int, optional
        Hydrostatic-table points per axis; default :data:`TABLE_POINTS` of the model.
    progress : bool
        Show a progress bar while a boundary-element solve runs.
    """
    if dof not in DOFS:
        raise InputError("dof", dof, "3 (surge, heave, pitch) or 6")
    if crew_centre is None:
        centre = mean_crew_centre(boat, drive_fraction)
        crew_centre = (float(centre[0]), float(centre[2]))
    rest = boat_at_rest(boat, dofs=dof, crew_centre=crew_centre, table_points=table_points or TABLE_POINTS[dof])
    metadata = {**boat.metadata, "wave_model": boat.wave_model, "dof": dof, **rest.metadata}
    if isinstance(boat.radiation, HullRadiation):
        metadata.update(radiation_model=boat.radiation.model, radiation_stroke_rate=stroke_rate)
    resistance = boat.resistance
    if resistance.hull_form_factor:
        state = rest.equilibrium.state
        form_factor = slender_body_form_factor(state.transverse_projection, state.wetted_length)
        resistance = dataclasses.replace(resistance, friction_factor=form_factor)
        metadata["form_factor"] = form_factor
    air_parts = boat_air_parts(
        boat, heave=rest.equilibrium.heave, beam=rest.beam, length=rest.equilibrium.state.wetted_length
    )
    shared = dict(
        name=boat.name,
        hull=boat.hull,
        hull_mass=boat.hull_mass,
        crew_mass=boat.crew_mass,
        water=boat.water,
        equilibrium=rest.equilibrium,
        table=rest.table,
        resistance=resistance,
        station_x=rest.station_x,
        station_breadth=rest.station_breadth,
        resistance_arm=rest.resistance_arm,
        radiation=model_radiation(boat, rest.equilibrium, dofs=dof, stroke_rate=stroke_rate, progress=progress),
        wave_curve=rest.wave_curve,
        metadata=metadata,
        air_parts=air_parts,
    )
    if dof == 3:
        return PlanarModel(**shared, hull_pitch_inertia=boat.hull_pitch_inertia)
    derivatives = hull_derivatives(rest.equilibrium, rest.beam, boat.water)
    return SixDofModel(
        **shared,
        hull_inertia=hull_inertia_tensor(boat),
        station_lateral=lateral_station_weights(rest.equilibrium, rest.station_breadth),
        hull_derivatives=derivatives.about(-rest.waterline_middle),
        fin=boat.fin if boat.fin is not None else Fin.typical(boat.hull),
        control=control if control is not None else BalanceControl(),
    )
