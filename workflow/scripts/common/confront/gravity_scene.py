"""The models of the intruder under gravity (brazilnut.intruder) at one DEM run's measured scene:
the run's gas as the models see it, what each model predicts there, and the friction and u_s of the
models with a measured drag (docs/dem-gravity.md, "What the run shows"). The points over seeds, s*
and the least model per group, and the figure's tables are common/confront/gravity.py's.

The models (:data:`MODELS`, the order of the least-model search): the library's four as the library
defines them (:data:`brazilnut.intruder.MODELS`; ``archimedes`` on the excluded volume of radius
r_I + r_F) and one rung beyond them, the project's addition ``enskog``: the intruder's
hydrostatics with the library's Enskog contact force (``force="enskog"``) at its own
temperature T_I (the ``nonequipartition`` balance of the drive). Garzo's Enskog
thermal-diffusion criterion is not among them (brazilnut.intruder: its equations are not
reachable here).

Each run's scene (:func:`gas_profile`, :func:`intruder_scene`):

- the gas's profile on the DEM's height bins from the floor up to where the gas ends (the
  first bin, counted from the floor, with no grain, no temperature, or a packing below
  :data:`GAS_END` of the largest): nu(z), the vertical temperature T_z(z) (the one the
  vertical momentum balance holds: the gas's p_zz, the intruder's P T_I), the measured
  pressure p_zz(z) (within BALANCE_FLOOR_MARGIN_D grain diameters of the floor's reach, where the
  per-atom stresses miss the floor's push, continued by the measured weight of the gas above:
  :func:`floor_pressure`; nu and T there, the floor's layering rather than a fluid's state,
  continued from the fluid above: :func:`floor_gas`), each averaged over the excluded volume (radius sigma = r_I + r_F) centred at
  each height (:func:`volume_average`): for p this makes the library's -V_ex dp/dz the exact
  Archimedes force on the excluded volume, -int_{V_ex} dp/dz dV, the pressure integrated over
  the contact sphere, rather than its gradient at the centre (and it averages the bins' noise,
  d/2 wide, that a gradient bin by bin would amplify beyond the gradient); then the floor's
  highest position (the vibrated floor's amplitude), the grains' mean height of the trajectory
  (the DEM's own z_F);
- the scene "at the intruder's height" of the models without a height distribution (paper,
  weight) and of the local numbers (F_c/(m_I g), T_I/T): the run's nu at the intruder (its
  height distribution's mean of nu(z)) and the same mean of T_z(z) and of the central
  differences of nu, T_z and p_zz.

What each model predicts at a run:

- the sign of z_rel and z_rel itself: the hydrostatic models (archimedes, nonequipartition,
  enskog) from their steady height distribution in the run's measured gas
  (intruder.relative_height), the sign that of z_rel; paper and weight have no steady height:
  their sign is that of their net force at the intruder's height (the paper's always +1 at e < 1);
- s*: hydrostatic models, the density ratio at which their z_rel in the run's gas changes sign
  (:func:`profile_threshold`); weight, a + nu at the intruder's height; paper, none;
- u_s at a release point: the models' quasi-steady velocity u(z) = F_net(z)/zeta(z) (paper:
  its own Stokes law) over the heights the DEM's window covers (:func:`window_velocity`);
- F_c(z)/(m_I g) in each bin of the gas (:func:`force_profiles`), against the DEM's
  F_c_balance(z).

The friction zeta(z) of the models with a measured drag (:func:`friction_model`): the DEM
measures it at one phi per drive and a few heights (friction.csv); at another phi or height the
models use the measured value scaled by the Enskog collision rate's dependence on the scene,
zeta ~ n chi_IF sigma^(D-1) sqrt(m_red T) (1 + e), its constant fitted to the measured heights
(the constant's spread over them is reported: it tests the scaling in height). Without a
friction run of the drive, u_s of those models is not computed (NaN), and says so.
"""

from __future__ import annotations

import math
from dataclasses import replace as _replace

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from brazilnut import intruder as bi
from brazilnut import kinetic
from brazilnut.drag import zeta_paper
from brazilnut.scene import number_density

from ..dem.gravity import BALANCE_FLOOR_MARGIN_D

#: The library's models (brazilnut.intruder.MODELS), then the project's rung beyond them.
LIBRARY_MODELS = tuple(bi.MODELS)
ADDED_MODELS = ("enskog",)
MODELS = LIBRARY_MODELS + ADDED_MODELS
#: Each model as the library's (model, force) pair.
LIBRARY_MODEL = {"paper": ("paper", "excluded_volume"), "weight": ("weight", "excluded_volume"),
                 "archimedes": ("archimedes", "excluded_volume"),
                 "nonequipartition": ("nonequipartition", "excluded_volume"),
                 "enskog": ("nonequipartition", "enskog")}
#: The models with a steady height distribution.
HYDROSTATIC = ("archimedes", "nonequipartition", "enskog")
#: Short descriptions (figure legends, tables).
DESCRIPTION = {
    "paper": "paper: (Eqmov) as printed",
    "weight": "weight: + weight and Archimedes",
    "archimedes": "archimedes: excluded-volume force, T_I = T",
    "nonequipartition": "nonequipartition: + the intruder's own T_I",
    "enskog": "enskog (this project's): Enskog contact force, own T_I",
}
POINT = ["D", "drive", "phi", "s", "e"]
#: The gas ends (for the models' profiles) at the first bin from the floor below this share of
#: its largest packing (or with no grain or temperature): above it T is noise over few grains.
GAS_END = 1e-3
#: Grain diameters above the floor's layering over which the gas is fitted to carry it down (floor_gas).
FLOOR_FIT_D = 2.0
#: Density ratios scanned for a hydrostatic model's s* in a run's gas (a factor 3.16 apart),
#: the root then found by brentq in log s to S_STAR_XTOL (far inside the DEM's SE, ~10 %).
S_SCAN = np.geomspace(1e-3, 1e3, 13)
S_STAR_XTOL = 1e-10


# ------------------------------------------------------------------ the run's measured scene
def gas_profile(profile: pd.DataFrame, run: pd.Series) -> bi.GasProfile:
    """The run's gas from the floor up to where it ends (module docstring), as the library's
    GasProfile: z [cm], nu, T_z [erg], p_zz [erg cm^-D], the floor's reach, the grains' mean height."""
    p = profile.sort_values("z_cm")
    z = p["z_cm"].to_numpy(float)
    nu, T, pzz = (p[c].to_numpy(float) for c in ("nu", "T_z_erg", "p_zz"))
    z_b = float(run["amplitude_cm"]) + BALANCE_FLOOR_MARGIN_D * 2.0 * float(run["r_F"])
    if "weight_above" in p:
        pzz = floor_pressure(z, pzz, p["weight_above"].to_numpy(float), z_b)
    nu, T = floor_gas(z, nu, T, z_b, 2.0 * float(run["r_F"]))
    good = np.isfinite(nu) & np.isfinite(T) & np.isfinite(pzz) & (T > 0) & (nu > 0)
    above = z > 0.0
    if not (good & above).any():
        raise ValueError(f"run {run['run']}: no bin above the floor holds gas")
    start = int(np.flatnonzero(good & above)[0])
    peak = np.nanmax(np.where(good, nu, np.nan))
    keep = good & (nu >= GAS_END * peak)
    stop = start
    while stop + 1 < len(z) and keep[stop + 1]:
        stop += 1
    sl = slice(start, stop + 1)
    d = 2.0 * float(run["r_F"])
    sigma = (float(run["phi"]) + 1.0) * float(run["r_F"])
    kernel = excluded_volume_kernel(int(run["D"]), sigma, float(np.median(np.diff(z))))
    nu_s, T_s, p_s = (volume_average(v[sl], kernel) for v in (nu, T, pzz))
    # the line carried below the floor can dip through zero where the profile is steep there: keep
    # the measured values in those bins (the library's gas must be positive)
    nu_s, T_s = np.where(nu_s > 0, nu_s, nu[sl]), np.where(T_s > 0, T_s, T[sl])
    return bi.GasProfile(z[sl], nu_s, T_s, p_s, z_floor=float(run["amplitude_cm"]),
                         z_F_mean=float(run["z_F_d"]) * d)


def floor_pressure(z: np.ndarray, p_zz: np.ndarray, weight_above: np.ndarray, z_b: float) -> np.ndarray:
    """The gas's pressure: the measured p_zz from z_b up, and below it p_zz(z_b) plus the weight of the
    gas between z and z_b (the measured weight above each height, whose gradient is -n m_F g). Within a
    few grain diameters of the floor the per-atom stresses smear the contact pressure over the floor's
    layering and miss the wall's push (p_zz falls towards 0 at the floor); the gas's momentum balance,
    which the stage checks against p_zz above z_b (common/dem/gravity.py, BALANCE_FLOOR_MARGIN_D), is the
    pressure there."""
    z, p_zz, w = (np.asarray(a, float) for a in (z, p_zz, weight_above))
    out = p_zz.copy()
    ok = np.flatnonzero((z >= z_b) & np.isfinite(p_zz))
    if not len(ok):
        return out
    j = int(ok[0])
    below = z < z[j]
    out[below] = p_zz[j] + (w[below] - w[j])
    return out


def floor_gas(z: np.ndarray, nu: np.ndarray, T: np.ndarray, z_b: float, d: float) -> tuple[np.ndarray, np.ndarray]:
    """The gas's nu and T below z_b continued from above it: ln nu and T by the least-squares line
    through the bins between z_b and z_b + FLOOR_FIT_D grain diameters. Below z_b the floor orders
    the grains in layers (nu swings by a factor of two from bin to bin), a state of the wall and not
    of a fluid, whose local gradients no fluid model's force can take (the Enskog force would push a
    light intruder into the floor there); the models see the fluid above carried down instead.
    Bins without gas (nu <= 0) are left as they are; nothing changes where no bin lies in the fit."""
    z, nu, T = (np.asarray(a, float).copy() for a in (z, nu, T))
    fit = (z >= z_b) & (z <= z_b + FLOOR_FIT_D * d) & (nu > 0) & np.isfinite(T)
    below = (z < z_b) & (nu > 0)
    if fit.sum() < 2 or not below.any():
        return nu, T
    a, b = np.polyfit(z[fit], np.log(nu[fit]), 1)
    c, e = np.polyfit(z[fit], T[fit], 1)
    nu[below] = np.exp(a * z[below] + b)
    line = c * z[below] + e
    T[below] = np.where(line > 0, line, T[fit].min())  # a steep fit through zero: the fit's lowest T
    return nu, T


def excluded_volume_kernel(D: int, sigma: float, h: float) -> np.ndarray:
    """The weights of a ball of radius sigma's slices at offsets k h from its centre: its chord
    length 2 sqrt(sigma^2 - x^2) in 2D, its slice's area pi (sigma^2 - x^2) in 3D, each
    integrated over its bin of width h in closed form, normalised to 1."""
    def below(x):  # the ball's measure below the height x (from -sigma), its antiderivative
        x = min(max(x, -sigma), sigma)
        if D == 2:
            return x * math.sqrt(max(sigma**2 - x**2, 0.0)) + sigma**2 * math.asin(x / sigma)
        return math.pi * (sigma**2 * x - x**3 / 3.0)

    K = int(math.ceil(sigma / h - 0.5))
    out = np.array([below(k * h + h / 2) - below(k * h - h / 2) for k in range(-K, K + 1)])
    return out / out.sum()


def volume_average(values: np.ndarray, kernel: np.ndarray) -> np.ndarray:
    """The profile averaged over the ball of ``kernel`` centred at each bin (excluded_volume_kernel).
    Where the ball reaches below the profile's first bin (the floor's gas) the profile is carried on
    by the straight line through its lowest bins (least squares over as many bins as the ball's
    radius), so that the average keeps the gradient there (a constant carried down would halve it
    at the floor, where a light intruder leaves it); above its last bin (the gas's thin top) by its
    last value."""
    K = len(kernel) // 2
    if K == 0:
        return np.asarray(values, float).copy()
    fit = min(len(values), K + 1)
    slope, intercept = np.polyfit(np.arange(fit), values[:fit], 1)
    below = intercept + slope * np.arange(-K, 0)
    padded = np.concatenate([below, values, np.full(K, values[-1])])
    return np.convolve(padded, kernel[::-1], mode="valid")


def _intruder_weights(profile: pd.DataFrame, gas: bi.GasProfile) -> np.ndarray:
    """The intruder's probability per bin of the gas (its P(z) dz, normalised over those bins)."""
    p = profile.sort_values("z_cm")
    z = p["z_cm"].to_numpy(float)
    P = np.nan_to_num(p["P_intruder"].to_numpy(float)) * np.nan_to_num(
        (p["z_hi_cm"] - p["z_lo_cm"]).to_numpy(float))
    w = np.interp(gas.z, z, P, left=0.0, right=0.0)  # the gas's bins are a run of the profile's
    return w / w.sum() if w.sum() > 0 else np.full(gas.z.size, 1.0 / gas.z.size)


def intruder_scene(run: pd.Series, profile: pd.DataFrame, gas: bi.GasProfile | None = None, s: float | None = None,
                   zeta: float = math.nan) -> bi.MeasuredScene:
    """The run's scene at the intruder's heights (module docstring): nu at the intruder, the mean
    over its height distribution of T_z and of the gradients of nu, T_z, p_zz."""
    gas = gas_profile(profile, run) if gas is None else gas
    w = _intruder_weights(profile, gas)
    grad = {k: np.gradient(v, gas.z) for k, v in (("nu", gas.nu), ("T", gas.T_erg), ("p", gas.p))}
    return bi.MeasuredScene(
        D=int(run["D"]), drive=run["drive"], e=float(run["e"]), phi=float(run["phi"]),
        s=float(run["s"] if s is None else s), nu=float(run["nu_at_intruder"]), T_erg=float(w @ gas.T_erg),
        dnu_dz=float(w @ grad["nu"]), dT_dz=float(w @ grad["T"]), dp_dz=float(w @ grad["p"]),
        r_F=float(run["r_F"]), rho=float(run["rho"]), g=float(run["g"]), N=float(run["n_grains"]), zeta=zeta)


def local_scenes(scene: bi.MeasuredScene, gas: bi.GasProfile, zeta=None) -> list[bi.MeasuredScene]:
    """The scene in each bin of the gas (its nu, T, gradients), the intruder's as ``scene``'s;
    ``zeta``: the friction per bin (or None: the scene's)."""
    dnu, dT, dp = (np.gradient(v, gas.z) for v in (gas.nu, gas.T_erg, gas.p))
    out = []
    for i in range(gas.z.size):
        kw = dict(nu=float(gas.nu[i]), T_erg=float(gas.T_erg[i]), dnu_dz=float(dnu[i]), dT_dz=float(dT[i]),
                  dp_dz=float(dp[i]))
        if zeta is not None:
            kw["zeta"] = float(zeta[i])
        out.append(_replace(scene, **kw))
    return out


# ------------------------------------------------------------------ one model at one run
def relative_height_d(scene: bi.MeasuredScene, gas: bi.GasProfile, model: str, s: float | None = None) -> float:
    """z_rel = <z_I> - <z_F> of a hydrostatic model in the run's gas, in grain diameters."""
    name, force = LIBRARY_MODEL[model]
    sc = scene if s is None else _replace(scene, s=float(s))
    return bi.relative_height(sc, gas, name, force) / (2.0 * scene.r_F)


def profile_threshold(scene: bi.MeasuredScene, gas: bi.GasProfile, model: str) -> float:
    """s* of a hydrostatic model in the run's gas: the first sign change of its z_rel on S_SCAN
    (light to heavy), solved by brentq in log s; NaN where z_rel keeps one sign on the scan."""
    def f(log_s):
        return relative_height_d(scene, gas, model, math.exp(log_s))

    x = np.log(S_SCAN)
    values = np.array([f(v) for v in x])
    change = np.flatnonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)
    if not change.size:
        return math.nan
    k = int(change[0])
    return math.exp(brentq(f, x[k], x[k + 1], xtol=S_STAR_XTOL, rtol=4 * np.finfo(float).eps))


def local_threshold(scene: bi.MeasuredScene, model: str) -> float:
    """s* of paper (none) and weight (a + nu at the intruder's height)."""
    name, force = LIBRARY_MODEL[model]
    return bi.density_ratio_threshold(scene, name, force)


def predict_run(run: pd.Series, profile: pd.DataFrame, with_threshold: bool = True) -> dict:
    """Every model at one steady run: {model: {sign, z_rel_d, force_ratio, T_ratio, s_star}}; the
    hydrostatic models' sign and s* from their height distribution in the run's gas."""
    gas = gas_profile(profile, run)
    scene = intruder_scene(run, profile, gas)
    out = {}
    for model in MODELS:
        name, force = LIBRARY_MODEL[model]
        T_ratio = bi.intruder_temperature_ratio(scene, name)
        ratio = bi.force_ratio(scene, name, force)
        if model in HYDROSTATIC:
            z = relative_height_d(scene, gas, model)
            sign = int(np.sign(z))
            s_star = profile_threshold(scene, gas, model) if with_threshold else math.nan
        else:
            z = math.nan
            sign = bi.relative_sign(scene, name, force)
            s_star = local_threshold(scene, model)
        out[model] = {"sign": sign, "z_rel_d": z, "force_ratio": ratio, "T_ratio": T_ratio, "s_star": s_star}
    return out


def force_profiles(run: pd.Series, profile: pd.DataFrame) -> pd.DataFrame:
    """Each model's F_c(z)/(m_I g) in each bin of the run's gas (the local scene's), beside the
    DEM's two estimates there (its momentum balance and LAMMPS's contact force), and the
    hydrostatic models' steady P(z)."""
    gas = gas_profile(profile, run)
    scene = intruder_scene(run, profile, gas)
    rows = {"run": run["run"], "z_cm": gas.z, "nu": gas.nu, "T_z_erg": gas.T_erg}
    p = profile.sort_values("z_cm").set_index("z_cm")
    for col in ("F_c_balance", "F_c_balance_err", "F_c_lammps", "F_c_lammps_err", "P_intruder", "P_intruder_err"):
        rows[col] = p[col].reindex(gas.z, method="nearest").to_numpy(float)
    scenes = local_scenes(scene, gas)
    for model in MODELS:
        name, force = LIBRARY_MODEL[model]
        rows[f"force_ratio_{model}"] = [bi.force_ratio(sc, name, force) for sc in scenes]
        rows[f"P_{model}"] = math.nan
        if model in HYDROSTATIC:
            hd = bi.height_distribution(scene, gas, name, force)
            rows[f"P_{model}"] = np.interp(gas.z, hd.z, hd.P, left=0.0, right=0.0)
    return pd.DataFrame(rows)


# ------------------------------------------------------------------ the friction and u_s
def enskog_rate_shape(scene: bi.MeasuredScene) -> float:
    """n chi_IF sigma^(D-1) sqrt(m_red T) (1 + e) [g/s up to a number]: the Enskog collision
    rate's dependence on the scene, by which a measured friction is carried to another phi or
    height (module docstring)."""
    m_red = scene.m_F * scene.m_I / (scene.m_F + scene.m_I)
    chi = float(kinetic.intruder_contact_value(scene.D, scene.nu, scene.phi))
    n = float(number_density(scene.D, scene.nu, scene.r_F))
    return n * chi * scene.sigma ** (scene.D - 1) * math.sqrt(m_red * scene.T_erg) * (1.0 + scene.e)


def friction_scenes(friction: pd.DataFrame, runs: pd.DataFrame, profiles: pd.DataFrame) -> list:
    """Each friction run's local scene: [(its row, the MeasuredScene at its height or None)]. The
    gas at its height is its point's steady run's (seed 1's profile); None where that run is not
    committed."""
    out = []
    for _, f in friction.iterrows():
        steady = runs[(runs["kind"] == "steady")]
        for k, v in zip(POINT, (f["D"], f["drive"], f["phi"], f["s"], f["e"])):
            steady = steady[steady[k] == v]
        if steady.empty:
            out.append((f, None))
            continue
        run = steady.sort_values("seed").iloc[0]
        prof = profiles[profiles["run"] == run["run"]]
        gas = gas_profile(prof, run)
        scene = intruder_scene(run, prof, gas)
        h = float(f["height_d"]) * 2.0 * float(run["r_F"])
        out.append((f, _replace(scene, nu=float(np.interp(h, gas.z, gas.nu)),
                                T_erg=float(np.interp(h, gas.z, gas.T_erg)))))
    return out


def stokes_friction(scene: bi.MeasuredScene) -> float:
    """The paper's friction at a local scene, 6 pi mu r_I [g/s] with Appendix A's viscosity at the
    scene's nu and T (Eq. (drag), brazilnut.drag.zeta_paper). NaN in 2D, where the paper's drag
    has no friction's units (docs/errata.md, (drag))."""
    if scene.D != 3:
        return math.nan
    return float(zeta_paper(scene.paper_scene()))


def friction_model(friction: pd.DataFrame, runs: pd.DataFrame, profiles: pd.DataFrame) -> dict:
    """Per (D, drive, e): the constant c of zeta = c x enskog_rate_shape fitted (the mean of
    zeta/shape, weighted by 1/err^2) to the friction runs, with its spread over heights, and
    the runs' rows: {key: {"c", "c_err", "spread", "rows": [(height_d, zeta, zeta_err, shape)]}}.
    Each friction run's gas at its height is its point's steady run's (friction_scenes)."""
    out = {}
    if friction is None or not len(friction):
        return out
    for key, group in friction.groupby(["D", "drive", "e"]):
        rows = [(float(f["height_d"]), float(f["gamma"]), float(f["gamma_err"]), enskog_rate_shape(local))
                for f, local in friction_scenes(group, runs, profiles)
                if local is not None and np.isfinite(f["gamma"]) and f["gamma"] > 0]
        if not rows:
            continue
        ratio = np.array([z / s for _, z, _, s in rows])
        err = np.array([ze / s for _, _, ze, s in rows])
        w = 1.0 / err**2
        c = float(np.sum(w * ratio) / w.sum())
        out[key] = {"c": c, "c_err": float(1.0 / math.sqrt(w.sum())), "spread": (float(ratio.min()), float(ratio.max())),
                    "rows": rows}
    return out


def zeta_at(scene: bi.MeasuredScene, frictions: dict) -> float:
    """The models' friction at a scene: the drive's fitted constant times enskog_rate_shape; NaN
    without a friction run of the drive."""
    f = frictions.get((scene.D, scene.drive, scene.e)) or frictions.get((scene.D, scene.drive, 0.85))
    return f["c"] * enskog_rate_shape(scene) if f else math.nan


def model_velocity(scene: bi.MeasuredScene, model: str, frictions: dict) -> float:
    """A model's u_s [cm/s] at a local scene: F_net / zeta (zeta from the measured friction), the
    paper's its own Stokes law (Eq. (us); in 2D a CGS number, not a velocity)."""
    name, force = LIBRARY_MODEL[model]
    if model == "paper":
        return bi.settling_velocity(scene, name)
    zeta = zeta_at(scene, frictions)
    if not math.isfinite(zeta):
        return math.nan
    return bi.settling_velocity(_replace(scene, zeta=zeta), name, force)


def window_velocity(z: np.ndarray, u: np.ndarray) -> float:
    """The mean velocity over the heights z[0] to z[-1] (one way) of an intruder moving at its
    local u(z): (z1 - z0) / int dz/u (the DEM's u_s is the slope of z(t) across the same heights).
    0 where u changes sign inside (it stops there); the local mean, of its own sign, where u
    points the other way throughout; NaN where any u is."""
    z, u = np.asarray(z, float), np.asarray(u, float)
    if len(z) < 2 or not np.all(np.isfinite(u)):
        return math.nan
    direction = np.sign(z[-1] - z[0])
    if np.all(u * direction > 0) or np.all(u * direction < 0):
        order = np.argsort(z)
        zz, uu = z[order], u[order]
        time = np.trapezoid(1.0 / uu, zz) if hasattr(np, "trapezoid") else np.trapz(1.0 / uu, zz)
        return float((zz[-1] - zz[0]) / time)
    return 0.0


def release_window(release: pd.Series, d: float) -> tuple[float, float]:
    """The heights [cm] of the DEM's u_s window: its fractions of the way from the hold height to
    the steady <z_I> (releases.csv: hold_d, z_steady_d, window_fractions)."""
    lo, hi = (float(x) for x in str(release["window_fractions"]).split("-"))
    h, zs = float(release["hold_d"]) * d, float(release["z_steady_d"]) * d
    return h + lo * (zs - h), h + hi * (zs - h)


def release_velocities(run: pd.Series, profile: pd.DataFrame, release: pd.Series, frictions: dict,
                       nodes: int = 9) -> dict:
    """Each model's u_s over the DEM's window (window_velocity at ``nodes`` heights of the run's
    gas, the friction there from frictions): {model: u_s}; NaN where the window is undefined."""
    d = 2.0 * float(run["r_F"])
    z0, z1 = release_window(release, d)
    if not (math.isfinite(z0) and math.isfinite(z1)) or z0 == z1:
        return {m: math.nan for m in MODELS}
    gas = gas_profile(profile, run)
    scene = intruder_scene(run, profile, gas)
    heights = np.linspace(z0, z1, nodes)
    dnu, dT, dp = (np.gradient(v, gas.z) for v in (gas.nu, gas.T_erg, gas.p))
    inside = (heights >= gas.z[0]) & (heights <= gas.z[-1])
    if not inside.all():
        return {m: math.nan for m in MODELS}
    scenes = [_replace(scene, nu=float(np.interp(h, gas.z, gas.nu)), T_erg=float(np.interp(h, gas.z, gas.T_erg)),
                       dnu_dz=float(np.interp(h, gas.z, dnu)), dT_dz=float(np.interp(h, gas.z, dT)),
                       dp_dz=float(np.interp(h, gas.z, dp))) for h in heights]
    return {m: window_velocity(heights, [model_velocity(sc, m, frictions) for sc in scenes]) for m in MODELS}


def release_curve(run: pd.Series, profile: pd.DataFrame, z0: float, t, model: str, frictions: dict) -> np.ndarray:
    """A model's z(t) [cm] released from rest at z0 in the run's gas: m_I du/dt = F_net(z) - zeta(z) u
    with the local force and friction of each height (the paper's: its own law from z0's scene);
    NaN where the model has no friction, or beyond the gas."""
    gas = gas_profile(profile, run)
    scene = intruder_scene(run, profile, gas)
    t = np.asarray(t, float)
    name, force = LIBRARY_MODEL[model]
    dnu, dT, dp = (np.gradient(v, gas.z) for v in (gas.nu, gas.T_erg, gas.p))

    def at(z):
        z = float(np.clip(z, gas.z[0], gas.z[-1]))
        return _replace(scene, nu=float(np.interp(z, gas.z, gas.nu)), T_erg=float(np.interp(z, gas.z, gas.T_erg)),
                        dnu_dz=float(np.interp(z, gas.z, dnu)), dT_dz=float(np.interp(z, gas.z, dT)),
                        dp_dz=float(np.interp(z, gas.z, dp)))

    if model == "paper":
        return z0 + bi.release_height(at(z0), name, t)
    if not math.isfinite(zeta_at(at(z0), frictions)):
        return np.full(t.shape, math.nan)
    floor = gas.z_floor + scene.r_I

    def rhs(_, y):
        sc = at(y[0])
        zeta = zeta_at(sc, frictions)
        F = scene.m_I * scene.g * (bi.force_ratio(sc, name, force) - 1.0)
        return [y[1], (F - zeta * y[1]) / scene.m_I]

    def floor_hit(_, y):
        return y[0] - floor

    floor_hit.terminal = True
    sol = solve_ivp(rhs, (0.0, float(t[-1])), [z0, 0.0], t_eval=t, rtol=1e-8, atol=1e-10, events=floor_hit)
    z = np.full(t.shape, floor)
    z[: len(sol.y[0])] = sol.y[0]
    return z
