"""Michell's thin-ship integral: closed forms for the Wigley hull, an independent quadrature, meshes, depth.

The Wigley hull f = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2) has closed-form x and z integrals in Michell's
amplitude (Wigley 1934; the x integral is of x sin(k x), the z integral of (1 - z^2/T^2) exp(K z)), so the
only numerical step left in this reference solution is the one-dimensional lambda integral, done here with adaptive
quadrature (scipy ``quad``) to 1e-10. The module's discretisation is exact for bilinear offsets, so its error
is the bilinear interpolation error of the parabolic hull: second order in the grid spacing.
"""

import warnings

import numpy as np
import pytest
from scipy import integrate
from scipy.optimize import brentq

from boatsim.errors import InputError
from boatsim.geometry.shells import wigley_hull_mesh, wigley_wetted_area
from boatsim.hydro.michell import MichellHull, michell_wave_resistance, michell_wave_resistance_coefficient
from boatsim.water import FRESH_WATER_15C, Water

WATER = FRESH_WATER_15C
LENGTH, BEAM, DRAFT = 1.0, 0.1, 0.0625  # the standard Wigley model proportions B/L = 0.1, T/L = 0.0625


def wigley_offsets(n_x: int, n_z: int, beam: float = BEAM) -> MichellHull:
    x = np.linspace(-LENGTH / 2, LENGTH / 2, n_x)
    z = np.linspace(-DRAFT, 0.0, n_z)
    f = 0.5 * beam * (1 - (2 * x / LENGTH) ** 2)[None, :] * (1 - (z / DRAFT) ** 2)[:, None]
    return MichellHull(x=x, z=z, half_breadth=f, name="wigley")


def wigley_amplitude(k_x: np.ndarray, k: np.ndarray, beam: float = BEAM) -> np.ndarray:
    """Closed-form Michell amplitude of the Wigley hull in deep water."""
    a = LENGTH / 2
    along = (-8j * beam / LENGTH**2) * (np.sin(k_x * a) / k_x**2 - a * np.cos(k_x * a) / k_x)
    down = 1 / k - 2 / (k**3 * DRAFT**2) + np.exp(-k * DRAFT) * (2 / (k**2 * DRAFT) + 2 / (k**3 * DRAFT**2))
    return along * down


def wigley_resistance(speed: float, lambda_max: float = 40.0) -> float:
    """Deep-water Michell resistance of the Wigley hull: adaptive quadrature of the closed-form amplitude."""
    k0 = WATER.gravity / speed**2

    def integrand(t: float) -> float:
        lam = np.cosh(t)
        return abs(wigley_amplitude(k0 * lam, k0 * lam**2)) ** 2 * lam**2

    edges = np.linspace(0.0, np.arccosh(lambda_max), 400)
    total = 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", integrate.IntegrationWarning)
        for low, high in zip(edges[:-1], edges[1:], strict=True):
            total += integrate.quad(integrand, low, high, epsabs=0.0, epsrel=1e-10, limit=200)[0]
    return 4 * WATER.density * WATER.gravity**2 / (np.pi * speed**2) * total


def speed_at(froude: float) -> float:
    return froude * np.sqrt(WATER.gravity * LENGTH)


def test_amplitude_is_exact_for_bilinear_offsets_of_a_bilinear_hull():
    # f = (1 - |2x/L|)(1 + z/T) is itself bilinear on a grid with nodes at x = 0: the module must be exact
    x = np.linspace(-0.5, 0.5, 11)
    z = np.linspace(-DRAFT, 0.0, 5)
    f = 0.05 * (1 - np.abs(2 * x))[None, :] * (1 + z / DRAFT)[:, None]
    hull = MichellHull(x=x, z=z, half_breadth=f)
    k_x = np.array([0.3, 4.0, 25.0])
    k = np.array([0.2, 9.0, 300.0])

    def brute(kx: float, kk: float) -> complex:
        # f_x = -0.1 sign(x) (1 + z/T): the z integral by adaptive quadrature, the x integral in closed form,
        # int_{-1/2}^{1/2} sign(x) exp(i kx x) dx = 2i (1 - cos(kx/2)) / kx
        down = integrate.quad(lambda s: (1 + s / DRAFT) * np.exp(kk * s), -DRAFT, 0.0, epsabs=0, epsrel=1e-13)[0]
        return -0.1 * down * 2j * (1 - np.cos(kx / 2)) / kx

    expected = np.array([brute(a, b) for a, b in zip(k_x, k, strict=True)])
    np.testing.assert_allclose(hull.amplitude(k_x, k), expected, rtol=1e-10, atol=1e-16)


@pytest.mark.parametrize("froude", [0.2, 0.3, 0.4, 0.5, 0.7, 1.0])
def test_wigley_resistance_against_closed_form_amplitude(froude):
    # the bilinear error on a 201 x 41 grid is 3e-4 (second order; see the convergence test): tolerance 1e-3
    speed = speed_at(froude)
    computed = float(wigley_offsets(201, 41).resistance(speed, WATER))
    expected = wigley_resistance(speed)
    assert abs(computed - expected) / (1e-3 * expected) < 1.0


def test_wigley_wave_resistance_coefficient_against_doctors_and_beck_1987():
    """Published thin-ship value: Doctors & Beck (1987), "Numerical aspects of the Neumann-Kelvin problem",
    J. Ship Research 31(1), 1-13, Table 1, give 10^3 C_w = 1.2486 for Michell's integral on the standard
    Wigley hull (B/L = 0.1, T/L = 0.0625) at Fn = 0.35, C_w = R / (1/2 rho U^2 S) on the wetted area S.
    The closed-form amplitude gives 1.2479; the 0.1 % tolerance covers the published four digits and the
    paper's own quadrature."""
    speed = speed_at(0.35)
    coefficient = wigley_resistance(speed) / (0.5 * WATER.density * speed**2 * wigley_wetted_area(LENGTH, BEAM, DRAFT))
    assert 1e3 * coefficient == pytest.approx(1.2486, rel=1e-3)
    computed = float(wigley_offsets(401, 81).resistance(speed, WATER))
    assert computed == pytest.approx(wigley_resistance(speed), rel=1e-3)


def test_wigley_grid_convergence_is_second_order():
    speed = speed_at(0.4)
    expected = wigley_resistance(speed)
    errors = [abs(float(wigley_offsets(n, m).resistance(speed, WATER)) - expected) for n, m in ((51, 11), (101, 21))]
    order = np.log2(errors[0] / errors[1])
    assert 1.8 < order < 2.2


def test_wigley_against_independent_gauss_quadrature_of_the_hull_surface():
    # F by tensor Gauss-Legendre on the analytic slope f_x (no offsets grid), lambda by the trapezoidal rule
    # in t on 40 000 points: shares nothing with the module's discretisation
    speed = speed_at(0.35)
    k0 = WATER.gravity / speed**2
    xg, wx = np.polynomial.legendre.leggauss(400)
    zg, wz = np.polynomial.legendre.leggauss(60)
    x, wx = 0.5 * LENGTH * xg, 0.5 * LENGTH * wx
    z, wz = 0.5 * DRAFT * (zg - 1), 0.5 * DRAFT * wz
    slope = (0.5 * BEAM) * (-8 * x / LENGTH**2)[None, :] * (1 - (z / DRAFT) ** 2)[:, None]
    t = np.linspace(0.0, np.arccosh(40.0), 40001)
    lam = np.cosh(t)
    amplitude = np.empty(t.shape, dtype=complex)
    for start in range(0, len(t), 2000):
        part = slice(start, start + 2000)
        down = np.exp(k0 * lam[part, None] ** 2 * z[None, :]) * wz[None, :]
        along = np.exp(1j * k0 * lam[part, None] * x[None, :]) * wx[None, :]
        amplitude[part] = np.einsum("mj,ji,mi->m", down, slope, along)
    integral = np.trapezoid(np.abs(amplitude) ** 2 * lam**2, t)
    brute = 4 * WATER.density * WATER.gravity**2 / (np.pi * speed**2) * integral
    computed = float(wigley_offsets(401, 81).resistance(speed, WATER))
    assert abs(computed - brute) / (2e-4 * brute) < 1.0


def test_lambda_truncation_is_below_1e_4():
    speed = speed_at(1.0)  # the slowest tail decay is at high Froude number
    assert abs(wigley_resistance(speed, 40.0) / wigley_resistance(speed, 1e4) - 1) < 1e-4


def test_rowing_wave_curve_stops_at_the_waves_the_offset_stations_resolve():
    """k0 lambda <= pi / dx: the cut leaves the racing speeds exact and removes the unresolved short waves."""
    from boatsim.rowing.assembly import resolved_lambda_max

    hull = MichellHull.from_mesh(wigley_hull_mesh(8.0, 0.3, 0.12, freeboard=0.1, n_x=48, n_z=8))
    spacing = float(np.max(np.diff(hull.x)))
    # no wave resolved below sqrt(g dx / pi); the cut equals lambda = 40 at sqrt(40 g dx / pi)
    slowest = np.sqrt(FRESH_WATER_15C.gravity * spacing / np.pi)
    assert resolved_lambda_max(0.99 * slowest, spacing, FRESH_WATER_15C) < 1.0 < resolved_lambda_max(
        1.01 * slowest, spacing, FRESH_WATER_15C
    )
    assert resolved_lambda_max(np.sqrt(40.0) * slowest, spacing, FRESH_WATER_15C) == pytest.approx(40.0)
    # at 1.5 m/s (Fn 0.17) the cut at lambda ~ 18 moves R by under 1e-3: the tail beyond is short waves
    cut = resolved_lambda_max(1.5, spacing, FRESH_WATER_15C)
    full = float(hull.resistance(1.5, FRESH_WATER_15C))
    assert float(hull.resistance(1.5, FRESH_WATER_15C, lambda_max=cut)) == pytest.approx(full, rel=1e-3)


def test_mesh_sampling_of_the_wigley_mesh_converges_to_the_offsets_result():
    speeds = speed_at(np.array([0.3, 0.5]))
    reference = wigley_offsets(401, 81).resistance(speeds, WATER)
    mesh = wigley_hull_mesh(LENGTH, BEAM, DRAFT, freeboard=0.03, n_x=80, n_z=16)
    hull = MichellHull.from_mesh(mesh)
    # the faceted 80 x 16 mesh differs from the parabolic hull by 0.4 % in R (halves with each refinement)
    np.testing.assert_allclose(hull.resistance(speeds, WATER), reference, rtol=6e-3)
    # exact wetted area of the Wigley hull S = 0.14879 L^2 (closed-form surface integral, 6 digits)
    assert hull.reference_area == pytest.approx(0.148790 * LENGTH**2, rel=2e-3)
    assert hull.displacement == pytest.approx(4 / 9 * LENGTH * BEAM * DRAFT, rel=2e-3)


def test_mesh_attitude_translation_invariance_and_functional_forms():
    mesh = wigley_hull_mesh(LENGTH, BEAM, DRAFT, freeboard=0.03, n_x=40, n_z=8)
    speed = speed_at(0.4)
    moved = mesh.translated(np.array([0.3, 0.0, -0.01]))
    # the same wetted shape: heave the moved mesh back up by 0.01
    assert michell_wave_resistance(moved, speed, WATER, heave=0.01) == pytest.approx(
        michell_wave_resistance(mesh, speed, WATER), rel=1e-3
    )
    # deeper immersion makes more waves
    assert michell_wave_resistance(mesh, speed, WATER, heave=-0.01) > michell_wave_resistance(mesh, speed, WATER)
    coefficient = michell_wave_resistance_coefficient(mesh, speed, WATER)
    hull = MichellHull.from_mesh(mesh)
    assert coefficient == pytest.approx(
        michell_wave_resistance(mesh, speed, WATER) / (0.5 * WATER.density * speed**2 * hull.reference_area)
    )


def test_thin_ship_scaling_and_reversibility():
    # Michell's R is quadratic in the offsets and depends on |U| only
    speed = speed_at(0.45)
    thin, thick = wigley_offsets(101, 21, beam=0.05), wigley_offsets(101, 21, beam=0.1)
    assert float(thick.resistance(speed, WATER)) == pytest.approx(4 * float(thin.resistance(speed, WATER)), rel=1e-12)
    assert float(thick.resistance(-speed, WATER)) == float(thick.resistance(speed, WATER))
    assert float(thick.resistance(0.0, WATER)) == 0.0


def test_finite_depth_tends_to_deep_water_and_matches_an_independent_quadrature():
    hull = wigley_offsets(101, 21)
    speed = speed_at(0.5)
    deep = float(hull.resistance(speed, WATER))
    very_deep = Water(density=WATER.density, kinematic_viscosity=WATER.kinematic_viscosity, depth=20 * LENGTH)
    assert float(hull.resistance(speed, very_deep)) == pytest.approx(deep, rel=1e-9)

    # depth Froude number 0.91: the finite-depth formula evaluated independently, with the wavenumber from
    # scipy's brentq, the cosh decay integrated by 24-point Gauss-Legendre on each waterline interval (the
    # module integrates it in closed form) and the t integral by Gauss-Legendre on 3000 panels
    depth = 0.3
    shallow = Water(density=WATER.density, kinematic_viscosity=WATER.kinematic_viscosity, depth=depth)
    k0 = WATER.gravity / speed**2
    zg, wg = np.polynomial.legendre.leggauss(24)
    a, b = hull.z[:-1], hull.z[1:]
    s = 0.5 * (b - a)[:, None] * (zg[None, :] + 1) + a[:, None]
    ws = 0.5 * (b - a)[:, None] * wg[None, :]
    rising, falling = (s - a[:, None]) / (b - a)[:, None], (b[:, None] - s) / (b - a)[:, None]
    slopes = np.diff(hull.half_breadth, axis=1) / np.diff(hull.x)[None, :]
    tg, wt = np.polynomial.legendre.leggauss(6)
    edges = np.linspace(0.0, np.arccosh(40.0), 3001)
    t = (0.5 * (edges[1:] - edges[:-1])[:, None] * (tg[None, :] + 1) + edges[:-1, None]).ravel()
    w = (0.5 * (edges[1:] - edges[:-1])[:, None] * wt[None, :]).ravel()
    lam = np.cosh(t)
    k = np.array(
        [
            brentq(lambda q, c=k0 * lam_i**2: q - c * np.tanh(q * depth), 1e-12, k0 * lam_i**2 + 1.0, xtol=1e-14)
            for lam_i in lam
        ]
    )
    total = 0.0
    for kk, ll, ww in zip(k, lam, w, strict=True):
        decay = (np.exp(kk * s) + np.exp(-kk * (s + 2 * depth))) / (1 + np.exp(-2 * kk * depth))
        hat = np.zeros(len(hull.z))
        hat[1:] += np.sum(ws * rising * decay, axis=1)
        hat[:-1] += np.sum(ws * falling * decay, axis=1)
        kx = kk / ll
        along = (np.exp(1j * kx * hull.x[1:]) - np.exp(1j * kx * hull.x[:-1])) / (1j * kx)
        sech2 = 1 / np.cosh(min(kk * depth, 300.0)) ** 2
        total += ww * kk * k0 / (1 - ll**2 * k0 * depth * sech2) * abs(hat @ slopes @ along) ** 2
    expected = 4 * WATER.density * speed**2 / np.pi * total
    computed = float(hull.resistance(speed, shallow))
    assert computed == pytest.approx(expected, rel=1e-6)
    # shallow water near the critical speed raises the resistance (here by about a third)
    assert computed > 1.2 * deep


def test_curve_dataset_is_labelled():
    data = wigley_offsets(51, 11).curve(np.array([0.3, 0.5]), WATER)
    for name in ("wave_resistance", "wave_resistance_coefficient", "speed"):
        assert data[name].attrs["units"] and data[name].attrs["long_name"]
    assert data.froude_number.attrs["units"] == "1"
    assert data.attrs["boatsim_version"]


def test_invalid_inputs_name_the_field():
    hull = wigley_offsets(11, 5)
    with pytest.raises(InputError, match="michell.z"):
        MichellHull(x=hull.x, z=hull.z - 0.1, half_breadth=hull.half_breadth)
    with pytest.raises(InputError, match="michell.half_breadth"):
        MichellHull(x=hull.x, z=hull.z, half_breadth=-hull.half_breadth - 1.0)
    with pytest.raises(InputError, match="water.depth"):
        too_shallow = Water(density=1000.0, kinematic_viscosity=1e-6, depth=0.5 * DRAFT)
        hull.resistance(1.0, too_shallow)
    with pytest.raises(InputError, match="n_stations"):
        MichellHull.from_mesh(wigley_hull_mesh(1.0, 0.1, 0.05, freeboard=0.02), n_stations=2)
    with pytest.raises(InputError, match="heave"):
        MichellHull.from_mesh(wigley_hull_mesh(1.0, 0.1, 0.05, freeboard=0.02), heave=1.0)
