"""Michell's thin-ship wave resistance, from offsets or from a hull mesh.

A thin hull with half-breadth y = f(x, z) >= 0 on its wetted profile (x along the course, z <= 0 below the
still-water plane) moving at speed U in deep water makes the wave resistance (Michell 1898; Wehausen 1973,
Eq. 3.13; Tuck 1989, Eq. 1)

    R = (4 rho g^2 / (pi U^2)) int_1^inf |F(lambda)|^2 lambda^2 / sqrt(lambda^2 - 1) d lambda,
    F(lambda) = int int f_x(x, z) exp(k0 lambda^2 z) exp(i k0 lambda x) dx dz,     k0 = g / U^2.

lambda = sec(theta) labels the plane wave travelling at angle theta to the course: its wavenumber is
k0 lambda^2 and its component along the course k0 lambda. In water of finite depth (a rowing course) the
same far-field argument gives Sretensky's form, see :meth:`MichellHull.resistance`. Michell's integral is
the far-field (Kochin function) wave resistance of the centre-plane source distribution -2 U f_x; the
Neumann-Kelvin panel method of :mod:`boatsim.hydro.neumann_kelvin` reduces to it as the beam shrinks.

Discretisation
--------------
The offsets are given on a rectangular grid of stations x_0 < ... < x_m and waterlines z_0 < ... < z_n = 0
and interpolated bilinearly (linear in x between stations, linear in z between waterlines). For this
interpolant the double integral F is evaluated *exactly*: along x the slope f_x is constant on each station
interval and int exp(i k x) dx over it is a sinc; along z the hat functions are integrated against
exp(K z) in closed form. So F(lambda) = w(K)^T S e(k), with S the (n+1) x m matrix of slopes times
interval widths and w, e the weight vectors: the hull enters only through S, computed once by
:class:`MichellHull`, and each speed costs one matrix product per batch of lambda nodes. The error is then
that of the bilinear offsets, second order in the grid spacing.

The lambda integral is taken in t with lambda = cosh t, which removes the inverse square root at lambda = 1
(the integrand becomes |F|^2 cosh^2 t dt). The oscillation exp(i k0 x cosh t) is resolved by Gauss-Legendre
panels, each covering at most pi of phase over the hull length, up to lambda_max: beyond it the remaining
diverging waves are shorter than 2 pi / (k0 lambda_max^2) and the tail decays like lambda^-4 in t-measure.

References
----------
.. [1] J. H. Michell (1898), "The wave resistance of a ship", Phil. Mag. (5) 45, 106-123.
.. [2] J. V. Wehausen (1973), "The wave resistance of ships", Adv. Appl. Mech. 13, 93-245, Eq. (3.13).
.. [3] E. O. Tuck (1989), "The wave resistance formula of J.H. Michell (1898) and its significance to recent
   research in ship hydrodynamics", J. Austral. Math. Soc. Ser. B 30, 365-377.
.. [4] Roux et al. (2004), "Sailing boat performance prediction", section 2: the linearised steady
   wave-resistance problem (Eq. 1) of which Michell's integral is the thin-body limit.
.. [5] docs/hydrostatics-and-resistance.md, Eqs. (17)-(22); docs/neumann-kelvin.md, Section 7 (the thin-hull
   limit).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numba
import numpy as np
import xarray as xr

from boatsim import __version__
from boatsim.errors import InputError, require_positive, require_range
from boatsim.geometry.clipping import wetted_triangles
from boatsim.geometry.frames import rotation_y
from boatsim.geometry.mesh import HullMesh
from boatsim.water import Water

DEFAULT_STATIONS = 201
"""Stations sampled along a mesh by :meth:`MichellHull.from_mesh`."""

DEFAULT_WATERLINES = 41
"""Waterlines sampled over a mesh's draft by :meth:`MichellHull.from_mesh`."""

DEFAULT_LAMBDA_MAX = 40.0
"""Upper limit of the lambda = sec(theta) integral; the truncated tail is below 1e-4 of R (tests)."""

_GAUSS_ORDER = 8
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(_GAUSS_ORDER)
_BATCH = 4096
_SERIES_LIMIT = 1e-2


# --------------------------------------------------------------------------------------------- z weights
def _hat_weights(z: np.ndarray, k: np.ndarray, shift: np.ndarray | None = None) -> np.ndarray:
    """Exact integrals of the waterline hat functions against exp(k z + shift), shape (len(k), len(z)).

    On an interval [a, b] of height h and u = k h the rising hat (z - a)/h integrates to
    exp(k a + shift) h (e^u (u - 1) + 1) / u^2 and the falling hat (b - z)/h to
    exp(k a + shift) h (e^u - 1 - u) / u^2; where |u| is small these are summed as Taylor series, because the
    closed forms cancel. ``k`` may be negative (the bottom image in finite depth); the exponents stay <= 0
    for the uses in this module, so nothing overflows.
    """
    k = np.ascontiguousarray(k, dtype=float)
    shift = np.zeros_like(k) if shift is None else np.ascontiguousarray(np.broadcast_to(shift, k.shape), dtype=float)
    return _hat_weights_compiled(np.ascontiguousarray(z, dtype=float), k, shift)


@numba.njit(cache=True, parallel=True)
def _hat_weights_compiled(z: np.ndarray, k: np.ndarray, shift: np.ndarray) -> np.ndarray:
    """:func:`_hat_weights` over the wavenumbers in parallel: one exponential per node and waterline."""
    n_z = z.shape[0]
    weights = np.zeros((k.shape[0], n_z))
    for m in numba.prange(k.shape[0]):
        km = k[m]
        at_a = math.exp(km * z[0] + shift[m])
        for i in range(n_z - 1):
            h = z[i + 1] - z[i]
            u = km * h
            at_b = math.exp(km * z[i + 1] + shift[m])
            if abs(u) < _SERIES_LIMIT:
                rising = at_a * h * (0.5 + u * (1.0 / 3.0 + u * (1.0 / 8.0 + u * (1.0 / 30.0 + u / 144.0))))
                falling = at_a * h * (0.5 + u * (1.0 / 6.0 + u * (1.0 / 24.0 + u * (1.0 / 120.0 + u / 720.0))))
            else:
                rising = (at_b * (u - 1.0) + at_a) / (km * u)
                falling = (at_b - at_a * (1.0 + u)) / (km * u)
            weights[m, i + 1] += rising
            weights[m, i] += falling
            at_a = at_b
    return weights


def _depth_weights(z: np.ndarray, k: np.ndarray, depth: float) -> np.ndarray:
    """Hat-function integrals of cosh(k (z + H)) / cosh(k H), the finite-depth decay of a wave of number k.

    cosh(k (z + H)) / cosh(k H) = (exp(k z) + exp(-k (z + 2H))) / (1 + exp(-2 k H)); for H = inf it is
    exp(k z).
    """
    if not np.isfinite(depth):
        return _hat_weights(z, k)
    k = np.asarray(k, dtype=float)
    image = _hat_weights(z, -k, -2.0 * k * depth)
    return (_hat_weights(z, k) + image) / (1.0 + np.exp(-2.0 * k * depth))[:, None]


def _finite_depth_wavenumber(lam: np.ndarray, k0: float, depth: float) -> np.ndarray:
    """Root K of K = k0 lambda^2 tanh(K H) (steady waves at angle arcsec(lambda) in depth H) [1/m].

    Newton's method from K = k0 lambda^2: the function K - k0 lambda^2 tanh(K H) is convex and positive
    there, so the iterates decrease monotonically to the root.
    """
    scale = k0 * lam**2
    k = scale.copy()
    for _ in range(100):
        tanh = np.tanh(k * depth)
        step = (k - scale * tanh) / (1.0 - scale * depth * (1.0 - tanh**2))
        k = k - step
        if np.all(np.abs(step) <= 1e-14 * k):
            break
    return k


@numba.njit(cache=True, parallel=True)
def _station_sum(weights: np.ndarray, k_x: np.ndarray, middle: np.ndarray, half_width: np.ndarray) -> np.ndarray:
    """sum_i W_mi sinc(k_m h_i) exp(i k_m x_i) over station intervals (midpoint x_i, half-width h_i).

    The factor (1 / 2h) int exp(i k x) dx over an interval is exp(i k x_mid) sin(k h) / (k h). On a uniform
    grid the phase advances by the same rotation from one interval to the next, so it is updated by complex
    multiplication instead of an exponential per term.
    """
    n_nodes, n_intervals = weights.shape
    uniform = True
    for i in range(1, n_intervals):
        if abs(half_width[i] - half_width[0]) > 1e-12 * half_width[0]:
            uniform = False
            break
    out = np.empty(n_nodes, dtype=np.complex128)
    for m in numba.prange(n_nodes):
        k = k_x[m]
        total = 0.0 + 0.0j
        if uniform:
            kh = k * half_width[0]
            sinc = np.sin(kh) / kh if kh != 0.0 else 1.0
            step = np.exp(2j * kh)
            rotor = np.exp(1j * k * middle[0])
            for i in range(n_intervals):
                total += weights[m, i] * rotor
                rotor *= step
            total *= sinc
        else:
            for i in range(n_intervals):
                kh = k * half_width[i]
                sinc = np.sin(kh) / kh if kh != 0.0 else 1.0
                total += weights[m, i] * sinc * np.exp(1j * k * middle[i])
        out[m] = total
    return out


# --------------------------------------------------------------------------------------------- mesh sampling
@numba.njit(cache=True)
def _cast_rays(xz: np.ndarray, y: np.ndarray, x0: float, dx: float, nx: int, z0: float, dz: float, nz: int):
    """Extreme y of a triangle soup along the rays (x_i, ., z_j) of a uniform grid.

    Each triangle is projected on the x-z plane; the grid nodes inside its projection (edges included) get
    the triangle's y there by barycentric interpolation. Returns the largest and smallest y met per node
    (-inf/+inf where no triangle was met).
    """
    y_high = np.full((nz, nx), -np.inf)
    y_low = np.full((nz, nx), np.inf)
    for t in range(xz.shape[0]):
        ax, az = xz[t, 0, 0], xz[t, 0, 1]
        bx, bz = xz[t, 1, 0], xz[t, 1, 1]
        cx, cz = xz[t, 2, 0], xz[t, 2, 1]
        det = (bx - ax) * (cz - az) - (cx - ax) * (bz - az)
        scale = max(abs(bx - ax), abs(cx - ax), abs(bz - az), abs(cz - az))
        if abs(det) <= 1e-12 * scale * scale:
            continue
        tol = 1e-9
        i_lo = max(0, int(np.ceil((min(ax, bx, cx) - x0) / dx - tol)))
        i_hi = min(nx - 1, int(np.floor((max(ax, bx, cx) - x0) / dx + tol)))
        j_lo = max(0, int(np.ceil((min(az, bz, cz) - z0) / dz - tol)))
        j_hi = min(nz - 1, int(np.floor((max(az, bz, cz) - z0) / dz + tol)))
        for j in range(j_lo, j_hi + 1):
            pz = z0 + j * dz
            for i in range(i_lo, i_hi + 1):
                px = x0 + i * dx
                wb = ((px - ax) * (cz - az) - (cx - ax) * (pz - az)) / det
                wc = ((bx - ax) * (pz - az) - (px - ax) * (bz - az)) / det
                wa = 1.0 - wb - wc
                if wa < -tol or wb < -tol or wc < -tol:
                    continue
                value = wa * y[t, 0] + wb * y[t, 1] + wc * y[t, 2]
                if value > y_high[j, i]:
                    y_high[j, i] = value
                if value < y_low[j, i]:
                    y_low[j, i] = value
    return y_high, y_low


def placed_triangles(mesh: HullMesh, heave: float, pitch: float) -> np.ndarray:
    """Mesh triangles in the inertial frame for a hull-frame origin at height ``heave`` and ``pitch``.

    Parameters
    ----------
    mesh : HullMesh
        Hull in the hull frame.
    heave : float
        Height of the hull-frame origin above the still-water plane [m].
    pitch : float
        Pitch angle, bow down positive [rad].

    Returns
    -------
    ndarray, shape (m, 3, 3)
        Triangle vertices X = R_Y(pitch) x + (0, 0, heave) [m].
    """
    rotation = rotation_y(pitch)
    return mesh.triangles @ rotation.T + np.array([0.0, 0.0, heave])


def _triangle_area_sum(triangles: np.ndarray) -> float:
    edge1 = triangles[:, 1] - triangles[:, 0]
    edge2 = triangles[:, 2] - triangles[:, 0]
    return float(0.5 * np.linalg.norm(np.cross(edge1, edge2), axis=1).sum())


# --------------------------------------------------------------------------------------------- the hull
@dataclass(frozen=True, kw_only=True, eq=False)
class MichellHull:
    """A thin hull given by half-breadth offsets on a station x waterline grid.

    Parameters
    ----------
    x : ndarray, shape (m + 1,)
        Stations along the course, strictly increasing [m]; at least 2.
    z : ndarray, shape (n + 1,)
        Waterline heights, strictly increasing, ending at the still-water plane z = 0 [m]; at least 2.
    half_breadth : ndarray, shape (n + 1, m + 1)
        Offsets f(x_i, z_j) >= 0 [m], rows by waterline; zero outside the wetted profile.
    wetted_area : float, optional
        Wetted surface area S used for the wave-resistance coefficient [m^2]; default: the area of the
        bilinear offsets surface over the grid cells with at least one non-zero offset, both sides.
    name : str
        Label for reports.

    References
    ----------
    .. [1] Module references [1]-[3] (Michell's integral).
    """

    x: np.ndarray
    z: np.ndarray
    half_breadth: np.ndarray
    wetted_area: float | None = None
    name: str = "hull"

    def __post_init__(self) -> None:
        x = np.ascontiguousarray(self.x, dtype=float)
        z = np.ascontiguousarray(self.z, dtype=float)
        f = np.ascontiguousarray(self.half_breadth, dtype=float)
        if x.ndim != 1 or len(x) < 2 or not np.all(np.diff(x) > 0):
            raise InputError("michell.x", x.shape, "a strictly increasing 1-D array of at least 2 stations [m]")
        if z.ndim != 1 or len(z) < 2 or not np.all(np.diff(z) > 0) or z[-1] != 0.0:
            raise InputError(
                "michell.z", z.shape, "a strictly increasing 1-D array of at least 2 waterlines ending at 0 m"
            )
        if f.shape != (len(z), len(x)):
            raise InputError("michell.half_breadth", f.shape, f"an array of shape ({len(z)}, {len(x)})")
        if not np.all(np.isfinite(f)) or f.min() < 0.0:
            raise InputError("michell.half_breadth", "negative or non-finite offsets", "finite offsets >= 0 m")
        if self.wetted_area is not None:
            object.__setattr__(self, "wetted_area", require_positive("michell.wetted_area", self.wetted_area, "m^2"))
        for array in (x, z, f):
            array.setflags(write=False)
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "z", z)
        object.__setattr__(self, "half_breadth", f)

    # ----------------------------------------------------------------- construction from a mesh
    @classmethod
    def from_mesh(
        cls,
        mesh: HullMesh,
        *,
        heave: float = 0.0,
        pitch: float = 0.0,
        n_stations: int = DEFAULT_STATIONS,
        n_waterlines: int = DEFAULT_WATERLINES,
        name: str | None = None,
    ) -> MichellHull:
        """Sample a mesh's half-breadths on a uniform grid by casting rays across the centre plane.

        Parameters
        ----------
        mesh : HullMesh
            Hull surface in the hull frame.
        heave : float
            Height of the hull-frame origin above the still-water plane [m].
        pitch : float
            Pitch angle, bow down positive [rad].
        n_stations, n_waterlines : int
            Grid size over the wetted part's length and draft; at least 3 each.
        name : str, optional
            Label; default: the mesh name.

        Returns
        -------
        MichellHull
            Offsets f = (y_max - y_min) / 2 of the surface along each ray (the symmetric thickness, which
            for a hull symmetric about its centre plane is its half-breadth), and the exact wetted area of the
            mesh clipped at the still-water plane.
        """
        for field, value in (("n_stations", n_stations), ("n_waterlines", n_waterlines)):
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 3:
                raise InputError(field, value, "an integer >= 3")
        triangles = placed_triangles(mesh, heave, pitch)
        wet = wetted_triangles(triangles)
        if not len(wet):
            raise InputError("heave", heave, "a height at which part of the mesh is below the still-water plane")
        x_low, x_high = float(wet[..., 0].min()), float(wet[..., 0].max())
        z_low = float(wet[..., 2].min())
        if not z_low < 0.0:
            raise InputError("heave", heave, "a height at which the mesh has a draft > 0")
        x = np.linspace(x_low, x_high, n_stations)
        z = np.linspace(z_low, 0.0, n_waterlines)
        z[-1] = 0.0
        y_high, y_low = _cast_rays(
            np.ascontiguousarray(triangles[..., [0, 2]]),
            np.ascontiguousarray(triangles[..., 1]),
            x[0],
            x[1] - x[0],
            n_stations,
            z[0],
            z[1] - z[0],
            n_waterlines,
        )
        hit = np.isfinite(y_high)
        half_breadth = np.where(hit, 0.5 * (np.where(hit, y_high, 0.0) - np.where(hit, y_low, 0.0)), 0.0)
        return cls(
            x=x,
            z=z,
            half_breadth=np.maximum(half_breadth, 0.0),
            wetted_area=_triangle_area_sum(wet),
            name=mesh.name if name is None else name,
        )

    # ----------------------------------------------------------------- hull measures
    @property
    def length(self) -> float:
        """Extent of the offsets grid along the course [m]."""
        return float(self.x[-1] - self.x[0])

    @property
    def draft(self) -> float:
        """Depth of the offsets grid [m]."""
        return float(-self.z[0])

    @cached_property
    def displacement(self) -> float:
        """Displaced volume of the bilinear offsets, 2 int int f dx dz (trapezoidal rule, exact) [m^3]."""
        return float(2.0 * np.trapezoid(np.trapezoid(self.half_breadth, self.x, axis=1), self.z))

    @cached_property
    def reference_area(self) -> float:
        """Wetted area S for the wave-resistance coefficient [m^2] (see the ``wetted_area`` parameter)."""
        if self.wetted_area is not None:
            return float(self.wetted_area)
        f = self.half_breadth
        xx, zz = np.meshgrid(self.x, self.z)
        points = np.stack([xx, f, zz], axis=-1)
        a, b, c, d = points[:-1, :-1], points[:-1, 1:], points[1:, 1:], points[1:, :-1]
        areas = 0.5 * (
            np.linalg.norm(np.cross(b - a, c - a), axis=-1) + np.linalg.norm(np.cross(c - a, d - a), axis=-1)
        )
        occupied = (f[:-1, :-1] + f[:-1, 1:] + f[1:, 1:] + f[1:, :-1]) > 0.0
        return float(2.0 * areas[occupied].sum())

    @cached_property
    def _slope_matrix(self) -> np.ndarray:
        """S_ji = (f(x_i+1, z_j) - f(x_i, z_j)): slope times interval width, shape (n + 1, m)."""
        return np.diff(self.half_breadth, axis=1)

    @cached_property
    def _interval_midpoints(self) -> np.ndarray:
        return 0.5 * (self.x[:-1] + self.x[1:])

    @cached_property
    def _interval_half_widths(self) -> np.ndarray:
        return 0.5 * np.diff(self.x)

    # ----------------------------------------------------------------- the integral
    def amplitude(self, k_x: np.ndarray, k: np.ndarray, *, depth: float = np.inf) -> np.ndarray:
        """Michell's amplitude F = int int f_x D(z) exp(i k_x x) dx dz of the bilinear offsets.

        Parameters
        ----------
        k_x : ndarray
            Wavenumber component along the course [1/m].
        k : ndarray, same shape
            Wavenumber magnitude, > 0 [1/m].
        depth : float
            Water depth H [m]; the decay is D(z) = exp(k z) in deep water and cosh(k (z + H)) / cosh(k H)
            otherwise.

        Returns
        -------
        ndarray of complex
            F(k_x, k) [m^2], exact for the bilinear interpolant of the offsets.
        """
        k_x = np.asarray(k_x, dtype=float)
        k = np.asarray(k, dtype=float)
        shape = np.broadcast_shapes(k_x.shape, k.shape)
        k_x, k = np.broadcast_to(k_x, shape).ravel(), np.broadcast_to(k, shape).ravel()
        if np.any(k <= 0.0):
            raise InputError("k", "non-positive wavenumbers", "k > 0 1/m")
        out = np.empty(k.shape, dtype=complex)
        for start in range(0, len(k), _BATCH):
            part = slice(start, start + _BATCH)
            weights = np.ascontiguousarray(_depth_weights(self.z, k[part], depth) @ self._slope_matrix)
            out[part] = _station_sum(
                weights, np.ascontiguousarray(k_x[part]), self._interval_midpoints, self._interval_half_widths
            )
        return out.reshape(shape)

    def _lambda_nodes(self, k0: float, t_min: float, t_max: float) -> tuple[np.ndarray, np.ndarray]:
        """Gauss-Legendre nodes and weights in t (lambda = cosh t) on [t_min, t_max].

        Panels cover at most pi of the phase k0 L cosh t over the hull length L and at most 0.25 in t; the
        first panel is graded geometrically towards t_min, where the finite-depth integrand can be nearly
        singular close to the critical speed.
        """
        phase_scale = k0 * self.length / np.pi
        widest = 0.25

        def panel_count(t: np.ndarray) -> np.ndarray:
            return (t - t_min) / widest + phase_scale * (np.cosh(t) - np.cosh(t_min))

        total = float(panel_count(np.array(t_max)))
        n_panels = max(4, int(np.ceil(total)))
        fine = np.linspace(t_min, t_max, 64 * n_panels + 1)
        edges = np.interp(np.linspace(0.0, total, n_panels + 1), panel_count(fine), fine)
        graded = t_min + (edges[1] - t_min) * 0.25 ** np.arange(1, 9)
        edges = np.unique(np.concatenate([edges, graded]))
        half = 0.5 * np.diff(edges)
        middle = 0.5 * (edges[:-1] + edges[1:])
        t = (middle[:, None] + half[:, None] * _GAUSS_NODES[None, :]).ravel()
        w = (half[:, None] * _GAUSS_WEIGHTS[None, :]).ravel()
        return t, w

    def resistance(
        self, speed: float | np.ndarray, water: Water, *, lambda_max: float = DEFAULT_LAMBDA_MAX
    ) -> np.ndarray:
        """Michell wave resistance at one or many speeds, in deep or finite-depth water.

        Parameters
        ----------
        speed : float or ndarray
            Speed through the water [m/s]; the integral depends on |U| only (reversing the course gives the
            same resistance), and R = 0 at U = 0.
        water : Water
            Density, gravity and depth H; the hull must end above the bottom.
        lambda_max : float
            Upper limit of the lambda integral, > 1.

        Returns
        -------
        ndarray
            Wave resistance R >= 0 opposing the motion [N], shaped like ``speed``.

        Notes
        -----
        In depth H the wave at angle theta = arcsec(lambda) has the wavenumber K of K = k0 lambda^2 tanh(K H);
        only angles with k0 H lambda^2 > 1 carry waves (all of them below the critical speed U = sqrt(g H),
        only the diverging ones above it). The far-field (Lagally) argument that gives Michell's integral,
        repeated with the finite-depth Kelvin source whose wave part decays as cosh(K (z + H)) / cosh(K H),
        gives Sretensky's (1936) finite-depth form (Wehausen 1973, section 13)

            R = (4 rho U^2 / pi) int K k0 |F_H|^2 / (1 - lambda^2 k0 H sech^2(K H)) dt,   lambda = cosh t,

        with F_H the amplitude of :meth:`amplitude` at k_x = K / lambda. For H -> inf, K = k0 lambda^2 and
        this is the deep-water integral of the module docstring. Linear theory diverges at the critical
        speed itself.

        References
        ----------
        .. [1] Module references [1]-[3].
        .. [2] L. N. Sretensky (1936), "On the theory of wave resistance", Trudy TsAGI 319 (in Russian), as
           given by Wehausen (1973), section 13.
        """
        speeds = np.abs(np.asarray(speed, dtype=float))
        if not np.all(np.isfinite(speeds)):
            raise InputError("speed", speed, "finite speeds [m/s]")
        lambda_max = require_range("lambda_max", lambda_max, 1.0, 1e4, open_low=True)
        depth = float(water.depth)
        if np.isfinite(depth) and depth <= self.draft:
            raise InputError("water.depth", depth, f"> the hull draft {self.draft:g} m")
        result = np.zeros(speeds.shape)
        flat = result.reshape(-1)
        t_max = float(np.arccosh(lambda_max))
        for index, u in enumerate(speeds.reshape(-1)):
            if u == 0.0:
                continue
            k0 = water.gravity / u**2
            lambda_min = 1.0 if not np.isfinite(depth) else max(1.0, 1.0 / np.sqrt(k0 * depth))
            if lambda_min >= lambda_max:
                continue
            t, w = self._lambda_nodes(k0, float(np.arccosh(lambda_min)), t_max)
            lam = np.cosh(t)
            if np.isfinite(depth):
                k = _finite_depth_wavenumber(lam, k0, depth)
                decay = np.exp(-2.0 * k * depth)
                sech_squared = 4.0 * decay / (1.0 + decay) ** 2
                factor = k * k0 / (1.0 - lam**2 * k0 * depth * sech_squared)
            else:
                k = k0 * lam**2
                factor = k0**2 * lam**2
            amplitude = self.amplitude(k / lam, k, depth=depth)
            integral = float(np.sum(w * factor * np.abs(amplitude) ** 2))
            flat[index] = 4.0 * water.density * u**2 / np.pi * integral
        return result

    def coefficient(
        self, speed: float | np.ndarray, water: Water, *, lambda_max: float = DEFAULT_LAMBDA_MAX
    ) -> np.ndarray:
        """Wave-resistance coefficient C_w = R / (rho U^2 S / 2) on :attr:`reference_area`.

        Parameters
        ----------
        speed : float or ndarray
            Speed through the water, non-zero [m/s].
        water : Water
            Deep or finite-depth water.
        lambda_max : float
            See :meth:`resistance`.

        Returns
        -------
        ndarray
            C_w [-], shaped like ``speed``.
        """
        speeds = np.asarray(speed, dtype=float)
        if np.any(speeds == 0.0):
            raise InputError("speed", speed, "non-zero speeds for a coefficient")
        dynamic = 0.5 * water.density * speeds**2 * self.reference_area
        return self.resistance(speeds, water, lambda_max=lambda_max) / dynamic

    def curve(self, froude_numbers: np.ndarray, water: Water) -> xr.Dataset:
        """Wave resistance and C_w over Froude numbers Fn = U / sqrt(g L) on the grid length L.

        Parameters
        ----------
        froude_numbers : ndarray
            Froude numbers, > 0.
        water : Water
            Water (deep or of finite depth).

        Returns
        -------
        xarray.Dataset
            ``wave_resistance`` [N], ``wave_resistance_coefficient`` [-] and ``speed`` [m/s] on the
            coordinate ``froude_number``, with the hull's dimensions in ``attrs``.
        """
        froude = np.asarray(froude_numbers, dtype=float)
        if froude.ndim != 1 or np.any(froude <= 0.0) or not np.all(np.isfinite(froude)):
            raise InputError("froude_numbers", froude, "a 1-D array of finite Froude numbers > 0")
        speeds = froude * np.sqrt(water.gravity * self.length)
        resistance = self.resistance(speeds, water)
        coefficient = resistance / (0.5 * water.density * speeds**2 * self.reference_area)
        return xr.Dataset(
            {
                "wave_resistance": (
                    "froude_number",
                    resistance,
                    {"units": "N", "long_name": "Michell wave resistance"},
                ),
                "wave_resistance_coefficient": (
                    "froude_number",
                    coefficient,
                    {"units": "1", "long_name": "wave-resistance coefficient R / (rho U^2 S / 2)"},
                ),
                "speed": ("froude_number", speeds, {"units": "m/s", "long_name": "speed through the water"}),
            },
            coords={
                "froude_number": (
                    "froude_number",
                    froude,
                    {"units": "1", "long_name": "length Froude number U / sqrt(g L)"},
                )
            },
            attrs={
                "title": f"Michell wave resistance of {self.name}",
                "method": "Michell (1898) thin-ship integral, exact for bilinear offsets",
                "boatsim_version": __version__,
                "hull": self.name,
                "length_m": self.length,
                "draft_m": self.draft,
                "reference_area_m2": self.reference_area,
                "displacement_m3": self.displacement,
                "water_density_kg_m3": water.density,
                "water_depth_m": float(water.depth),
                "gravity_m_s2": water.gravity,
                "n_stations": len(self.x),
                "n_waterlines": len(self.z),
            },
        )


def michell_wave_resistance(
    hull: HullMesh | MichellHull,
    speed: float,
    water: Water,
    *,
    heave: float = 0.0,
    pitch: float = 0.0,
) -> float:
    """Michell wave resistance of a hull at one speed.

    Parameters
    ----------
    hull : HullMesh or MichellHull
        A mesh in the hull frame (sampled with :meth:`MichellHull.from_mesh` at the given attitude) or
        offsets. For many speeds, build the :class:`MichellHull` once and call its ``resistance``.
    speed : float
        Speed through the water [m/s].
    water : Water
        Deep or finite-depth water.
    heave, pitch : float
        Attitude of a mesh: height of the hull-frame origin above still water [m] and bow-down pitch [rad];
        ignored for offsets.

    Returns
    -------
    float
        Wave resistance [N].

    References
    ----------
    .. [1] Module references [1]-[3].
    """
    if isinstance(hull, HullMesh):
        hull = MichellHull.from_mesh(hull, heave=heave, pitch=pitch)
    return float(hull.resistance(speed, water))


def michell_wave_resistance_coefficient(
    hull: HullMesh | MichellHull,
    speed: float,
    water: Water,
    *,
    heave: float = 0.0,
    pitch: float = 0.0,
) -> float:
    """Michell wave-resistance coefficient R / (rho U^2 S / 2) on the hull's wetted area S.

    Parameters are those of :func:`michell_wave_resistance`; ``speed`` must be non-zero.
    """
    if isinstance(hull, HullMesh):
        hull = MichellHull.from_mesh(hull, heave=heave, pitch=pitch)
    return float(hull.coefficient(speed, water))
