"""Numerical solvers that race and check the closed form (docs/methods.md); not used by the figures.

``method="bvp"``, ``"shooting"`` and ``"finite-difference"`` of
:func:`brazilnut.temperature_ratio`, :func:`brazilnut.temperature_difference` and
:func:`brazilnut.temperature_profiles`, plus :func:`height_ivp` for Eq. (Eqmov).
The closed form (``method="closed-form"``) is faster and more accurate everywhere;
these exist for the speed/accuracy chart, the stability map and the tests.

What is solved. Radial Eq. (ind) with the two regions of Fig. 1 (a): lambda_I on
0 < r <= r_I, lambda_F on r_I < r <= r0, value and flux continuous at r_I
(Eqs. (Bound1), (Bound2)), regular at r = 0, and the boundary value at r0; the
homogeneous case T2 is the same problem with lambda_F everywhere. Written as a
first-order system in a variable y and its flux q, in units of the boundary value:

- ``field="linearised"``: Eq. (eqw) in y = w / w0 (w = T^{1/2}), q = dy/dr,
      y' = q,               q' = -(D-1)/r q + lambda^2 y,        T = T0 y^2;
- ``field="exact"``: the ORIGINAL nonlinear Eq. (ec1) in y = T / T0 (no
  substitution U = T^{3/2}), q = y^{1/2} dy/dr (the flux over kappa0 T0^{3/2}),
      y' = q / y^{1/2},     q' = -(D-1)/r q + (xi/kappa0) y^{3/2}, T = T0 y,
  with xi/kappa0 = (2/3) lambda^2 for the exact decay rate of
  brazilnut.temperature.decay_rates (lambda^2 = 3 xi / (2 kappa0)).

Methods and where they fail (measured in figures/stability_map.*, pinned in
tests/methods/):

- ``"bvp"``: scipy.integrate.solve_bvp, both regions mapped to s in [0, 1]
  (4 unknown functions per problem, T1 and T2 solved together: 8), the
  regularity condition through solve_bvp's singular term S y / s, the unknown
  being log y (uniform relative accuracy, see _solve_bvp). Keywords
  ``tol`` (default 1e-8), ``max_nodes`` (default 20000). Fails (max_nodes)
  when lambda r0 is large: boundary layers of width 1/lambda.
- ``"shooting"``: scipy.integrate.solve_ivp from a small r_s (series of the
  regular solution) through r_I to r0, and a secant root finder
  (scipy.optimize.newton) on log y(0) so that y(r0) = 1. Keywords ``rtol``
  (default 1e-10), ``integrator`` (default "DOP853"), ``maxiter``. The shot
  grows like exp(lambda r): it overflows (blow-up) for lambda_F r0 beyond ~700.
- ``"finite-difference"``: second-order conservative finite differences on a
  uniform grid in each region (r_I on a node, the source split at that node),
  Newton's method with a sparse tridiagonal Jacobian (scipy.sparse). Keywords
  ``n`` (grid points, default 2000), ``maxiter``, ``tol``. Inaccurate once
  lambda h is not small (error ~ (lambda h)^2).

All three compute T1(0) and T2(0) separately, so Delta T = T1(0) - T2(0) taken
from them inherits their absolute error ~ tolerance * T2(0): near e = 1 it has
no correct digits left. Only the closed form avoids that difference.

Non-convergence raises :class:`brazilnut.errors.ConvergenceError` naming the
method, the scene and what to try; never a bare scipy message or a silent
wrong number.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import integrate, optimize, sparse
from scipy.sparse import linalg as splinalg

from ._checks import check_choice, scalar
from .errors import ConvergenceError
from .motion import alpha, check_time, relaxation_time
from .scene import SCENE_KEYS
from .temperature import FIELD_POWER, FIELDS, decay_rates, temperature_difference

METHODS = ("bvp", "shooting", "finite-difference")
OPTIONS = {
    "bvp": {"tol": 1e-8, "max_nodes": 20000},
    "shooting": {"rtol": 1e-10, "integrator": "DOP853", "maxiter": 20},
    "finite-difference": {"n": 2000, "maxiter": 30, "tol": 1e-12},
}
INTEGRATORS = ("RK45", "DOP853", "LSODA", "Radau", "BDF", "RK23")
_SCENE_FIELDS = tuple(key for key in SCENE_KEYS if key != "D")  # the array fields
_TINY = 1e-300  # keeps y^{1/2} defined while an iterate strays below zero


# --------------------------------------------------------------------------
# The system, shared by the three solvers
# --------------------------------------------------------------------------
class _Problem:
    """One scalar two-region problem: decay rates (lam_in, lam_out), radii, field."""

    def __init__(self, D, field, lam_in, lam_out, r_I, r0):
        self.D, self.field = D, field
        self.lam_in, self.lam_out, self.r_I, self.r0 = lam_in, lam_out, r_I, r0
        self.L = r0 - r_I
        # coefficient of the source term: lambda^2 (eqw) or xi/kappa0 = (2/3) lambda^2 (ec1)
        k = 1.0 if field == "linearised" else 2.0 / 3.0
        self.c_in, self.c_out = k * lam_in**2, k * lam_out**2
        self.linear = field == "linearised"

    # y' = q g(y), q' = -(D-1)/r q + c h(y)
    def g(self, y):
        return np.ones_like(y) if self.linear else 1.0 / np.sqrt(np.maximum(y, _TINY))

    def dg(self, y):
        return np.zeros_like(y) if self.linear else -0.5 * np.maximum(y, _TINY) ** -1.5

    def h(self, y):
        return y if self.linear else np.maximum(y, _TINY) ** 1.5

    def dh(self, y):
        return np.ones_like(y) if self.linear else 1.5 * np.sqrt(np.maximum(y, _TINY))

    def temperature(self, y):
        """T / T0 from the solver variable."""
        return y**2 if self.linear else y

    def series(self, r, lam, y0):
        """(y, q) of the solution regular at r = 0 with y(0) = y0, for small lam r."""
        D = self.D
        x = lam * r
        f = 1.0 + x**2 / (2 * D) + x**4 / (8 * D * (D + 2))
        df_dr = lam * (x / D + x**3 / (2 * D * (D + 2)))
        if self.linear:  # y = w = y0 f
            return y0 * f, y0 * df_dr
        # y = T = U^{2/3} with U = y0^{3/2} f; q = y^{1/2} y' = (2/3) U'
        return y0 * f ** (2.0 / 3.0), (2.0 / 3.0) * y0**1.5 * df_dr


# --------------------------------------------------------------------------
# Helpers: broadcasting, options, messages
# --------------------------------------------------------------------------
def _options(method, options):
    check_choice("method", method, METHODS)
    allowed = OPTIONS[method]
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise ValueError(f"method={method!r} takes the options {sorted(allowed)}, got {unknown}")
    opts = dict(allowed, **options)
    if method == "shooting":
        check_choice("integrator", opts["integrator"], INTEGRATORS)
        if not (0 < opts["rtol"] < 1):
            raise ValueError(f"rtol = {opts['rtol']!r} is outside the allowed range 0 < rtol < 1")
    if method == "bvp" and not (0 < opts["tol"] < 1):
        raise ValueError(f"tol = {opts['tol']!r} is outside the allowed range 0 < tol < 1")
    if method == "finite-difference" and not (int(opts["n"]) == opts["n"] and opts["n"] >= 5):
        raise ValueError(f"n = {opts['n']!r} is outside the allowed range: an integer n >= 5")
    return opts


def _describe(D, params):
    return "Scene(D=%d, %s)" % (D, ", ".join(f"{k}={float(v):.6g}" for k, v in params.items()))


def _fail(method, D, params, lam_r0, why, hint):
    raise ConvergenceError(
        f"method={method!r} did not converge for {_describe(D, params)} "
        f"(lambda_F r0 = {lam_r0:.4g}): {why}. Try {hint}, or method='closed-form', "
        f"which is exact to float64 everywhere.")


_HINTS = {
    "bvp": "a looser tol or a larger max_nodes",
    "shooting": "a looser rtol; for lambda_F r0 beyond ~700 shooting from the centre overflows",
    "finite-difference": "a different n or a larger maxiter",
}


def _each_scene(scene, field, *extra):
    """(shape, arrays): lam_I, lam_F, r_I, r0, the scene's fields and the extra arrays, broadcast."""
    check_choice("field", field, FIELDS)
    lam_I, lam_F = decay_rates(scene, field)
    arrays = np.broadcast_arrays(lam_I, lam_F, scene.r_I, scene.r0,
                                 *(getattr(scene, k) for k in _SCENE_FIELDS), *extra)
    shape = arrays[0].shape
    return shape, arrays


def _solve_element(method, D, field, lam_I, lam_F, r_I, r0, params, opts, cache):
    key = (float(lam_I), float(lam_F), float(r_I), float(r0))
    if key not in cache:
        solver = _SOLVERS[method]
        lam_r0 = float(lam_F * r0)
        try:
            with np.errstate(all="ignore"):
                cache[key] = solver(D, field, *key, opts)
        except _Failure as exc:
            _fail(method, D, params, lam_r0, str(exc), _HINTS[method])
    return cache[key]


class _Failure(Exception):
    """Internal: a solver's reason for giving up (turned into a ConvergenceError)."""


def _solve_each(scene, field, method, options, evaluate, *extra):
    """Solve every scene of the (broadcast) scene once and return T0 * evaluate(solution, *extra[idx])."""
    opts = _options(method, options)
    shape, arrays = _each_scene(scene, field, *extra)
    lam_I, lam_F, r_I, r0 = arrays[:4]
    n = len(_SCENE_FIELDS)
    scene_values = dict(zip(_SCENE_FIELDS, arrays[4:4 + n]))
    extra = arrays[4 + n:]
    T1, T2 = np.empty(shape), np.empty(shape)
    cache = {}
    for idx in np.ndindex(shape):
        params = {k: v[idx] for k, v in scene_values.items()}
        sol = _solve_element(method, scene.D, field, lam_I[idx], lam_F[idx], r_I[idx], r0[idx],
                             params, opts, cache)
        T1[idx], T2[idx] = evaluate(sol, *(float(a[idx]) for a in extra))
    T0 = scene_values["T0"]
    return scalar(T0 * T1), scalar(T0 * T2)


def centre_temperatures(scene, field="linearised", method="bvp", **options):
    """(T1(0), T2(0)) [erg] by a numerical solution of Eq. (ind) / (ec1) (see the module docstring)."""
    return _solve_each(scene, field, method, options, lambda sol: sol.centre)


def profiles(scene, r, field="linearised", method="bvp", **options):
    """(T1(r), T2(r)) [erg] for 0 <= r <= r0 by a numerical solution; r broadcasts against the scene."""
    return _solve_each(scene, field, method, options, lambda sol, rr: sol.at(rr), np.asarray(r, dtype=float))


class _Solution:
    """T/T0 of both problems: .centre = (T1(0), T2(0)) / T0 and .at(r) -> (T1(r), T2(r)) / T0."""

    def __init__(self, centre, at):
        self.centre, self._at = centre, at

    def at(self, r):
        return self._at(r)


def _check_finite_positive(values, what):
    """Refuse NaN, inf and negative values; an exact 0 is an honest underflow of a tiny T."""
    v = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(v)):
        raise _Failure(f"{what} is not finite (overflow or NaN)")
    if np.any(v < 0):
        raise _Failure(f"{what} is negative")


# --------------------------------------------------------------------------
# solve_bvp
# --------------------------------------------------------------------------
def _solve_bvp(D, field, lam_I, lam_F, r_I, r0, opts):
    """solve_bvp in the logarithm of the field, where the relative accuracy is uniform.

    With y = log(w / w0) (linearised) or y = log(T / T0) (exact), Eqs. (eqw) and
    (ec1) become the Riccati systems y' = p, p' = c - k p^2 - (D-1)/r p with
    (c, k) = (lambda^2, 1) and (xi/kappa0, 3/2): still the nonlinear (ec1), only
    written in log T. In T itself solve_bvp's tolerance is absolute for T << T0,
    and it reports success with the centre value wrong by orders of magnitude
    once T(0)/T0 is below ~tol (found while building the stability map).
    """
    probs = (_Problem(D, field, lam_I, lam_F, r_I, r0), _Problem(D, field, lam_F, lam_F, r_I, r0))
    kq = 1.0 if field == "linearised" else 1.5
    rI, L = r_I, r0 - r_I
    n = 8
    S = np.zeros((n, n))
    S[1, 1] = S[5, 5] = -(D - 1.0)  # regular singular term of the inner regions: -(D-1)/s P

    def fun(s, Y):
        dY = np.empty_like(Y)
        for k, pr in enumerate(probs):
            o = 4 * k
            Pi, Po = Y[o + 1], Y[o + 3]
            dY[o] = Pi
            dY[o + 1] = rI**2 * pr.c_in - kq * Pi**2
            dY[o + 2] = Po
            dY[o + 3] = L**2 * pr.c_out - kq * Po**2 - (D - 1.0) * L / (rI + L * s) * Po
        return dY

    def fun_jac(s, Y):
        J = np.zeros((n, n, s.size))
        for k in range(2):
            o = 4 * k
            J[o, o + 1] = 1.0
            J[o + 1, o + 1] = -2.0 * kq * Y[o + 1]
            J[o + 2, o + 3] = 1.0
            J[o + 3, o + 3] = -2.0 * kq * Y[o + 3] - (D - 1.0) * L / (rI + L * s)
        return J

    def bc(ya, yb):
        res = []
        for k in range(2):
            o = 4 * k
            res += [ya[o + 1],                            # regular at r = 0: flux 0
                    yb[o] - ya[o + 2],                    # (Bound1): value continuous at r_I
                    yb[o + 1] / rI - ya[o + 3] / L,       # (Bound2): flux continuous at r_I
                    yb[o + 2]]                            # T(r0) = T0
        return np.array(res)

    def bc_jac(ya, yb):
        Ja, Jb = np.zeros((n, n)), np.zeros((n, n))
        for k in range(2):
            o = 4 * k
            Ja[o, o + 1] = 1.0
            Jb[o + 1, o] = 1.0
            Ja[o + 1, o + 2] = -1.0
            Jb[o + 2, o + 1] = 1.0 / rI
            Ja[o + 2, o + 3] = -1.0 / L
            Jb[o + 3, o + 2] = 1.0
        return Ja, Jb

    s = np.linspace(0.0, 1.0, 11)
    # initial guess: p at the Riccati equilibrium sqrt(c/k) (rising from 0 at the centre),
    # y its integral from r0; a flat guess T = T0 makes solve_bvp fail from lambda r0 ~ 100
    Y0 = np.zeros((n, s.size))
    for k, pr in enumerate(probs):
        o = 4 * k
        p_in, p_out = math.sqrt(pr.c_in / kq), math.sqrt(pr.c_out / kq)
        Y0[o + 1] = rI * p_in * np.tanh(p_in * rI * s)
        Y0[o + 3] = L * p_out
        Y0[o + 2] = -L * p_out * (1 - s)
        Y0[o] = Y0[o + 2, 0] - rI * p_in * (1 - s)
    try:
        sol = integrate.solve_bvp(fun, bc, s, Y0, fun_jac=fun_jac, bc_jac=bc_jac, S=S,
                                  tol=opts["tol"], max_nodes=int(opts["max_nodes"]))
    except (ValueError, np.linalg.LinAlgError, FloatingPointError) as exc:
        raise _Failure(f"solve_bvp stopped ({type(exc).__name__})") from None
    if sol.status != 0:
        why = {1: f"the mesh needed more than max_nodes = {int(opts['max_nodes'])} nodes",
               2: "a singular Jacobian in the collocation system",
               3: "the boundary conditions were not satisfied to bc_tol"}.get(sol.status, sol.message)
        raise _Failure(why)
    if not np.all(np.isfinite(sol.y)):
        raise _Failure("the solution is not finite")
    power = 2.0 if field == "linearised" else 1.0  # T / T0 = exp(power y)

    def temperature(y):
        return np.exp(power * y)

    centre = (temperature(sol.y[0, 0]), temperature(sol.y[4, 0]))

    def at(r):
        if r <= rI:
            Y = sol.sol(r / rI)
            return temperature(Y[0]), temperature(Y[4])
        Y = sol.sol((r - rI) / L)
        return temperature(Y[2]), temperature(Y[6])

    return _Solution(centre, at)


# --------------------------------------------------------------------------
# shooting
# --------------------------------------------------------------------------
def _shoot_one(pr, y0, rtol, integrator, dense):
    """Integrate from the centre value y(0) = y0 to r0; return (y(r0), [dense pieces])."""
    r_s = 1e-3 * pr.r_I
    if pr.lam_in > 0:
        r_s = min(r_s, 1e-3 / pr.lam_in)
    state = np.array(pr.series(r_s, pr.lam_in, y0), dtype=float)
    pieces = []
    for (ra, rb, c) in ((r_s, pr.r_I, pr.c_in), (pr.r_I, pr.r0, pr.c_out)):
        D = pr.D

        def rhs(r, Y, c=c):
            y, q = Y
            return [q * pr.g(y), -(D - 1.0) / r * q + c * pr.h(y)]

        # relative control: the solution spans many decades, so atol is tied to its scale
        sol = integrate.solve_ivp(rhs, (ra, rb), state, method=integrator, rtol=rtol,
                                  atol=1e-6 * rtol * np.abs(state) + 1e-300,
                                  dense_output=dense)
        if sol.status != 0 or not np.all(np.isfinite(sol.y[:, -1])):
            raise _Failure(f"the shot from the centre blew up before r0 ({sol.message.rstrip('.')})")
        state = sol.y[:, -1]
        pieces.append(sol.sol)
    return state[0], (r_s, pieces)


def _shooting_problem(pr, opts, dense=False):
    """Secant iteration on x = log y(0) until log y(r0) = 0 (T(r0) = T0)."""
    rtol, integrator = float(opts["rtol"]), opts["integrator"]

    def F(x):
        y_end, _ = _shoot_one(pr, math.exp(x), rtol, integrator, False)
        if not (np.isfinite(y_end) and y_end > 0):
            raise _Failure("the shot from the centre gave a non-positive or non-finite boundary value")
        return math.log(y_end)

    x, info = optimize.newton(F, 0.0, x1=-1.0, tol=max(rtol, 1e-15), maxiter=int(opts["maxiter"]),
                              full_output=True, disp=False)
    if not info.converged or not np.isfinite(x):
        raise _Failure(f"the secant root finder on the centre value did not converge in {info.iterations} "
                       f"iterations ({info.flag})")
    y0 = math.exp(x)
    if not dense:
        return y0, None
    _, (r_s, pieces) = _shoot_one(pr, y0, rtol, integrator, True)
    return y0, (r_s, pieces)


def _solve_shooting(D, field, lam_I, lam_F, r_I, r0, opts):
    probs = (_Problem(D, field, lam_I, lam_F, r_I, r0), _Problem(D, field, lam_F, lam_F, r_I, r0))
    y0 = [_shooting_problem(pr, opts)[0] for pr in probs]
    centre = tuple(pr.temperature(y) for pr, y in zip(probs, y0))
    _check_finite_positive(centre, "the centre temperature")
    dense = {}

    def at(r):
        if not dense:
            for k, pr in enumerate(probs):
                dense[k] = _shooting_problem(pr, opts, dense=True)
        out = []
        for k, pr in enumerate(probs):
            y0k, (r_s, pieces) = dense[k]
            if r < r_s:
                y = pr.series(r, pr.lam_in, y0k)[0]
            elif r <= r_I:
                y = pieces[0](r)[0]
            else:
                y = pieces[1](r)[0]
            out.append(pr.temperature(y))
        return tuple(out)

    return _Solution(centre, at)


# --------------------------------------------------------------------------
# finite differences + Newton
# --------------------------------------------------------------------------
def _fd_grid(r_I, r0, n):
    n_int = n - 1
    n_in = min(max(2, int(round(n_int * r_I / r0))), n_int - 2)
    inner = np.linspace(0.0, r_I, n_in + 1)
    outer = np.linspace(r_I, r0, n_int - n_in + 1)
    return np.concatenate([inner, outer[1:]]), n_in


def _fd_problem(pr, r, n_in, opts):
    D = pr.D
    N = r.size
    h = np.diff(r)
    face = 0.5 * (r[:-1] + r[1:])
    A = face ** (D - 1)
    # cell volumes split at the node: left half [r_{j-1/2}, r_j], right half [r_j, r_{j+1/2}]
    edges = np.concatenate([[0.0], face, [r[-1]]])
    vol_left = (r**D - edges[:-1] ** D) / D
    vol_right = (edges[1:] ** D - r**D) / D
    c_left = np.where(np.arange(N) <= n_in, pr.c_in, pr.c_out)
    c_right = np.where(np.arange(N) < n_in, pr.c_in, pr.c_out)
    src = c_left * vol_left + c_right * vol_right

    def residual_and_jacobian(y):
        if pr.linear:
            k = np.ones(N - 1)
            dk_l = dk_r = np.zeros(N - 1)
        else:
            sq = np.sqrt(np.maximum(y, _TINY))
            k = 0.5 * (sq[:-1] + sq[1:])
            dk_l, dk_r = 0.25 / sq[:-1], 0.25 / sq[1:]
        dy = y[1:] - y[:-1]
        F = A * k * dy / h                                     # flux at faces j + 1/2
        dF_l = A / h * (-k + dy * dk_l)
        dF_r = A / h * (k + dy * dk_r)
        R = np.zeros(N)
        R[:-1] = -src[:-1] * pr.h(y[:-1])
        R[:-1] += F
        R[1:-1] -= F[:-1]
        R[-1] = y[-1] - 1.0
        diag = np.zeros(N)
        lower = np.zeros(N - 1)   # J[j, j-1]
        upper = np.zeros(N - 1)   # J[j, j+1]
        diag[:-1] = -src[:-1] * pr.dh(y[:-1]) + dF_l
        upper[:] = dF_r
        diag[1:-1] -= dF_r[:-1]
        lower[:-1] = -dF_l[:-1]
        diag[-1] = 1.0
        J = sparse.diags([lower, diag, upper], [-1, 0, 1], format="csc")
        return R, J

    def solve(J, rhs):
        # natural ordering = elimination from the centre outwards: the multipliers are all
        # positive (an M-matrix), so the solve is accurate componentwise even where
        # T(0)/T0 is far below 1e-16; a fill-reducing permutation loses that
        return splinalg.spsolve(J, rhs, permc_spec="NATURAL")

    rhs = np.zeros(N)
    rhs[-1] = 1.0
    if pr.linear:  # Eq. (eqw) is linear in w: one solve of J w = (0, ..., 0, 1)
        _, J = residual_and_jacobian(np.ones(N))
        y = solve(J, rhs)
        if not (np.all(np.isfinite(y)) and np.all(y >= 0)):
            raise _Failure("the linear finite-difference system gave a negative or non-finite w")
        return y
    # Eq. (ec1) is nonlinear in T. Start Newton from the same grid's solution of the
    # linear equation for U = T^{3/2} (lambda^2 = (3/2) xi/kappa0), a second-order guess:
    # a flat guess T = T0 would need T = T0 + dT with dT ~ -T0, which cancels.
    guess = _Problem(pr.D, "linearised", math.sqrt(1.5 * pr.c_in), math.sqrt(1.5 * pr.c_out), pr.r_I, pr.r0)
    y = _fd_problem(guess, r, n_in, opts) ** (2.0 / 3.0)
    tol = float(opts["tol"])
    for _ in range(int(opts["maxiter"])):
        R, J = residual_and_jacobian(y)
        delta = solve(J, -R)
        if not np.all(np.isfinite(delta)):
            raise _Failure("the Newton step is not finite (singular Jacobian)")
        step = 1.0
        while np.any(y + step * delta < 0) and step > 1e-12:  # damping keeps T >= 0
            step *= 0.5
        y = y + step * delta
        # componentwise relative test: T spans many decades, the centre must be resolved too
        if step == 1.0 and np.all(np.abs(delta) <= tol * np.abs(y)):
            return y
    raise _Failure(f"Newton's method did not converge in maxiter = {int(opts['maxiter'])} iterations")


def _solve_fd(D, field, lam_I, lam_F, r_I, r0, opts):
    probs = (_Problem(D, field, lam_I, lam_F, r_I, r0), _Problem(D, field, lam_F, lam_F, r_I, r0))
    r, n_in = _fd_grid(r_I, r0, int(opts["n"]))
    ys = [_fd_problem(pr, r, n_in, opts) for pr in probs]
    centre = tuple(pr.temperature(y[0]) for pr, y in zip(probs, ys))
    _check_finite_positive(centre, "the centre temperature")

    def at(rr):
        return tuple(pr.temperature(np.interp(rr, r, y)) for pr, y in zip(probs, ys))

    return _Solution(centre, at)


_SOLVERS = {"bvp": _solve_bvp, "shooting": _solve_shooting, "finite-difference": _solve_fd}


# --------------------------------------------------------------------------
# The intruder's height: Eq. (Eqmov) by solve_ivp
# --------------------------------------------------------------------------
def height_ivp(scene, t, field="linearised", expansion="printed", integrator="RK45", rtol=1e-8):
    """z(t) [cm] by integrating Eq. (Eqmov) with scipy.integrate.solve_ivp.

    du/dt = alpha Delta T g - u / tau_r, dz/dt = u, u(0) = z(0) = 0, with
    tau_r = brazilnut.motion.relaxation_time, alpha = brazilnut.motion.alpha and
    Delta T from the closed form. In units of u_s = alpha Delta T g tau_r and
    tau_r the equation is the same for every scene, dv/ds = 1 - v, dzeta/ds = v,
    so one integration over the sorted s = t / tau_r of the whole batch serves
    every scene (this is how the method is fastest). atol is 1e-6 rtol times the
    smallest requested zeta, so short times keep their relative accuracy.
    Compare with brazilnut.height (the closed form (z)).
    """
    check_choice("integrator", integrator, INTEGRATORS)
    if not (0 < rtol < 1):
        raise ValueError(f"rtol = {rtol!r} is outside the allowed range 0 < rtol < 1")
    t = check_time(t)
    tau_r = relaxation_time(scene)
    u_s = alpha(scene, expansion) * temperature_difference(scene, field) * scene.g * tau_r
    s = np.asarray(t / tau_r, dtype=float)
    u_s, tau_r, s = np.broadcast_arrays(u_s, tau_r, s)
    flat = s.ravel()
    grid = np.unique(flat[flat > 0])
    zeta = np.zeros_like(flat)
    if grid.size:
        small = grid[0]
        atol = 1e-6 * rtol * min(small * small / 2.0, 1.0) + 1e-300
        sol = integrate.solve_ivp(lambda _s, Y: [1.0 - Y[0], Y[0]], (0.0, grid[-1]), [0.0, 0.0],
                                  method=integrator, t_eval=grid, rtol=rtol, atol=atol)
        if sol.status != 0 or sol.y.shape[1] != grid.size or not np.all(np.isfinite(sol.y)):
            raise ConvergenceError(
                f"height_ivp: solve_ivp ({integrator}, rtol={rtol:g}) did not reach t = {float(t.max()):g} s "
                f"({sol.message}). Try a looser rtol or another integrator, or brazilnut.height (closed form).")
        zeta[flat > 0] = np.interp(flat[flat > 0], grid, sol.y[1])  # exact: flat values are grid nodes
    z = u_s * tau_r * zeta.reshape(s.shape)
    return scalar(z)
