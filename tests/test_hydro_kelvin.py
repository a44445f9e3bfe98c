"""The Kelvin source Green function and the panel kernels: against mpmath, brute-force quadrature and the PDE.

Checks: exp(z) E1(z) against mpmath; g1's continuity across the cut (Roux et al. 2004, Eqs. (3)-(4);
docs/neumann-kelvin.md, Eq. (5)); G_w against an independent theta quadrature with scipy; derivatives against
finite differences; the free-surface condition G_xx + k0 G_z = 0 on z = 0 and Laplace's equation; the rigid-lid
limit at low speed and the radiation condition (waves only downstream); analytic panel integrals against dense
quadrature; vortex rings and their images against the doublet potential they stand for.
"""

import math
import warnings

import mpmath
import numpy as np
import pytest
from scipy import integrate, special

from boatsim.hydro.kelvin import exp_e1, g1, kelvin_green, kelvin_wave_part, triangle_source, vortex_segment

K0 = 1.57  # g / U^2 at U = 2.5 m/s, the speed of Roux et al. (2004), Figure 3


@pytest.mark.parametrize("real", [-60.0, -21.0, -14.0, -6.0, -1.0, -0.01, 0.0, 0.3, 4.0, 15.0])
def test_exp_e1_against_mpmath(real):
    # every branch (series, continued fraction, asymptotic with the Stokes term) at |z| from 1e-2 to 60
    for imag in (-40.0, -17.0, -3.0, -0.2, 1e-3, 0.4, 2.5, 9.0, 23.0, 55.0):
        z = complex(real, imag)
        expected = complex(mpmath.exp(z) * mpmath.e1(z))
        assert abs(exp_e1(z) - expected) <= 1e-8 * abs(expected)


def test_g1_is_continuous_across_the_cut():
    # g1 = exp(z) E1(z) above the negative real axis and exp(z) (E1 - 2 pi i) below: one analytic function
    for a in (0.3, 3.0, 11.0, 19.0, 30.0, 80.0):
        above, below = g1(complex(-a, 1e-13)), g1(complex(-a, -1e-13))
        assert abs(above - below) <= 1e-9 * abs(above)


def _g1_scipy(zeta: complex) -> complex:
    if abs(zeta) > 500.0:
        return 1 / zeta - 1 / zeta**2 + 2 / zeta**3 - 6 / zeta**4
    value = np.exp(zeta) * special.exp1(zeta)
    return value - 2j * np.pi * np.exp(zeta) if zeta.imag < 0 else value


def brute_force_wave_part(x: float, y: float, z: float, k0: float) -> float:
    """G_w = -(2/pi) Re int K g1(K w) d theta by adaptive quadrature on 2000 theta intervals (scipy exp1)."""

    def integrand(theta: float) -> float:
        k = k0 / math.cos(theta) ** 2
        return (k * _g1_scipy(k * complex(z, x * math.cos(theta) + y * math.sin(theta)))).real

    edges = np.linspace(-math.pi / 2, math.pi / 2, 2001)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        total = sum(
            integrate.quad(integrand, a, b, limit=100, epsabs=1e-13, epsrel=1e-11)[0]
            for a, b in zip(edges[:-1], edges[1:], strict=True)
        )
    return -2.0 / math.pi * total


def _g1_array(zeta: np.ndarray) -> np.ndarray:
    """g1 = exp(zeta) E1(zeta), minus 2 pi i exp(zeta) below the cut (scipy; asymptotic series beyond 500)."""
    large = np.abs(zeta) > 500.0
    safe = np.where(large, 1.0, zeta)
    value = np.where(large, 1 / zeta - 1 / zeta**2 + 2 / zeta**3 - 6 / zeta**4, np.exp(safe) * special.exp1(safe))
    return value - np.where(zeta.imag < 0, 2j * np.pi * np.exp(zeta), 0.0)


def independent_wave_part(x: float, y: float, z: float, k0: float) -> np.ndarray:
    """G_w and dG_w/d(X, Y, Z) by 16-point Gauss-Legendre over u = tan theta on fine fixed intervals (scipy).

    G_w = -(2 k0 / pi) Re int g1(zeta) du, zeta = k0 ((1 + u^2) Z + i sqrt(1 + u^2) (X + Y u)); the intervals
    cover pi/4 of the phase while the wave term exp(zeta) exceeds e^-40, a tenth of (1 + |u|) beyond, and half
    the scale |zeta| / |d zeta / du| of E1's logarithm, out to |u| = 1e8 (the rest is below 1e-8 k0).
    """
    wave_end = math.sqrt(max(40.0 / (k0 * abs(z)) - 1.0, 0.0))

    def width(u: float) -> float:
        s = math.sqrt(1 + u * u)
        zeta = k0 * complex((1 + u * u) * z, s * (x + y * u))
        rate = k0 * complex(2 * u * z, u * (x + y * u) / s + y * s)
        w = min(0.1 * (1 + abs(u)), 0.5 * abs(zeta) / max(abs(rate), 1e-300))
        if abs(u) < wave_end:
            w = min(w, 0.25 * math.pi / max(abs(rate.imag), 1e-300))
        return max(w, 1e-9)

    edges = [0.0]
    while edges[-1] < 1e8:
        edges.append(edges[-1] + width(edges[-1]))
    negative = [0.0]
    while negative[-1] > -1e8:
        negative.append(negative[-1] - width(negative[-1]))
    edges = np.concatenate([np.array(negative[::-1]), np.array(edges[1:])])
    nodes, weights = np.polynomial.legendre.leggauss(16)
    half = 0.5 * np.diff(edges)[:, None]
    u = (0.5 * (edges[:-1] + edges[1:]))[:, None] + half * nodes
    w = half * weights
    s = np.sqrt(1 + u * u)
    zeta = k0 * ((1 + u * u) * z + 1j * s * (x + y * u))
    value = _g1_array(zeta)
    first = value - 1 / zeta
    factor = -2 * k0 / math.pi
    return factor * np.array(
        [
            np.sum(w * value).real,
            np.sum(w * first * 1j * k0 * s).real,
            np.sum(w * first * 1j * k0 * s * u).real,
            np.sum(w * first * k0 * (1 + u * u)).real,
        ]
    )


POINTS = [(0.5, 0.2, -0.3), (-3.0, 0.5, -0.2), (-6.0, -1.5, -0.1), (2.0, 1.0, -0.05), (0.0, 0.0, -0.4)]


@pytest.mark.parametrize("point", POINTS)
def test_wave_part_against_brute_force_quadrature(point):
    values, costs = kelvin_wave_part(np.array([point]), np.zeros((1, 3)), K0, order=0)
    expected = brute_force_wave_part(*point, K0)
    # the panels' quadrature error is about 1e-8 relative (module docstring); 1e-6 leaves margin
    assert abs(values[0, 0] - expected) <= 1e-6 * abs(expected)
    assert costs[0] < 3000


def test_derivatives_against_finite_differences():
    point = np.array([[-1.3, 0.7, -0.35]])
    values, _ = kelvin_wave_part(point, np.zeros((1, 3)), K0, order=2)
    step = 1e-4
    first, second = np.zeros(3), np.zeros((3, 3))
    for a in range(3):
        shift = np.zeros((1, 3))
        shift[0, a] = step
        plus, _ = kelvin_wave_part(point + shift, np.zeros((1, 3)), K0, order=1)
        minus, _ = kelvin_wave_part(point - shift, np.zeros((1, 3)), K0, order=1)
        first[a] = (plus[0, 0] - minus[0, 0]) / (2 * step)
        second[a] = (plus[0, 1:4] - minus[0, 1:4]) / (2 * step)
    np.testing.assert_allclose(values[0, 1:4], first, rtol=1e-6)
    hessian = values[0, [4, 7, 8, 7, 5, 9, 8, 9, 6]].reshape(3, 3)
    np.testing.assert_allclose(hessian, second, rtol=1e-5, atol=1e-8 * np.abs(hessian).max())


@pytest.mark.parametrize("source", [(0.0, 0.0, -0.3), (1.2, -0.4, -0.15), (-2.0, 0.8, -0.5)])
def test_free_surface_condition_and_laplace(source):
    # field points on z = 0: G_xx + k0 G_z = 0 with G = 1/r - 1/r1 + G_w; on z = 0 the Rankine part vanishes
    # identically in x and its z-derivative is 2 z' / r^3, so G_w,XX + k0 (G_w,Z + 2 z'/r^3) = 0
    field = np.array([[0.7, 0.3, 0.0], [-1.5, -0.2, 0.0], [-4.0, 1.0, 0.0]])
    src = np.broadcast_to(np.array(source), field.shape)
    values, _ = kelvin_wave_part(field, src, K0, order=2)
    r = np.linalg.norm(field - src, axis=1)
    residual = values[:, 4] + K0 * (values[:, 3] + 2 * src[:, 2] / r**3)
    scale = np.abs(values[:, 4]) + K0 * np.abs(values[:, 3])
    # the wave part's 8-point panels over 2 pi of phase integrate to about 4e-6 (module docstring)
    assert np.all(np.abs(residual) <= 1e-5 * scale)
    laplacian = values[:, 4] + values[:, 5] + values[:, 6]
    assert np.all(np.abs(laplacian) <= 1e-5 * (np.abs(values[:, 4]) + np.abs(values[:, 5]) + np.abs(values[:, 6])))


def test_low_speed_limit_is_the_rigid_lid():
    # U -> 0 (k0 -> inf): G -> 1/r + 1/r1, i.e. G_w -> 2/r1, with corrections O(1 / (k0 r1))
    field = np.array([[0.6, 0.4, -0.5]])
    source = np.array([[0.0, 0.0, -0.7]])
    r1 = float(np.linalg.norm(field - source * [1, 1, -1]))
    values, _ = kelvin_wave_part(field, source, 2000.0, order=0)
    assert values[0, 0] == pytest.approx(2 / r1, rel=5 / (2000.0 * r1))


def test_radiation_condition_waves_only_downstream():
    # along the track behind the source the wave part keeps an O(1) oscillation; ahead of it, it decays
    x = np.linspace(4.0, 12.0, 200)
    source = np.zeros((200, 3))
    ahead, _ = kelvin_wave_part(np.stack([x, 0 * x, -0.2 + 0 * x], 1), source + [0, 0, -0.2], K0, order=0)
    behind, _ = kelvin_wave_part(np.stack([-x, 0 * x, -0.2 + 0 * x], 1), source + [0, 0, -0.2], K0, order=0)
    assert np.ptp(behind[:, 0]) > 20 * np.ptp(ahead[:, 0])
    # full G is continuous and finite on either side
    green, gradient = kelvin_green(np.array([[-2.0, 0.3, -0.1]]), np.array([[0.0, 0.0, -0.3]]), K0)
    assert np.isfinite(green).all() and np.isfinite(gradient).all()


def test_triangle_source_against_dense_quadrature():
    v = np.array([[0.0, 0.0, 0.0], [1.0, 0.2, 0.1], [0.3, 0.9, -0.2]])
    nodes, weights = np.polynomial.legendre.leggauss(80)
    a, wa = 0.5 * (nodes + 1), 0.5 * weights
    e1, e2 = v[1] - v[0], v[2] - v[0]
    twice_area = np.linalg.norm(np.cross(e1, e2))
    # collapsed (Duffy) coordinates q = v0 + s e1 + t (1 - s) e2 with Jacobian (1 - s) 2A
    s, t = np.meshgrid(a, a, indexing="ij")
    q = v[0] + s[..., None] * e1 + (t * (1 - s))[..., None] * e2
    weight = np.outer(wa, wa) * (1 - s) * twice_area
    for p in (np.array([2.0, 1.0, 1.5]), np.array([0.4, 0.3, 0.3]), np.array([-1.0, 0.2, 0.5])):
        d = p - q
        r = np.linalg.norm(d, axis=-1)
        expected_phi = np.sum(weight / r)
        expected_grad = -np.sum(weight[..., None] * d / r[..., None] ** 3, axis=(0, 1))
        phi, gx, gy, gz = triangle_source(p, v[0], v[1], v[2], False)
        assert phi == pytest.approx(expected_phi, rel=1e-9)
        np.testing.assert_allclose([gx, gy, gz], expected_grad, rtol=1e-8, atol=1e-12)


@pytest.mark.parametrize("image_sign", [0.0, -1.0, 1.0])
def test_vortex_ring_and_its_image_are_the_doublet_potential(image_sign):
    # a ring of unit circulation is the doublet potential -(1/4 pi) int dG0/dn' with G0 = 1/r + s/r1;
    # its images are the mirrored ring with the same (s = -1, Kelvin) or opposite (s = +1, lid) circulation
    a, b, c, d = (np.array(v, dtype=float) for v in ([0, 0, -1], [0, 0, -2], [-1, 0, -2], [-1, 0, -1]))
    normal = np.cross(c - a, d - b)
    normal /= np.linalg.norm(normal)
    nodes, weights = np.polynomial.legendre.leggauss(60)
    u, w = 0.5 * (nodes + 1), 0.5 * weights
    grid = a + u[:, None, None] * (d - a) + u[None, :, None] * (b - a)
    area = np.linalg.norm(np.cross(d - a, b - a))

    def potential(p: np.ndarray) -> float:
        r = p - grid
        direct = np.sum(r * normal, axis=-1) / np.linalg.norm(r, axis=-1) ** 3
        image_points = grid * [1, 1, -1]
        image_normal = normal * [1, 1, -1]
        r1 = p - image_points
        image = np.sum(r1 * image_normal, axis=-1) / np.linalg.norm(r1, axis=-1) ** 3
        return -np.sum(np.outer(w, w) * (direct + image_sign * image)) * area / (4 * math.pi)

    p = np.array([0.3, 0.4, -1.3])
    h = 1e-5
    expected = np.array([(potential(p + h * e) - potential(p - h * e)) / (2 * h) for e in np.eye(3)])
    ring = np.zeros(3)
    mirror_circulation = {0.0: 0.0, -1.0: 1.0, 1.0: -1.0}[image_sign]
    for start, end in ((a, b), (b, c), (c, d), (d, a)):
        ring += vortex_segment(*p, *start, *end)
        ring += mirror_circulation * np.array(vortex_segment(*p, *(start * [1, 1, -1]), *(end * [1, 1, -1])))
    np.testing.assert_allclose(ring, expected, rtol=1e-6, atol=1e-9)


# --------------------------------------------------------------------------------------------- fast G_w (tables)
@pytest.fixture(scope="module")
def near_field_tables_built(tmp_path_factory):
    from boatsim.hydro.kelvin_tables import near_field_tables

    return near_field_tables(directory=tmp_path_factory.mktemp("kelvin"))


def _panel_domain_pairs(rng: np.random.Generator, n: int, k0: float) -> dict[str, np.ndarray]:
    """(X, Y, Z) of the First Class 8's panel pairs: hull and keel, the surface band, the wake strip under it."""
    wake = max(3 * 8.0, 6 * math.pi / k0) + 8.0
    uniform = rng.uniform
    return {
        "hull and appendages": np.column_stack([uniform(-8, 8, n), uniform(-3, 3, n), -uniform(0.1, 4.0, n)]),
        "free-surface band": np.column_stack([uniform(-8, 8, n), uniform(-3, 3, n), -uniform(0.05, 0.1, n)]),
        "wake strip under the surface": np.column_stack(
            [-uniform(0.0, wake, n), uniform(-0.4, 0.4, n), -uniform(0.05, 0.15, n)]
        ),
    }


@pytest.mark.parametrize("region", ["hull and appendages", "free-surface band", "wake strip under the surface"])
@pytest.mark.parametrize("speed", [1.0, 2.5, 6.0])
def test_fast_wave_part_error_map_within_1e_4_of_the_local_scale(speed, region, near_field_tables_built):
    # the error of the tables + wave integral against the reference quadrature, over the domain of the yacht's
    # panels at 1-6 m/s, relative to the local scale of G: 1/r1 + k0 for G_w, 1/r1^2 + k0^2 for its gradient
    from boatsim.hydro.kelvin import wave_part_many
    from boatsim.hydro.kelvin_tables import fast_wave_part_many

    tables = near_field_tables_built
    k0 = 9.81 / speed**2
    delta = _panel_domain_pairs(np.random.default_rng(int(10 * speed)), 300, k0)[region]
    reference, _ = wave_part_many(delta, k0, 1)
    fast, _ = fast_wave_part_many(delta, k0, 1, tables.kinds, tables.bounds, tables.coefficients)
    r1 = np.linalg.norm(delta, axis=1)
    value_error = np.abs(fast[:, 0] - reference[:, 0]) / (1 / r1 + k0)
    gradient_error = np.abs(fast[:, 1:4] - reference[:, 1:4]).max(axis=1) / (1 / r1**2 + k0**2)
    # where the two disagree (downstream near the surface, where the reference's phase-resolved panels
    # accumulate about 1e-4 over thousands of waves) an independent fixed-interval quadrature decides
    for i in np.flatnonzero((value_error > 1e-4) | (gradient_error > 1e-4)):
        expected = independent_wave_part(*delta[i], k0)
        assert abs(fast[i, 0] - expected[0]) <= 1e-4 * (1 / r1[i] + k0), (region, delta[i])
        assert np.abs(fast[i, 1:4] - expected[1:]).max() <= 1e-4 * (1 / r1[i] ** 2 + k0**2), (region, delta[i])


def test_fast_wave_part_hessian_against_the_reference(near_field_tables_built):
    # the doublet panels' second derivatives: the Chebyshev tables of R^2 hess F carry them to about 1e-2 of
    # 1/r1^3 + k0^3 near the surface (the tables' fit, measured at the build), well inside at depth
    from boatsim.hydro.kelvin import wave_part_many
    from boatsim.hydro.kelvin_tables import fast_wave_part_many

    tables = near_field_tables_built
    rng = np.random.default_rng(3)
    delta = np.column_stack([rng.uniform(-6, 6, 400), rng.uniform(-2, 2, 400), -rng.uniform(0.3, 2.0, 400)])
    reference, _ = wave_part_many(delta, K0, 2)
    fast, _ = fast_wave_part_many(delta, K0, 2, tables.kinds, tables.bounds, tables.coefficients)
    r1 = np.linalg.norm(delta, axis=1)
    error = np.abs(fast[:, 4:] - reference[:, 4:]).max(axis=1) / (1 / r1**3 + K0**3)
    assert error.max() <= 1e-3


def test_near_field_hessian_contraction_is_the_chebyshev_tensor_sum(near_field_tables_built):
    # the ten-component contraction of the doublet panels equals the triple Chebyshev sum it stands for,
    # sum_ijk c_ijk T_i(u_r) T_j(u_theta) T_k(u_psi), and its first four components the gradient path's
    from boatsim.hydro.kelvin_tables import _contract

    table = near_field_tables_built.coefficients[2]
    n_r, n_t, n_a = table.shape[0], table.shape[1], table.shape[3]
    for u_r, u_t, u_a in [(0.3, -0.7, 0.9), (-1.0, 1.0, 0.0)]:
        bases = [np.polynomial.chebyshev.chebvander(u, n - 1)[0] for u, n in ((u_r, n_r), (u_t, n_t), (u_a, n_a))]
        padded = [np.concatenate([b, np.zeros(32 - len(b))]) for b in bases]
        expected = np.einsum("ijck,i,j,k->c", table, *bases)
        every, gradient = np.zeros(10), np.zeros(10)
        _contract(table, *padded, 10, every)
        _contract(table, *padded, 4, gradient)
        scale = np.abs(table).sum(axis=(0, 1, 3))
        np.testing.assert_allclose(every, expected, rtol=0, atol=1e-13 * scale.max())
        np.testing.assert_allclose(gradient[:4], every[:4], rtol=0, atol=1e-13 * scale.max())


def test_reference_quadrature_near_the_surface_far_from_the_source():
    # |Z| << |X| ahead of the source, and |Y| < |X| / 4000 behind it: the two cases the adaptive quadrature
    # missed (the flat plateau of Re exp(zeta) E1(zeta) out to u ~ |X| / hypot(Y, Z); the wave region's
    # limit when Y is too small to split at -X/Y), against the brute-force theta quadrature
    for point in [(5.0, 0.001, -0.01), (1.45, 3e-4, -3.3e-4), (-2.0, 1e-4, -0.3)]:
        values, _ = kelvin_wave_part(np.array([point]), np.zeros((1, 3)), 1.0, order=0)
        expected = brute_force_wave_part(*point, 1.0)
        assert abs(values[0, 0] - expected) <= 1e-6 * abs(expected)


def test_selected_by_name_with_the_same_result(monkeypatch, tmp_path):
    monkeypatch.setenv("BOATSIM_CACHE", str(tmp_path))
    field = np.array([[-1.3, 0.7, -0.35], [2.0, -0.4, -0.2]])
    source = np.array([[0.0, 0.0, -0.1], [0.5, 0.3, -0.4]])
    quadrature, _ = kelvin_wave_part(field, source, K0, method="quadrature")
    tables, _ = kelvin_wave_part(field, source, K0, method="tables")
    np.testing.assert_allclose(tables[:, :4], quadrature[:, :4], rtol=1e-4, atol=1e-4 * K0**2)
    assert list(tmp_path.glob("kelvin/near_field_*.npz"))
    with pytest.raises(ValueError, match="method"):
        kelvin_wave_part(field, source, K0, method="series")


@pytest.mark.parametrize(
    "point",
    [
        (-3.0, 0.5, -0.3),
        (-1.0, 0.0, -1.0),
        (-20.0, 5.0, -0.1),
        (-40.0, 1.0, -0.03),
        (-300.0, 0.1, -0.5),
        (-60.0, 20.0, -0.02),
        (-3.0, 5.0, -0.02),
        (-0.01, 0.01, -0.02),
        (-100.0, 0.0, -0.05),
        (-3.7, 0.36, -1.0),
    ],
)
def test_wave_term_on_its_deformed_contour_against_the_real_axis(point):
    # W = 4 int exp(z (1 + t^2)) sin((x + y t) sqrt(1 + t^2)) dt and its gradient, by 16-point Gauss-Legendre
    # on the real axis at 1/8 of a wave per panel (up to 10^5 waves), against the few hundred nodes of the
    # steepest-descent-like contour: the deformation is exact, so they agree to the truncation's precision
    from boatsim.hydro.kelvin_tables import wave_term

    x, y, z = point
    end = math.sqrt(40.0 / -z)
    rate = abs(x) + 2 * y * end + 2 * abs(z) * end
    edges = np.linspace(-end, end, int(2 * end * rate / (0.25 * math.pi)) + 2)
    nodes, weights = np.polynomial.legendre.leggauss(16)
    half = 0.5 * np.diff(edges)[:, None]
    t = (0.5 * (edges[:-1] + edges[1:]))[:, None] + half * nodes
    s = np.sqrt(1 + t * t)
    amplitude = 4 * half * weights * np.exp(z * s * s)
    phase = (x + y * t) * s
    expected = [np.sum(amplitude * np.sin(phase)), np.sum(amplitude * np.cos(phase) * s)]
    expected += [np.sum(amplitude * np.cos(phase) * t * s), np.sum(amplitude * np.sin(phase) * s * s)]
    out = np.zeros(10)
    count = wave_term(x, y, z, 1, out)
    # the contour stops where the integrand falls below exp(-18): a tenth of the 1e-4 budget of G_w, whose
    # tables take up to 4e-5 of it (measured: at most 3.1e-6, at 300 waves downstream)
    np.testing.assert_allclose(out[:4], expected, rtol=0, atol=1e-5 * (1 + np.abs(expected).max()))
    assert count < 600
