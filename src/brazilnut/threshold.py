"""The apparent segregation threshold of an observation of finite length (Sec. V).

Sec. V (the paragraph after Fig. 4): Duran et al. "claim the experimental evidence of a
segregation size threshold at phi_c = 3.3, below which the intruder does not exhibit any
upwards motion"; they "reported to not have observed any upward motion after one hour".
The paper answers that its model is continuous in phi ("Our model's continuous aspect
doesn't allow for the existence of this threshold"), that measurements in this regime are
difficult, and that z(t) for phi = 2 "is very close to zero after one minute": the
threshold would be an artefact of how long one watches and how small a rise one can see.

This module turns that argument into a number. An experiment that watches for a time
t_obs and sees a rise only once it exceeds a detection height h reports as threshold the
smallest phi whose height z(t_obs; phi) of Eq. (z) (as implemented by
:func:`brazilnut.height`, with t0 phi -> t0 phi^{D-1}) reaches h:

    phi_app(t_obs, h) = min { phi >= 1 : z(t_obs; phi) >= h }.

phi is searched on [1, phi_max]: an intruder smaller than a grain is not an intruder. Two
outcomes are not a number in (1, phi_max]:

* ``bounded``: already phi = 1 reaches h. phi_app = 1 is then only an upper bound of what
  the model would call the threshold; that a grain-sized "intruder" rises visibly is itself
  a finding about the variant (in the model, phi = 1 has Delta T > 0 because Eq. (gammaI)
  carries n/V where Eq. (gammaF) carries n^2).
* not ``found``: no phi in [1, phi_max] reaches h; phi_app = nan.

Every function takes the keyword ``weight`` of :func:`brazilnut.height` ("omitted", as
printed, or "included": the intruder's weight and the Archimedes force of the fluid, README,
errata table, (Eqmov)). With the weight the model has a threshold of its own, whatever one
observes: :func:`weight_threshold`, phi_w, the smallest phi at which alpha Delta T(phi)
reaches 1 - nu, below which the intruder sinks.

Pure functions of a :class:`Scene` and arrays; no I/O.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np
from scipy.optimize import brentq

from ._checks import check_choice
from .motion import WEIGHTS, height, net_acceleration, relaxation_time, settling_velocity
from .scene import Scene


@dataclass(frozen=True)
class ApparentThreshold:
    """Result of :func:`apparent_threshold`; arrays of the broadcast shape of (t_obs, detection).

    phi : apparent threshold (1 where ``bounded``, nan where not ``found``).
    bounded : phi = 1 already reaches the detection height.
    found : some phi in [1, phi_max] reaches the detection height.
    """

    phi: np.ndarray
    bounded: np.ndarray
    found: np.ndarray


def _single_scene(scene: Scene, what: str) -> None:
    """The search varies phi only: every other field of the scene must be a scalar."""
    for f in fields(scene):
        if f.name not in ("D", "phi") and np.ndim(getattr(scene, f.name)) != 0:
            raise ValueError(f"{what}: scene.{f.name} must be a scalar (only phi is varied), "
                             f"got shape {np.shape(getattr(scene, f.name))}")


def _positive(name, x):
    x = np.asarray(x, dtype=float)
    bad = ~(np.isfinite(x) & (x > 0))
    if np.any(bad):
        first = float(x[bad][0]) if x.ndim else float(x)
        raise ValueError(f"{name} = {first!r} is outside the allowed range 0 < {name} < inf")
    return x


def apparent_threshold(scene: Scene, t_obs, detection, field: str = "linearised",
                       expansion: str = "printed", phi_max: float = 20.0,
                       n_scan: int = 256, weight: str = "omitted") -> ApparentThreshold:
    """Smallest phi >= 1 whose height z(t_obs; phi), Eq. (z), reaches ``detection`` (Sec. V).

    Parameters
    ----------
    scene : Scene
        Every field but phi (ignored; it is what is searched) must be a scalar.
    t_obs : array_like
        Observation time(s) [s], > 0.
    detection : array_like
        Detection height(s) [cm], > 0; broadcast against t_obs.
    field, expansion, weight : as in :func:`brazilnut.height`.
    phi_max : float
        Upper end of the search interval [1, phi_max].
    n_scan : int
        Number of log-spaced phi of the scan.

    Method and assumption
    ---------------------
    z(t; phi) is a smooth function of phi (closed forms in Bessel functions), but it is
    not monotonic on every interval: u_s grows with phi only up to a maximum (phi near
    16-20 at the Fig. 5 parameters) and falls beyond. So the search does not bisect
    [1, phi_max]. It evaluates z(t_obs; phi) on ``n_scan`` log-spaced phi in [1, phi_max]
    in one vectorised call, takes the first scan point with z >= detection, and solves
    z(t_obs; phi) = detection with ``scipy.optimize.brentq`` between it and the scan point
    before it (where z < detection, so the bracket changes sign). The result is the
    smallest phi provided z - detection does not cross zero twice between two
    neighbouring scan points below it (neighbours differ by the factor
    phi_max^{1/(n_scan-1)}, 1.2 % at the defaults), which holds wherever z is monotonic
    in phi on that scale; the tests check it against a dense direct evaluation of z.
    brentq's tolerance is xtol = 1e-13 phi, rtol = 4 eps.

    Returns
    -------
    ApparentThreshold with arrays of shape broadcast(t_obs, detection).
    """
    _single_scene(scene, "apparent_threshold")
    check_choice("weight", weight, WEIGHTS)
    t_obs = _positive("t_obs", t_obs)
    detection = _positive("detection", detection)
    if not (np.isfinite(phi_max) and phi_max > 1):
        raise ValueError(f"phi_max = {phi_max!r} is outside the allowed range 1 < phi_max < inf")
    if int(n_scan) < 2:
        raise ValueError(f"n_scan = {n_scan!r} is outside the allowed range n_scan >= 2")
    t_obs, detection = np.broadcast_arrays(t_obs, detection)
    shape = t_obs.shape
    t_flat, h_flat = t_obs.ravel(), detection.ravel()

    grid = np.geomspace(1.0, float(phi_max), int(n_scan))
    grid[0], grid[-1] = 1.0, float(phi_max)
    scan = replace(scene, phi=grid)
    z = np.asarray(height(scan, t_flat[:, None], field, expansion, weight))   # (points, n_scan)
    reached = z >= h_flat[:, None]

    phi = np.full(t_flat.shape, np.nan)
    bounded = reached[:, 0].copy()
    found = reached.any(axis=1)
    phi[bounded] = 1.0
    for i in np.flatnonzero(found & ~bounded):
        k = int(np.argmax(reached[i]))
        t_i, h_i = float(t_flat[i]), float(h_flat[i])

        def excess(p):
            return float(height(replace(scene, phi=p), t_i, field, expansion, weight)) - h_i

        lo, hi = grid[k - 1], grid[k]
        phi[i] = brentq(excess, lo, hi, xtol=1e-13 * lo, rtol=4 * np.finfo(float).eps)
    return ApparentThreshold(phi.reshape(shape), bounded.reshape(shape), found.reshape(shape))


def detection_time(scene: Scene, detection, field: str = "linearised", expansion: str = "printed",
                   weight: str = "omitted"):
    """Time [s] at which the intruder's height z(t), Eq. (z), first reaches ``detection`` [cm].

    z(t) = u_s tau_r F(t/tau_r), F(x) = x - 1 + e^{-x}, is strictly increasing in t for
    u_s > 0, and x^2/2 >= F(x) >= x - 1 bracket the root:
    sqrt(2 h tau_r / u_s) <= t <= h / u_s + tau_r; brentq solves it in that bracket.
    inf where u_s <= 0 (e = 1, or a sinking intruder with ``weight="included"``). Broadcasts
    over the scene's arrays and ``detection``.
    """
    h = _positive("detection", detection)
    u_s = np.asarray(settling_velocity(scene, field, expansion, weight), dtype=float)
    tau_r = np.asarray(relaxation_time(scene), dtype=float)
    shape = np.broadcast_shapes(u_s.shape, tau_r.shape, h.shape)
    u_s, tau_r, h = (np.broadcast_to(a, shape).ravel() for a in (u_s, tau_r, h))
    out = np.full(u_s.shape, np.inf)
    for i in np.flatnonzero(u_s > 0):
        one = replace(scene, **{f.name: np.broadcast_to(getattr(scene, f.name), shape).ravel()[i]
                                for f in fields(scene) if f.name != "D"})
        lo = np.sqrt(2.0 * h[i] * tau_r[i] / u_s[i])
        hi = h[i] / u_s[i] + tau_r[i]

        def excess(t):
            return float(height(one, t, field, expansion, weight)) - h[i]

        if excess(hi) <= 0.0:  # rounding at the upper bound: hi is the root to working precision
            out[i] = hi
            continue
        out[i] = brentq(excess, lo, hi, xtol=1e-14 * lo, rtol=4 * np.finfo(float).eps) if excess(lo) < 0 else lo
    out = out.reshape(shape)
    return out[()] if out.ndim == 0 else out


@dataclass(frozen=True)
class WeightThreshold:
    """Result of :func:`weight_threshold`, for one scene.

    phi : phi_w (phi_min where ``bounded``, nan where not ``found``).
    bounded : alpha Delta T >= 1 - nu already at phi_min: the intruder rises at every phi of
        the range, and phi_w <= phi_min is only a bound.
    found : some phi in [phi_min, phi_max] has alpha Delta T >= 1 - nu.
    """

    phi: float
    bounded: bool
    found: bool


def weight_threshold(scene: Scene, field: str = "linearised", expansion: str = "printed",
                     phi_min: float = 1.0, phi_max: float = 20.0, n_scan: int = 256) -> WeightThreshold:
    """phi_w: the smallest phi in [phi_min, phi_max] with alpha Delta T(phi) = 1 - nu (Sec. V, (Eqmov)).

    Where the model's intruder starts to rise once its weight and the fluid's Archimedes
    force count: u_s of :func:`brazilnut.settling_velocity` with ``weight="included"`` is
    (alpha Delta T - (1 - nu)) g tau_r, negative (sinking) below phi_w and positive above.
    nan where alpha Delta T stays below 1 - nu on the whole range (the intruder sinks at
    every phi asked), phi_min where it is above already there (``bounded``).

    Method: alpha Delta T(phi) is smooth but not monotonic (it peaks, near phi = 5-13 at the
    paper's scenes, and falls, so that a second root may follow). It is evaluated on
    ``n_scan`` log-spaced phi in one vectorised call; the first scan point with
    alpha Delta T >= 1 - nu and the one before it bracket the root, which
    ``scipy.optimize.brentq`` solves with xtol = 1e-13 phi, rtol = 4 eps. The smallest root is
    found provided alpha Delta T - (1 - nu) does not cross zero twice between neighbouring scan
    points below it (they differ by the factor (phi_max/phi_min)^{1/(n_scan-1)}, 1.2 % at the
    defaults). Every field of the scene but phi (ignored) must be a scalar.
    """
    _single_scene(scene, "weight_threshold")
    if not (np.isfinite(phi_min) and phi_min > 0):
        raise ValueError(f"phi_min = {phi_min!r} is outside the allowed range 0 < phi_min < inf")
    if not (np.isfinite(phi_max) and phi_max > phi_min):
        raise ValueError(f"phi_max = {phi_max!r} is outside the allowed range phi_min = {phi_min!r} < phi_max < inf")
    if int(n_scan) < 2:
        raise ValueError(f"n_scan = {n_scan!r} is outside the allowed range n_scan >= 2")
    grid = np.geomspace(float(phi_min), float(phi_max), int(n_scan))
    grid[0], grid[-1] = float(phi_min), float(phi_max)
    net = np.asarray(net_acceleration(replace(scene, phi=grid), field, expansion, "included"))
    rises = net >= 0
    if not rises.any():
        return WeightThreshold(float("nan"), False, False)
    k = int(np.argmax(rises))
    if k == 0:
        return WeightThreshold(float(phi_min), True, True)

    def net_at(p):
        return float(net_acceleration(replace(scene, phi=p), field, expansion, "included"))

    lo, hi = grid[k - 1], grid[k]
    return WeightThreshold(float(brentq(net_at, lo, hi, xtol=1e-13 * lo, rtol=4 * np.finfo(float).eps)), False, True)
