"""Neumann-Kelvin panel method: sphere flows, Havelock's submerged sphere, Michell's thin ship, lifting lines,
symmetry and convergence with panel count.
"""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import trimesh
from scipy import integrate

from boatsim.errors import InputError
from boatsim.geometry.foils import Foil
from boatsim.geometry.shells import wigley_hull_mesh, wigley_wetted_area
from boatsim.geometry.yacht import first_class_8
from boatsim.hydro.michell import MichellHull
from boatsim.hydro.neumann_kelvin import LARGEST_CONDITION_NUMBER, LiftingSurface, PanelModel, solve_neumann_kelvin
from boatsim.hydro.neumann_kelvin.solver import _solve_checked
from boatsim.sailing import PanelSettings
from boatsim.sailing.yacht_panels import appendage_below_hull, hull_skeleton, yacht_panel_model
from boatsim.water import FRESH_WATER_15C, SEA_WATER_15C

WATER = FRESH_WATER_15C
RADIUS, DEPTH = 0.1, 0.3  # sphere radius and centre depth: f / a = 3


def sphere(subdivisions: int) -> PanelModel:
    shape = trimesh.creation.icosphere(subdivisions=subdivisions, radius=RADIUS)
    return PanelModel.from_triangles(shape.vertices[shape.faces] + np.array([0.0, 0.0, -DEPTH]))


def dipole_ratio(model: PanelModel, solution) -> float:
    """Panel dipole moment -sum sigma A x over the exact 2 pi U a^3 of a sphere in unbounded flow."""
    t = model.triangles
    area = 0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1)
    moment = np.sum(solution.source_strength * area * t.mean(axis=1)[:, 0])
    return float(moment / (2 * math.pi * solution.speed * RADIUS**3))


def havelock_sphere(speed: float) -> float:
    """Havelock (1928): R = 4 pi rho g k0^3 a^6 int_0^{pi/2} sec^5 exp(-2 k0 f sec^2) d theta."""
    k0 = WATER.gravity / speed**2
    integral = integrate.quad(
        lambda t: math.cos(t) ** -5 * math.exp(-2 * k0 * DEPTH / math.cos(t) ** 2), 0, math.pi / 2
    )
    return 4 * math.pi * WATER.density * WATER.gravity * k0**3 * RADIUS**6 * integral[0]


def wing(foil: Foil, n_chord: int, n_span: int, incidence: float) -> PanelModel:
    """A foil hanging from z = 0 at an incidence (yawed like a leeway) and a far, tiny hull panel."""
    c, s = math.cos(incidence), math.sin(incidence)
    rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    lattice = foil.mean_surface(n_chord, n_span) @ rotation.T
    far_panel = np.array([[[0.0, 0.0, -80.0], [0.01, 0.0, -80.0], [0.0, 0.01, -80.0]]])
    return PanelModel(
        triangles=far_panel,
        waterline=np.zeros((0, 2, 3)),
        waterline_panel=[],
        lifting_surfaces=(LiftingSurface(lattice=lattice, name=foil.name),),
    )


def lifting_line_slope(chord, half_span: float, terms: int = 40) -> float:
    """Prandtl's lifting line by Glauert's series for a wing mirrored in its root plane (span 2 b)."""
    span = 2 * half_span
    theta = (np.arange(1, terms + 1) - 0.5) * math.pi / (2 * terms)
    c = chord(np.abs(0.5 * span * np.cos(theta)))
    odd = 2 * np.arange(terms) + 1
    mu = 2 * math.pi * c / (4 * span)
    matrix = np.sin(np.outer(theta, odd)) * (mu[:, None] * odd[None, :] + np.sin(theta)[:, None])
    first = np.linalg.solve(matrix, mu * np.sin(theta))[0]
    y = np.linspace(0.0, half_span, 2001)
    aspect = span**2 / (2 * np.trapezoid(chord(y), y))
    return math.pi * aspect * first


# --------------------------------------------------------------------------------------------- flows
def test_sphere_in_unbounded_flow_has_the_potential_flow_pressure():
    # C_p = 1 - (9/4) sin^2 of the angle from the stream; flat constant panels: error O(h), 0.034 at 320
    model = sphere(2)
    solution = solve_neumann_kelvin(model, 1.0, WATER, free_surface="none")
    centre = model.triangles.mean(axis=1) - np.array([0.0, 0.0, -DEPTH])
    cosine = centre[:, 0] / np.linalg.norm(centre, axis=1)
    exact = 1 - 9 / 4 * (1 - cosine**2)
    assert np.max(np.abs(solution.pressure_coefficient - exact)) < 0.04
    # d'Alembert: no force in unbounded potential flow (0.1 % of the dynamic pressure on the frontal area)
    frontal = 0.5 * WATER.density * math.pi * RADIUS**2
    assert np.all(np.abs(solution.force) < 1e-3 * frontal)
    assert solution.success and "LU" in solution.message


def test_panel_count_convergence_observed_order():
    # RMS error of the sphere's surface pressure at 80, 320 and 1280 panels (the panel size h halves each
    # time): flat constant-strength panels with centroid collocation are first order, observed 0.98 and 1.11
    errors = []
    for level in (1, 2, 3):
        model = sphere(level)
        solution = solve_neumann_kelvin(model, 1.0, WATER, free_surface="none")
        centre = model.triangles.mean(axis=1) - np.array([0.0, 0.0, -DEPTH])
        cosine = centre[:, 0] / np.linalg.norm(centre, axis=1)
        exact = 1 - 9 / 4 * (1 - cosine**2)
        errors.append(float(np.sqrt(np.mean((solution.pressure_coefficient - exact) ** 2))))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all((orders > 0.85) & (orders < 1.3))


def test_submerged_sphere_wave_resistance_against_havelock():
    # Havelock's formula is for the sphere's unbounded-flow dipole 2 pi U a^3: scale it by the panel
    # model's own dipole (squared) to separate the free-surface physics from the faceting error; the
    # interaction with the surface at f/a = 3 is of order (a / 2f)^3 = 0.5 % in the dipole
    model = sphere(1)
    for froude in (0.6, 1.0):
        speed = froude * math.sqrt(WATER.gravity * DEPTH)
        kelvin = solve_neumann_kelvin(model, speed, WATER)
        unbounded = solve_neumann_kelvin(model, speed, WATER, free_surface="none")
        expected = havelock_sphere(speed) * dipole_ratio(model, unbounded) ** 2
        assert kelvin.wave_resistance == pytest.approx(expected, rel=0.03)
        assert kelvin.costs["green_evaluations"] == 80 * 80


def test_near_field_pressure_drag_converges_to_the_far_field_wave_resistance_at_first_order():
    """Two routes to one drag: the hull pressure integrated on the panels (near field) and the Kochin
    function's wave energy (far field). The pressure integral on flat constant-strength panels is first-order
    in the panel size (as the sphere's pressure is, above), the Kochin integral already converged: halving the
    panel size halves their difference (observed order 0.8-1.2), and the far field moves by under 10 %."""
    speed = 0.6 * math.sqrt(WATER.gravity * DEPTH)
    near, far = [], []
    for subdivisions in (1, 2):
        solution = solve_neumann_kelvin(sphere(subdivisions), speed, WATER)
        near.append(solution.near_field_resistance)
        far.append(solution.wave_resistance)
    gaps = [(f - n) / f for n, f in zip(near, far, strict=True)]
    order = math.log2(gaps[0] / gaps[1])
    assert 0.0 < gaps[1] < gaps[0]
    assert 0.8 < order < 1.2
    assert far[0] == pytest.approx(far[1], rel=0.1)


def test_panel_method_approaches_michell_as_the_beam_shrinks():
    """Michell's integral is the thin-ship limit of Neumann-Kelvin theory: on a fixed 12 x 3 mesh the ratio of
    the panel method's wave resistance to Michell's rises monotonically as B/L falls from 0.05 to 0.005
    (0.75, 0.87, 0.88: the thickness effect, of order B) and settles, its last change under a fifth of the
    one before; what remains below 1 is this mesh's error (12 % for both the far-field and the near-field
    resistance at B/L = 0.005), which the slow test shows shrinking."""
    length, draft = 1.0, 0.0625
    x = np.linspace(-0.5, 0.5, 201)
    z = np.linspace(-draft, 0.0, 41)
    speed = 0.4 * math.sqrt(WATER.gravity * length)
    ratios, near_field = [], []
    for beam in (0.05, 0.01, 0.005):
        offsets = 0.5 * beam * (1 - (2 * x) ** 2)[None, :] * (1 - (z / draft) ** 2)[:, None]
        michell = float(MichellHull(x=x, z=z, half_breadth=offsets).resistance(speed, WATER))
        mesh = wigley_hull_mesh(length, beam, draft, freeboard=0.02, n_x=12, n_z=3)
        solution = solve_neumann_kelvin(PanelModel.from_triangles(mesh.triangles), speed, WATER)
        ratios.append(solution.wave_resistance / michell)
        near_field.append(solution.near_field_resistance / michell)
    assert ratios[0] < ratios[1] < ratios[2] < 1.0
    assert ratios[2] - ratios[1] < 0.2 * (ratios[1] - ratios[0])
    assert ratios[2] == pytest.approx(1.0, rel=0.15)
    assert near_field[2] == pytest.approx(1.0, rel=0.15)


@pytest.mark.slow
def test_thin_wigley_converges_to_michell_with_panel_count():
    length, draft, beam = 1.0, 0.0625, 0.005
    x = np.linspace(-0.5, 0.5, 401)
    z = np.linspace(-draft, 0.0, 81)
    offsets = 0.5 * beam * (1 - (2 * x) ** 2)[None, :] * (1 - (z / draft) ** 2)[:, None]
    speed = 0.4 * math.sqrt(WATER.gravity * length)
    michell = float(MichellHull(x=x, z=z, half_breadth=offsets).resistance(speed, WATER))
    errors = []
    for n_x, n_z in ((12, 3), (24, 5)):
        mesh = wigley_hull_mesh(length, beam, draft, freeboard=0.02, n_x=n_x, n_z=n_z)
        solution = solve_neumann_kelvin(PanelModel.from_triangles(mesh.triangles), speed, WATER)
        errors.append(abs(solution.wave_resistance / michell - 1))
    assert errors[1] < errors[0]


INSEL_1990 = Path(__file__).parent / "data" / "insel_1990_wigley_wave_pattern.csv"


@pytest.mark.slow
def test_wigley_wave_resistance_against_insel_1990_measurements():
    """The standard Wigley hull (B/L = 0.1, T/L = 0.0625), fixed, against the wave-pattern resistance Insel
    (1990, Figure 136) measured by wave cuts, its markers interpolated linearly. On 480 panels the panel
    method's far-field C_w is within 25 % of the measurements at Fn 0.30-0.50 (observed: -20 % to +17 %;
    replicate markers differ by 8 % at Fn 0.5, and the humps and hollows of linear theory are sharper than
    the measured curve), and, as Neumann-Kelvin theory should, it is closer to them than Michell's thin-ship
    integral, which ignores the hull's thickness in the body condition and over-predicts by up to 95 %."""
    length, beam, draft = 1.0, 0.1, 0.0625
    rows = [line for line in INSEL_1990.read_text().splitlines() if not line.startswith("#")]
    data = np.loadtxt(rows[1:], delimiter=",")  # after the column names
    area = wigley_wetted_area(length, beam, draft)
    x = np.linspace(-0.5, 0.5, 401)
    z = np.linspace(-draft, 0.0, 81)
    michell_hull = MichellHull(
        x=x, z=z, half_breadth=0.5 * beam * (1 - (2 * x) ** 2)[None, :] * (1 - (z / draft) ** 2)[:, None]
    )
    model = PanelModel.from_triangles(wigley_hull_mesh(length, beam, draft, freeboard=0.02, n_x=24, n_z=5).triangles)
    panel_errors, michell_errors = [], []
    for froude in (0.30, 0.35, 0.40, 0.45, 0.50):
        speed = froude * math.sqrt(WATER.gravity * length)
        dynamic = 0.5 * WATER.density * speed**2 * area
        measured = np.interp(froude, data[:, 0], data[:, 1])
        panel = solve_neumann_kelvin(model, speed, WATER).wave_resistance / dynamic
        michell = float(michell_hull.resistance(speed, WATER)) / dynamic
        panel_errors.append(panel / measured - 1.0)
        michell_errors.append(michell / measured - 1.0)
    assert max(abs(e) for e in panel_errors) < 0.25
    assert np.sqrt(np.mean(np.square(panel_errors))) < 0.5 * np.sqrt(np.mean(np.square(michell_errors)))


def submerged_wigley(n_x: int, n_z: int, depth: float) -> PanelModel:
    """The wetted standard Wigley hull (L = 1 m) lowered by ``depth`` [m] below the free surface."""
    piercing = PanelModel.from_triangles(wigley_hull_mesh(1.0, 0.1, 0.0625, freeboard=0.02, n_x=n_x, n_z=n_z).triangles)
    return PanelModel.from_triangles(piercing.triangles - np.array([0.0, 0.0, depth]))


@pytest.mark.slow
def test_submerged_wigley_wave_resistance_converges_with_a_bounded_condition_number():
    """The Wigley hull submerged by 0.007 L (the yacht's 0.05 m over its 7.1 m), on 64, 256 and 1024 panels
    (the panel size halving), at Fn 0.3, 0.4 and 0.5. Measured 10^3 C_w: 1.386, 1.405, 1.392 (Fn 0.3, an
    oscillation within 1.3 %); 1.744, 1.982, 2.040 (Fn 0.4: observed order 2.05, Richardson 2.059, the finest
    0.9 % below it); 3.676, 4.275, 4.415 (Fn 0.5: order 2.10, Richardson 4.457, 0.9 % below). The condition
    number, 24-30, 43-54 and 100-123, about doubles per refinement, like 1 / h. Piercing the surface (with
    the waterline integral) the same series diverges: Fn 0.4 reads 1.616, 1.392, 3.160 and Fn 0.5 3.21, 4.01,
    13.4, the condition number at Fn 0.4 rising from 45 to 252 to 1.6e4 (without the waterline integral 110,
    860, 8.2e3; with a rigid lid 16, 33, 72): the piercing row's collocation points approach the surface,
    where G_w is logarithmically singular and its panel integral is a centroid quadrature."""
    area = wigley_wetted_area(1.0, 0.1, 0.0625)
    models = [submerged_wigley(n_x, n_z, 0.007) for n_x, n_z in ((8, 2), (16, 4), (32, 8))]
    for froude in (0.3, 0.4, 0.5):
        speed = froude * math.sqrt(WATER.gravity)
        solutions = [solve_neumann_kelvin(model, speed, WATER) for model in models]
        coefficients = [s.wave_resistance / (0.5 * WATER.density * speed**2 * area) for s in solutions]
        conditions = [s.costs["condition_number"] for s in solutions]
        assert conditions[2] < 300.0
        assert all(later < 3.0 * earlier for earlier, later in zip(conditions, conditions[1:], strict=False))
        assert coefficients[2] == pytest.approx(coefficients[1], rel=0.05)
        first, second = coefficients[1] - coefficients[0], coefficients[2] - coefficients[1]
        if first * second > 0.0 and abs(second) < abs(first):
            order = math.log2(first / second)
            richardson = coefficients[2] + second / (2.0**order - 1.0)
            assert coefficients[2] == pytest.approx(richardson, rel=0.02)


# --------------------------------------------------------------------------------------------- lift
def test_rectangular_wing_lift_slope_and_induced_drag_against_lifting_line():
    # a wing on a reflection plane (the rigid lid at its root): effective aspect ratio 12, where Prandtl's
    # lifting line is accurate; a vortex lattice sits 2-3 % below it for a rectangular planform
    foil = Foil(section="0012", root_chord=1.0, tip_chord=1.0, span=6.0, sweep=0.0, root_leading_edge=(0.0, 0.0))
    incidence = math.radians(2.0)
    solution = solve_neumann_kelvin(wing(foil, 6, 20, incidence), 2.0, WATER, free_surface="rigid")
    dynamic = 0.5 * WATER.density * 4.0
    lift_slope = solution.force[1] / (dynamic * foil.planform_area) / incidence
    expected = lifting_line_slope(lambda y: np.ones_like(y), foil.span)
    assert lift_slope == pytest.approx(expected, rel=0.04)
    # Trefftz-plane induced drag: span efficiency of a rectangular wing near 1, and the same drag as the
    # Kutta-Joukowski forces on the bound vortices (the near field) to 1 %
    lift_coefficient = solution.force[1] / (dynamic * foil.planform_area)
    aspect = 2 * foil.aspect_ratio
    efficiency = lift_coefficient**2 / (math.pi * aspect * solution.induced_resistance / (dynamic * foil.planform_area))
    assert 0.95 < efficiency < 1.05
    assert solution.induced_resistance == pytest.approx(-solution.force[0], rel=0.01)


def test_keel_lift_slope_against_lifting_line_at_its_aspect_ratio():
    # the First Class 8 keel on a reflection plane: effective aspect ratio 4.5. Helmbold's lifting-line
    # extension 2 pi A / (2 + sqrt(A^2 (1 + tan^2 sweep) + 4)) holds to 5 % at this aspect ratio; Prandtl's
    # lifting line over-predicts low-aspect-ratio foils by about 5-10 %
    keel = first_class_8().keel
    foil = Foil(
        section=keel.section,
        root_chord=keel.root_chord,
        tip_chord=keel.tip_chord,
        span=keel.span,
        sweep=keel.sweep,
        root_leading_edge=(0.0, 0.0),
        name="keel",
    )
    incidence = math.radians(2.0)
    solution = solve_neumann_kelvin(wing(foil, 8, 10, incidence), 2.0, WATER, free_surface="rigid")
    lift_slope = solution.force[1] / (0.5 * WATER.density * 4.0 * foil.planform_area) / incidence
    aspect = 2 * foil.aspect_ratio
    helmbold = 2 * math.pi * aspect / (2 + math.sqrt(aspect**2 * (1 + math.tan(foil.sweep) ** 2) + 4))
    assert lift_slope == pytest.approx(helmbold, rel=0.05)
    prandtl = lifting_line_slope(
        lambda y: keel.root_chord + (keel.tip_chord - keel.root_chord) * y / keel.span, keel.span
    )
    assert 0.88 < lift_slope / prandtl < 1.0


# --------------------------------------------------------------------------------------------- yachts
def test_yacht_symmetry_at_zero_leeway_and_heel():
    # the canoe body and the appendages are symmetric about y = 0: no side force, heel or yaw moment
    yacht = first_class_8()
    model = yacht_panel_model(
        yacht,
        leeway=0.0,
        heel=0.0,
        n_stations=10,
        n_below=3,
        keel_panels=(4, 3),
        rudder_panels=(2, 2),
        submergence=0.05,
    )
    solution = solve_neumann_kelvin(model, 2.5, SEA_WATER_15C)
    drag_scale = abs(solution.near_field_resistance) + solution.wave_resistance
    assert abs(solution.force[1]) < 1e-6 * drag_scale
    assert abs(solution.moment[0]) < 1e-6 * drag_scale and abs(solution.moment[2]) < 1e-6 * drag_scale
    assert solution.induced_resistance == pytest.approx(0.0, abs=1e-9 * drag_scale)
    # the waves are mirror images about the track too; there is no free surface over the hull
    length = yacht.canoe_body.length_waterline
    x = np.array([-1.5 * length, -0.8 * length, 0.6 * length, 0.0])
    port = solution.wave_field(x, np.array([0.3 * length, 0.2 * length, 0.1 * length, 0.0]))
    starboard = solution.wave_field(x, np.array([-0.3 * length, -0.2 * length, -0.1 * length, 0.0]))
    assert np.allclose(port[:2], starboard[:2], rtol=1e-6)  # free waves: exact panel integrals
    assert port[2] == pytest.approx(starboard[2], rel=1e-3)  # near field: the adaptive G_w quadrature's error
    assert np.isnan(port[3]) and np.isnan(starboard[3])


def test_yacht_leeway_mirror_symmetry_and_lift_direction():
    # leeway to port and to starboard are mirror images: side force and yaw moment change sign
    yacht = first_class_8()
    forces = []
    for leeway in (math.radians(4.0), math.radians(-4.0)):
        model = yacht_panel_model(
            yacht, leeway=leeway, heel=0.0, n_stations=10, n_below=3, keel_panels=(4, 3), rudder_panels=(2, 2)
        )
        solution = solve_neumann_kelvin(model, 2.5, SEA_WATER_15C, free_surface="rigid")
        forces.append((solution.force[1], solution.moment[2], solution.induced_resistance))
    (side_p, yaw_p, induced_p), (side_s, yaw_s, induced_s) = forces
    assert side_p > 0.0  # the bow points to port: the keel lifts to port
    assert side_s == pytest.approx(-side_p, rel=1e-9)
    assert yaw_s == pytest.approx(-yaw_p, rel=1e-9)
    assert induced_s == pytest.approx(induced_p, rel=1e-9)


def test_hull_skeleton_spans_the_centreplane_and_joins_the_keel_root():
    """The skeleton S2 of Roux et al. (2004): the top row is the waterline from bow to stern, the bottom row
    is the keel lattice's root row itself (shared ring corners: one sheet), and every row lies inside the
    canoe body's profile t(x) or over the keel's root chord, its trailing edge on the run of the profile."""
    yacht = first_class_8()
    keel_lattice = appendage_below_hull(yacht.keel, yacht.canoe_body).mean_surface(6, 4)
    lattice = hull_skeleton(yacht.canoe_body, keel_lattice[0], 5)
    half = 0.5 * yacht.canoe_body.length_waterline
    assert lattice[0, 0, 0] == pytest.approx(half) and lattice[0, -1, 0] == pytest.approx(-half)
    np.testing.assert_array_equal(lattice[-1], keel_lattice[0])
    x, z = lattice[1:-1, :, 0], lattice[1:-1, :, 2]
    over_keel = (x <= keel_lattice[0, 0, 0] + 1e-9) & (x >= keel_lattice[0, -1, 0] - 1e-9)
    inside = yacht.canoe_body.keel_depth(x) >= -z - 2e-3  # the profile is sampled every 2 mm along x
    assert np.all(inside | over_keel)
    trailing = lattice[1:-1, -1]
    depth_at_trailing_edge = yacht.canoe_body.keel_depth(trailing[:, 0])
    np.testing.assert_allclose(depth_at_trailing_edge, -trailing[:, 2], atol=5e-3)
    with pytest.raises(InputError, match="skeleton_rows"):
        yacht_panel_model(yacht, leeway=0.0, heel=0.0, skeleton_rows=-1)


def test_hull_and_keel_side_force_against_the_dsyhs_carry_over_factor():
    """Keuning & Verwerft (2009) fit the Delft series' side force with the keel's lift (root reflected by the
    hull) times a carry-over 1 + 1.80 T_c / b_k for the hull's lift: 1.30 for the First Class 8. The panel
    model with the hull as a lifting body (skeleton S2) gives the same ratio of the hull-and-keel side force
    to the reflected keel's, at 3 deg leeway in the double-body (rigid) limit, within the regression's own
    scatter (5 %)."""
    yacht = first_class_8()
    leeway = math.radians(3.0)
    model = yacht_panel_model(yacht, leeway=leeway, heel=0.0, n_stations=16, n_below=4, keel_panels=(6, 4))
    keel_only = tuple(s for s in model.lifting_surfaces if s.name != yacht.rudder.name)
    hull_and_keel = solve_neumann_kelvin(
        dataclasses.replace(model, lifting_surfaces=keel_only), 2.5, SEA_WATER_15C, free_surface="rigid"
    )
    below = appendage_below_hull(yacht.keel, yacht.canoe_body)
    lattice = below.mean_surface(6, 4)
    lattice[..., 2] -= lattice[0, 0, 2]  # root on the mirror plane: the keel reflected at its root
    c, s = math.cos(leeway), math.sin(leeway)
    rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    far_panel = np.array([[[0.0, 0.0, -80.0], [0.01, 0.0, -80.0], [0.0, 0.01, -80.0]]])
    reflected = PanelModel(
        triangles=far_panel,
        waterline=np.zeros((0, 2, 3)),
        waterline_panel=[],
        lifting_surfaces=(LiftingSurface(lattice=lattice @ rotation.T, name="keel"),),
    )
    keel = solve_neumann_kelvin(reflected, 2.5, SEA_WATER_15C, free_surface="rigid")
    carry_over = 1.0 + 1.80 * yacht.canoe_body.draft / below.span
    assert hull_and_keel.force[1] / keel.force[1] == pytest.approx(carry_over, rel=0.05)


def test_solver_reports_the_condition_number_and_refuses_a_nearly_singular_system():
    """LAPACK's estimate of the 1-norm condition number: exact for a diagonal matrix, huge for two nearly
    equal rows; a solve is reported with it, and above LARGEST_CONDITION_NUMBER it is a failure."""
    strengths, condition = _solve_checked(np.diag([1.0, 4.0]), np.array([1.0, 2.0]))
    np.testing.assert_allclose(strengths, [1.0, 0.5])
    assert condition == pytest.approx(4.0)
    _, condition = _solve_checked(np.array([[1.0, 1.0], [1.0, 1.0 + 1e-9]]), np.ones(2))
    assert condition > 1e3 * LARGEST_CONDITION_NUMBER
    solution = solve_neumann_kelvin(sphere(1), 1.0, WATER, free_surface="rigid")
    assert solution.success and 1.0 <= solution.costs["condition_number"] < 100.0
    assert "condition number" in solution.message


def test_yacht_panel_settings_keep_the_hull_off_the_surface_with_kelvin_waves():
    """Piercing the surface, a yacht's shallow ends make the Kelvin problem ill-conditioned (Roux et al.
    2004 submerge the hull by 0.05 m): a smaller submergence is refused, naming the field; the rigid lid takes any."""
    with pytest.raises(InputError, match="panels.submergence"):
        PanelSettings(submergence=0.0)
    assert PanelSettings(submergence=0.0, free_surface="rigid").submergence == 0.0


def test_free_waves_from_the_kochin_function_match_the_green_function_downstream_of_a_submerged_sphere():
    """The free-wave spectrum A = k0 sec^3 H / (pi U) behind the sphere: 1.7 and 3.3 wavelengths downstream
    it gives the elevation of the full Green-function sum within 1 % of the largest wave there (the local
    disturbance, a dipole's 1/r^3, is below that), with the same phase. The plan view takes the free waves
    behind the sphere and the near field over and ahead of it (two radii deep, the sphere leaves a free
    surface above it), calm ahead."""
    model = sphere(1)
    speed = 0.8 * math.sqrt(WATER.gravity * DEPTH)
    solution = solve_neumann_kelvin(model, speed, WATER)
    wavelength = 2 * math.pi * speed**2 / WATER.gravity
    y = np.linspace(0.0, 1.0, 6)
    for x in (-2.0, -4.0):
        direct = solution.elevation(np.full_like(y, x), y, depth=1e-3)
        free = solution.free_wave_elevation(np.full_like(y, x), y)
        assert -x / wavelength > 1.5
        assert np.max(np.abs(free - direct)) < 0.01 * np.max(np.abs(direct))
    plan = solution.wave_field(np.array([-2.0, 0.0, 1.0]), np.array([0.0, 0.0, 0.0]))
    assert solution.aft_end == pytest.approx(-RADIUS, rel=0.05)
    assert plan[0] == pytest.approx(solution.free_wave_elevation(-2.0, 0.0))
    assert plan[1] == pytest.approx(solution.elevation(0.0, 0.0))
    assert abs(plan[2]) < 0.05 * np.max(np.abs(direct))


def test_free_surface_elevation_and_inputs():
    model = sphere(1)
    solution = solve_neumann_kelvin(model, 0.8 * math.sqrt(WATER.gravity * DEPTH), WATER)
    x, y = np.meshgrid(np.linspace(-1.5, 0.5, 5), np.linspace(-0.5, 0.5, 3))
    eta = solution.elevation(x, y)
    assert eta.shape == x.shape and np.all(np.isfinite(eta))
    # waves behind the sphere, calm ahead
    assert np.ptp(eta[:, 0]) > np.ptp(eta[:, -1])
    with pytest.raises(InputError, match="free_surface"):
        solve_neumann_kelvin(model, 1.0, WATER, free_surface="lid")
    with pytest.raises(InputError, match="speed"):
        solve_neumann_kelvin(model, 0.0, WATER)
