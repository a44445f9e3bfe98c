"""Fast wave part G_w of the Kelvin source: zoned Chebyshev tables of the near field plus the wave integral.

Newman's (1987) decomposition, in coordinates scaled by k0 = g / U^2 (x = k0 X, y = k0 Y, z = k0 Z < 0,
R = sqrt(x^2 + y^2 + z^2), the field point relative to the source's image):

    G_w = -k0 (N(|x|, |y|, z) + H(-x) W(x, |y|, z)),
    W = 4 int_{-inf}^{inf} exp(z (1 + t^2)) sin((x + |y| t) sqrt(1 + t^2)) dt,                     (1)

where N, the near field, is even in x and y and does not oscillate, and W, the wave term, lives only
downstream (it vanishes with x, and the kink of N(|x|) at x = 0 cancels the jump of dW/dx). Ahead of the
source (x >= 0) W = 0, so N = -G_w / k0 there: N and its derivatives are tabulated from the reference
quadrature :func:`boatsim.hydro.kelvin.wave_part` at x >= 0 and k0 = 1, the quadrature being exact to about
1e-8 there (no waves to resolve).

Near field
----------
N tends to the direction-dependent limit l0 = -2 (1 - z / (R + |x|)) as R -> 0 (Newman 1987, the part of the
double integral singular at the origin, integrated analytically); the remainder F = N - l0 vanishes like
R log R. F, R grad F and R^2 hess F are smooth functions of (ln R, theta, psi) with theta = acos(|z| / R)
and psi = atan(|y| / |x|), and of (R_far / R, theta, psi) beyond R_far; they are interpolated by tensor
Chebyshev series on zones of R (:class:`TableSettings`), each built from the reference quadrature at its
Chebyshev points of the first kind; they are built once and cached on disk
(:func:`near_field_tables`). l0 and its derivatives are added in closed form.

Wave term
---------
W and its derivatives are single integrals of exp(h(t)) with h(t) = z (1 + t^2) + i g(t),
g(t) = (x + |y| t) sqrt(1 + t^2). On the real line the integrand oscillates without decaying over
thousands of waves when the source and the field point are near the surface and far apart (the wake strip);
h is analytic away from the branch points t = +-i, so the path is moved off the real axis, towards the side
where exp(i g) decays (the sign of g'), by delta(t) = tanh(g'(t) / 4) sqrt(1/4 + t^2/4): the contour keeps the
stationary points of g (the transverse and diverging waves, where the steepest-descent paths of the wave
term cross the real axis), its height stays below 1/2 at t = 0 and its slope below 1 far away, so that it
sweeps no singularity and the integrand decays in the sector between the two paths. Along it the integrand
falls exponentially away from the stationary points and from t = 0: 8-point Gauss-Legendre panels (4 pi of
phase, a factor e^8 of modulus) march outwards from those points until exp(h) < exp(-18) = 1.5e-8, about a
hundred nodes whatever the number of waves, each one complex exponential and square root, without the
exponential integral.

Error
-----
Relative to the local scale of G (1/r1 + k0 for G_w, 1/r1^2 + k0^2 for its gradient, r1 the distance to
the source's image), the tables reproduce the reference to about 2e-6 in G_w and 4e-5 in the gradient
(the fit of the ~1e-7 noise of the reference's own values, near the surface); the wave integral agrees with
a dense real-axis quadrature to 3e-6 of 1 + |W| (300 waves downstream; 1e-8 within a few waves), a tenth of
the 1e-4 budget or less.
The test ``test_fast_wave_part_error_map_within_1e_4_of_the_local_scale`` maps the error
over the First Class 8's panel pairs at 1-6 m/s, near the free surface and along the wake strip under it,
and fails above 1e-4; downstream near the surface, where the reference's phase-resolved panels accumulate
errors of about 1e-4 over thousands of waves, an independent fixed-interval quadrature decides, and the
fast function is the more accurate of the two. The second derivatives (for doublet panels) are within
about 1e-3 of 1/r1^3 + k0^3. Below k0 r1 = 0.01, outside the tables, the reference answers.

References
----------
.. [1] J. N. Newman (1987), "Evaluation of the wave-resistance Green function: part 1 - the double
   integral", J. Ship Res. 31(2), 79-90: the near-field term, its singular part at the origin, and its
   approximation by polynomials over zones of the scaled coordinates.
.. [2] J. N. Newman (1987), "Evaluation of the wave-resistance Green function: part 2 - the single
   integral on the centerplane", J. Ship Res. 31(3), 145-150: the wave term as a single integral.
.. [3] L. N. Trefethen (2013), *Approximation Theory and Approximation Practice*, SIAM, chapters 3-4:
   Chebyshev interpolants at Chebyshev points and their coefficients by the discrete cosine transform.
"""

from __future__ import annotations

import cmath
import hashlib
import io
import json
import math
import os
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numba
import numpy as np
from scipy.fft import dct

from boatsim.atomic import write_bytes_atomically
from boatsim.errors import CacheError
from boatsim.hydro.kelvin import wave_part

TABLE_VERSION = 1
"""Version of the tables' construction; part of their cache key."""

N_COMPONENTS = 10
"""Tabulated components: F, R dF/d(x, y, z), R^2 d2F/d(xx, yy, zz, xy, xz, yz)."""

_LOG_ZONE, _INVERSE_ZONE = 0, 1
_MOST_POINTS = 32
_HALF_PI = 0.5 * math.pi


@dataclass(frozen=True)
class TableSettings:
    """Zones and degrees of the near-field tables (scaled coordinates, R = k0 r1).

    Parameters
    ----------
    zone_edges : tuple of float
        Edges of the zones in R [-]: ln R is the variable from the first to the last edge, R_far / R
        beyond the last (R_far the last edge); below the first the tables do not apply.
    degrees : tuple of int
        Chebyshev points per zone along (R, theta, psi).
    """

    zone_edges: tuple[float, ...] = (0.01, 0.1, 0.5, 2.0, 6.0, 15.0)
    degrees: tuple[int, int, int] = (10, 12, 12)

    def key(self) -> str:
        """SHA-256 of the settings and the table version, naming the cache file."""
        text = json.dumps({"version": TABLE_VERSION, **asdict(self)}, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()


@dataclass(frozen=True)
class NearFieldTables:
    """Chebyshev coefficients of the near field, zone by zone.

    Attributes
    ----------
    settings : TableSettings
        Their zones and degrees.
    kinds : ndarray of int, shape (n_zones,)
        0: ln R on [low, high]; 1: R_far / R on (0, 1].
    bounds : ndarray, shape (n_zones, 2)
        The zone's variable range.
    coefficients : ndarray, shape (n_zones, n_R, n_theta, 10, n_psi)
        Chebyshev coefficients of F, R grad F and R^2 hess F, psi innermost so that each component's psi
        sums read contiguous coefficients (stored on disk components first).
    """

    settings: TableSettings
    kinds: np.ndarray
    bounds: np.ndarray
    coefficients: np.ndarray


def _zones(settings: TableSettings) -> tuple[np.ndarray, np.ndarray]:
    edges = settings.zone_edges
    kinds = [_LOG_ZONE] * (len(edges) - 1) + [_INVERSE_ZONE]
    bounds = [(math.log(a), math.log(b)) for a, b in zip(edges[:-1], edges[1:], strict=True)] + [(0.0, 1.0)]
    return np.array(kinds, dtype=np.int64), np.array(bounds)


def chebyshev_points(count: int, low: float, high: float) -> np.ndarray:
    """Chebyshev points of the first kind on [low, high], in increasing order."""
    nodes = -np.cos(math.pi * (np.arange(count) + 0.5) / count)
    return low + 0.5 * (high - low) * (nodes + 1.0)


def chebyshev_coefficients(values: np.ndarray, axes: tuple[int, ...]) -> np.ndarray:
    """Coefficients of the interpolant through values at first-kind Chebyshev points (increasing), per axis."""
    coefficients = values
    for axis in axes:
        count = coefficients.shape[axis]
        flipped = np.flip(coefficients, axis=axis)  # cos(pi (k + 1/2) / n) decreasing
        transformed = dct(flipped, type=2, axis=axis) / count
        first = [slice(None)] * coefficients.ndim
        first[axis] = 0
        transformed[tuple(first)] *= 0.5
        coefficients = transformed
    return coefficients


def zone_points(kind: int, low: float, high: float, far: float, settings: TableSettings) -> np.ndarray:
    """Scaled Cartesian points (x >= 0, y >= 0, z < 0) of a zone's Chebyshev grid, shape (n_R, n_t, n_a, 3)."""
    n_r, n_t, n_a = settings.degrees
    variable = chebyshev_points(n_r, low, high)
    radius = np.exp(variable) if kind == _LOG_ZONE else far / variable
    polar = chebyshev_points(n_t, 0.0, _HALF_PI)
    azimuth = chebyshev_points(n_a, 0.0, _HALF_PI)
    r, p, a = np.meshgrid(radius, polar, azimuth, indexing="ij")
    return np.stack([r * np.sin(p) * np.cos(a), r * np.sin(p) * np.sin(a), -r * np.cos(p)], axis=-1)


@numba.njit(cache=True)
def _singular_part(x, y, z):
    r = math.sqrt(x * x + y * y + z * z)
    d = r + x
    p = (x, y, z)
    dd = (x / r + 1.0, y / r, z / r)
    gradient = np.empty(3)
    for i in range(3):
        gradient[i] = (2.0 if i == 2 else 0.0) / d - 2.0 * z * dd[i] / (d * d)
    hessian = np.empty(6)
    pairs = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))
    for k in range(6):
        i, j = pairs[k]
        d_ij = ((1.0 if i == j else 0.0) - p[i] * p[j] / (r * r)) / r
        h = -2.0 * z * d_ij / (d * d) + 4.0 * z * dd[i] * dd[j] / (d * d * d)
        if i == 2:
            h -= 2.0 * dd[j] / (d * d)
        if j == 2:
            h -= 2.0 * dd[i] / (d * d)
        hessian[k] = h
    return -2.0 + 2.0 * z / d, gradient, hessian


@numba.njit(cache=True, parallel=True)
def _remainders(points):
    """F = N - l0, R grad F and R^2 hess F at scaled points (x >= 0), from the reference quadrature."""
    n = points.shape[0]
    out = np.empty((n, N_COMPONENTS))
    for i in numba.prange(n):
        x, y, z = points[i, 0], points[i, 1], points[i, 2]
        reference = np.zeros(10)
        wave_part(x, y, z, 1.0, 2, reference)
        value, gradient, hessian = _singular_part(x, y, z)
        r = math.sqrt(x * x + y * y + z * z)
        out[i, 0] = -reference[0] - value
        for c in range(3):
            out[i, 1 + c] = r * (-reference[1 + c] - gradient[c])
        for c in range(6):
            out[i, 4 + c] = r * r * (-reference[4 + c] - hessian[c])
    return out


@numba.njit(cache=True)
def _chebyshev_basis(u, count, out):
    """T_0(u) ... T_{count-1}(u) into out."""
    out[0] = 1.0
    if count > 1:
        out[1] = u
    for n in range(2, count):
        out[n] = 2.0 * u * out[n - 1] - out[n - 2]


@numba.njit(cache=True, fastmath=True)
def _contract(table, t_r, t_t, t_a, n_out, out):
    """out[c] = sum_ijk table[i, j, c, k] T_i(u_r) T_j(u_t) T_k(u_a) for c < n_out.

    Each (R, theta) node's psi sums run over contiguous coefficients, one independent sum per component, so
    that the processor vectorises them and overlaps their latencies; only the components asked for are read
    (the value and gradient, n_out <= 4, or all ten for the doublet panels' Hessian).
    """
    n_r, n_t, n_a = table.shape[0], table.shape[1], table.shape[3]
    for c in range(n_out):
        out[c] = 0.0
    for i in range(n_r):
        for j in range(n_t):
            w = t_r[i] * t_t[j]
            for c in range(n_out):
                partial = 0.0
                for k in range(n_a):
                    partial += t_a[k] * table[i, j, c, k]
                out[c] += w * partial


@numba.njit(cache=True, fastmath=True)
def near_field(x, y, z, order, kinds, bounds, coefficients, out):
    """N and its derivatives at scaled (x, y, z), z < 0, from the tables; False below the first zone.

    ``out`` (10,) receives N, dN/d(x, y, z) and d2N/d(xx, yy, zz, xy, xz, yz), up to ``order``.
    """
    ax, ay = abs(x), abs(y)
    r = math.sqrt(ax * ax + ay * ay + z * z)
    n_zones = kinds.shape[0]
    far = math.exp(bounds[n_zones - 2, 1])
    if r < math.exp(bounds[0, 0]):
        return False
    if r >= far:
        zone = n_zones - 1
        variable = far / r
    else:
        variable = math.log(r)
        zone = 0
        while zone < n_zones - 2 and variable > bounds[zone, 1]:
            zone += 1
    low, high = bounds[zone, 0], bounds[zone, 1]
    u_r = (2.0 * variable - low - high) / (high - low)
    u_t = 4.0 * math.acos(min(-z / r, 1.0)) / math.pi - 1.0
    u_a = 4.0 * math.atan2(ay, ax) / math.pi - 1.0
    n_r, n_t, n_a = coefficients.shape[1], coefficients.shape[2], coefficients.shape[4]
    t_r = np.empty(_MOST_POINTS)
    t_t = np.empty(_MOST_POINTS)
    t_a = np.empty(_MOST_POINTS)
    _chebyshev_basis(u_r, n_r, t_r)
    _chebyshev_basis(u_t, n_t, t_t)
    _chebyshev_basis(u_a, n_a, t_a)
    _contract(coefficients[zone], t_r, t_t, t_a, 1 if order == 0 else (4 if order == 1 else N_COMPONENTS), out)
    value, gradient, hessian = _singular_part(ax, ay, z)
    out[0] += value
    if order >= 1:
        sx = 1.0 if x >= 0.0 else -1.0
        sy = 1.0 if y >= 0.0 else -1.0
        for c in range(3):
            out[1 + c] = out[1 + c] / r + gradient[c]
        out[1] *= sx
        out[2] *= sy
        if order >= 2:
            for c in range(6):
                out[4 + c] = out[4 + c] / (r * r) + hessian[c]
            out[7] *= sx * sy
            out[8] *= sx
            out[9] *= sy
    return True


def build_tables(settings: TableSettings) -> NearFieldTables:
    """Tabulate the near field from the reference quadrature (a few seconds per zone on one core)."""
    kinds, bounds = _zones(settings)
    far = settings.zone_edges[-1]
    shape = tuple(settings.degrees)
    coefficients = np.empty((len(kinds), *shape, N_COMPONENTS))
    for zone, (kind, (low, high)) in enumerate(zip(kinds, bounds, strict=True)):
        points = zone_points(int(kind), float(low), float(high), far, settings)
        values = _remainders(np.ascontiguousarray(points.reshape(-1, 3))).reshape(*shape, N_COMPONENTS)
        coefficients[zone] = chebyshev_coefficients(values, (0, 1, 2))
    return NearFieldTables(settings, kinds, bounds, np.ascontiguousarray(np.moveaxis(coefficients, 4, 3)))


WAVE_DECAY_RANGE = 18.0
"""-Re h beyond which the wave term's integrand, below exp(-18) = 1.5e-8, is dropped: at exp(-16) the error
map's free-surface band at 6 m/s exceeds 1e-4 of the local scale, at exp(-23) a solve costs a third more."""

_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(8)
_PHASE_PER_PANEL = 4.0 * math.pi
_WIDEST_WAVE_PANEL = 3.0
_DECAY_PER_PANEL = 8.0
_LIFT_AT_ZERO = 0.5
"""Largest height of the contour over the real axis at t = 0 (the branch points of sqrt(1 + t^2) are at +-i)."""
_LIFT_SLOPE = 0.5
"""Asymptotic slope of the contour: the integrand decays in the sector it sweeps for slopes up to 1."""
_LIFT_PHASE_RATE = 4.0
"""Phase rate g' over which the contour turns from the real axis to its full height: the slower the turn, the
wider the panels where it turns (4 rather than 1: a quarter fewer nodes, the same values to 4e-6)."""


@numba.njit(cache=True, fastmath=True)
def _contour(tau, x, y):
    """Point t = tau + i delta(tau) of the deformed contour, dt/dtau, and the real phase rate g' and g''.

    delta = tanh(g'(tau) / g1) sqrt(d0^2 + (s tau)^2) lifts the contour towards where exp(i g) decays: on the
    side of the real axis given by the sign of g', by up to d0 at tau = 0 and with slope s far away; it
    vanishes at the stationary points of g, which the contour keeps.
    """
    s2 = 1.0 + tau * tau
    root = math.sqrt(s2)
    numerator = x * tau + y * (2.0 * tau * tau + 1.0)
    rate = numerator / root
    curvature = ((x + 4.0 * y * tau) * s2 - numerator * tau) / (s2 * root)
    height = math.sqrt(_LIFT_AT_ZERO**2 + (_LIFT_SLOPE * tau) ** 2)
    turn = math.tanh(rate / _LIFT_PHASE_RATE)
    delta = turn * height
    slope = (1.0 - turn * turn) * curvature / _LIFT_PHASE_RATE * height + turn * _LIFT_SLOPE**2 * tau / height
    return complex(tau, delta), complex(1.0, slope), rate, curvature


@numba.njit(cache=True, fastmath=True, inline="always")
def _root(w):
    """Principal sqrt of w with Re w > 0 (1 + t^2 along the contour), by real arithmetic: no branch cut is near."""
    modulus = math.sqrt(w.real * w.real + w.imag * w.imag)
    real = math.sqrt(0.5 * (modulus + w.real))
    return complex(real, 0.5 * w.imag / real)


@numba.njit(cache=True, fastmath=True)
def _exponent(t, x, y, z):
    """h(t) = z (1 + t^2) + i (x + y t) sqrt(1 + t^2), its derivative, and sqrt(1 + t^2)."""
    s2 = 1.0 + t * t
    s = _root(s2)
    h = z * s2 + 1j * (x + y * t) * s
    dh = 2.0 * z * t + 1j * (y * s + (x + y * t) * t / s)
    return h, dh, s


@numba.njit(cache=True, fastmath=True)
def _panel_state(tau, x, y, z):
    """Panel width at tau (4 pi of the integrand's phase, e^8 of its modulus, at most 3), Re h and Re dh/dtau."""
    t, dt, phase_rate, curvature = _contour(tau, x, y)
    value, dh, _ = _exponent(t, x, y, z)
    rate = dh * dt
    width = _WIDEST_WAVE_PANEL
    if abs(phase_rate) < 4.0 * _LIFT_PHASE_RATE and curvature != 0.0:
        # where the contour turns, over a change of g' of about the turning scale
        width = min(width, 0.5 * _LIFT_PHASE_RATE / abs(curvature))
    if rate.imag != 0.0:
        width = min(width, _PHASE_PER_PANEL / abs(rate.imag))
    if rate.real != 0.0:
        width = min(width, _DECAY_PER_PANEL / abs(rate.real))
    return width, value.real, rate.real


@numba.njit(cache=True, fastmath=True)
def _add_panel(low, high, x, y, z, order, acc):
    """8-point Gauss-Legendre panel of exp(h) and its derivative factors along the contour.

    The value and gradient are summed in local accumulators (exp(h) times 1, s, t s and s^2, with
    s = sqrt(1 + t^2)), the factors i of d/dx and d/dy applied once per panel.
    """
    half = 0.5 * (high - low)
    middle = low + half
    a0 = a1 = a2 = a3 = 0j
    for q in range(_GAUSS_NODES.shape[0]):
        t, dt, _, _ = _contour(middle + half * _GAUSS_NODES[q], x, y)
        s2 = 1.0 + t * t
        s = _root(s2)
        f = half * _GAUSS_WEIGHTS[q] * cmath.exp(z * s2 + 1j * (x + y * t) * s) * dt
        a0 += f
        if order >= 1:
            g = s * f
            a1 += g
            a2 += t * g
            a3 += s2 * f
            if order >= 2:
                acc[4] -= s2 * f
                acc[5] -= t * t * s2 * f
                acc[6] += s2 * s2 * f
                acc[7] -= t * s2 * f
                acc[8] += 1j * s2 * g
                acc[9] += 1j * t * s2 * g
    acc[0] += a0
    acc[1] += 1j * a1
    acc[2] += 1j * a2
    acc[3] += a3
    return _GAUSS_NODES.shape[0]


@numba.njit(cache=True, fastmath=True)
def _march(start, end, x, y, z, order, acc):
    """Panels from start towards end (either direction), stopping once Re h < -WAVE_DECAY_RANGE and falling.

    A panel is as wide as the narrowest of the widths at its start, middle and end (:func:`_panel_state`);
    the state at its end, the next panel's start, serves both the next width and the stopping test.
    """
    count = 0
    tau = start
    direction = 1.0 if end >= start else -1.0
    width, _, _ = _panel_state(tau, x, y, z)
    while direction * (end - tau) > 0.0:
        first = min(width, direction * (end - tau))
        middle_width, _, _ = _panel_state(tau + 0.5 * direction * first, x, y, z)
        end_width, value, slope = _panel_state(tau + direction * first, x, y, z)
        step = min(first, middle_width, end_width)
        if step < first:
            end_width, value, slope = _panel_state(tau + direction * step, x, y, z)
        following = tau + direction * step
        low, high = (tau, following) if direction > 0.0 else (following, tau)
        count += _add_panel(low, high, x, y, z, order, acc)
        tau = following
        width = end_width
        if value < -WAVE_DECAY_RANGE and direction * slope < 0.0:
            break
    return count


@numba.njit(cache=True, fastmath=True)
def wave_term(x, y, z, order, out):
    """W of Eq. (1) and its derivatives at scaled x < 0, y >= 0, z < 0, on a deformed contour.

    W = 4 Im int exp(h(t)) dt over the real line, h = z (1 + t^2) + i g(t), moved to the contour of
    :func:`_contour`, along which exp(i g) decays away from the stationary points of g: the integrand is
    summed by 8-point Gauss-Legendre panels from the stationary points outwards until it falls below
    exp(-18). ``out`` (10,) receives W, dW/d(x, y, z) and d2W/d(xx, yy, zz, xy, xz, yz) up to ``order``;
    returns the number of integrand evaluations.
    """
    acc = np.zeros(10, dtype=np.complex128)
    # the contour's modulus is below exp(z (1 + tau^2 (1 - slope^2) - d0^2)): beyond, nothing is left
    end = math.sqrt(max((WAVE_DECAY_RANGE / -z - 1.0 + _LIFT_AT_ZERO**2) / (1.0 - _LIFT_SLOPE**2), 0.0))
    # the modulus peaks at tau = 0 (the Gaussian) and at the stationary points of g (both at tau > 0 for y > 0,
    # real inside the Kelvin wedge x^2 > 8 y^2, else the point of slowest phase): march from each peak
    # outwards, meeting halfway between neighbours, until the integrand is negligible
    seeds = np.zeros(3)
    n_seeds = 1
    if y > 0.0:
        centre = -x / (4.0 * y)
        spread = math.sqrt(max(x * x - 8.0 * y * y, 0.0)) / (4.0 * y)
        for point in (centre - spread, centre + spread):
            if 0.0 < point < end and point > seeds[n_seeds - 1]:
                seeds[n_seeds] = point
                n_seeds += 1
    count = _march(seeds[0], -end, x, y, z, order, acc)
    for k in range(n_seeds - 1):
        middle = 0.5 * (seeds[k] + seeds[k + 1])
        count += _march(seeds[k], middle, x, y, z, order, acc)
        count += _march(seeds[k + 1], middle, x, y, z, order, acc)
    count += _march(seeds[n_seeds - 1], end, x, y, z, order, acc)
    n_out = 1 if order == 0 else (4 if order == 1 else 10)
    for c in range(n_out):
        out[c] = 4.0 * acc[c].imag
    return count


@numba.njit(cache=True)
def fast_wave_part(x, y, z, k0, order, out, kinds, bounds, coefficients):
    """G_w and its derivatives at X, Y, Z < 0 [m] from the tables and the wave integral (1).

    Same arguments, units and result as :func:`boatsim.hydro.kelvin.wave_part`, plus the tables'
    ``kinds``, ``bounds`` and ``coefficients`` (:class:`NearFieldTables`); below the tables' first zone
    (k0 r1 < its first edge) the reference quadrature answers. Returns the number of wave-integrand
    evaluations plus one for the tables.
    """
    xs, ys, zs = k0 * x, k0 * y, k0 * z
    near = np.zeros(10)
    if not near_field(xs, ys, zs, order, kinds, bounds, coefficients, near):
        return wave_part(x, y, z, k0, order, out)
    count = 1
    if xs < 0.0:
        wave = np.zeros(10)
        count += wave_term(xs, abs(ys), zs, order, wave)
        sy = 1.0 if ys >= 0.0 else -1.0
        wave[2] *= sy
        wave[7] *= sy
        wave[9] *= sy
        for c in range(10):
            near[c] += wave[c]
    n_out = 1 if order == 0 else (4 if order == 1 else 10)
    for c in range(n_out):
        scale = -k0 if c == 0 else (-k0 * k0 if c < 4 else -k0 * k0 * k0)
        out[c] = scale * near[c]
    return count


@numba.njit(cache=True, parallel=True)
def fast_wave_part_many(points, k0, order, kinds, bounds, coefficients):
    """:func:`fast_wave_part` for many (X, Y, Z) rows, in parallel; returns values (n, 10) and costs (n,)."""
    n = points.shape[0]
    values = np.zeros((n, 10))
    costs = np.zeros(n, dtype=np.int64)
    for i in numba.prange(n):
        out = np.zeros(10)
        costs[i] = fast_wave_part(points[i, 0], points[i, 1], points[i, 2], k0, order, out, kinds, bounds, coefficients)
        values[i] = out
    return values, costs


# --------------------------------------------------------------------------------------------- disk cache
def default_table_directory() -> Path:
    """``$BOATSIM_CACHE/kelvin``, else ``$XDG_CACHE_HOME/boatsim/kelvin``, else ``~/.cache/boatsim/kelvin``."""
    if "BOATSIM_CACHE" in os.environ:
        root = Path(os.environ["BOATSIM_CACHE"])
    else:
        root = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "boatsim"
    return root / "kelvin"


_LOADED: dict[tuple[TableSettings, str], NearFieldTables] = {}


def near_field_tables(
    settings: TableSettings | None = None, directory: str | os.PathLike | None = None
) -> NearFieldTables:
    """The near-field tables of ``settings``: from memory, from the disk cache, or built and cached there.

    Parameters
    ----------
    settings : TableSettings, optional
        Zones and degrees; default :class:`TableSettings`.
    directory : path-like, optional
        Cache directory; default :func:`default_table_directory`.

    Returns
    -------
    NearFieldTables

    Raises
    ------
    CacheError
        If the cached file cannot be read or carries another key.
    """
    settings = TableSettings() if settings is None else settings
    directory = default_table_directory() if directory is None else Path(directory)
    memory_key = (settings, str(directory))
    if memory_key in _LOADED:
        return _LOADED[memory_key]
    key = settings.key()
    path = directory / f"near_field_{key[:16]}.npz"
    if path.exists():
        try:
            with np.load(path) as data:
                stored_key = str(data["key"])
                kinds, bounds, coefficients = data["kinds"], data["bounds"], data["coefficients"]
        except (OSError, ValueError, KeyError) as error:
            raise CacheError(
                f"Kelvin table file {str(path)!r} is unreadable ({error}); delete it to rebuild"
            ) from error
        if stored_key != key:
            raise CacheError(f"Kelvin table file {str(path)!r} does not carry the key {key[:16]}...; delete it")
        tables = NearFieldTables(settings, kinds, bounds, np.ascontiguousarray(np.moveaxis(coefficients, 1, 3)))
    else:
        print(
            f"boatsim: building the Kelvin near-field tables once (about a minute), cached in {path}",
            file=sys.stderr,
        )
        tables = build_tables(settings)
        directory.mkdir(parents=True, exist_ok=True)
        on_disk = np.moveaxis(tables.coefficients, 3, 1)
        buffer = _npz_bytes(key=np.array(key), kinds=tables.kinds, bounds=tables.bounds, coefficients=on_disk)
        write_bytes_atomically(path, buffer)
    _LOADED[memory_key] = tables
    return tables


def _npz_bytes(**arrays: np.ndarray) -> bytes:
    stream = io.BytesIO()
    np.savez(stream, **arrays)
    return stream.getvalue()
