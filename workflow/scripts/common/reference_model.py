"""50-digit mpmath reference for the speed/accuracy chart and the stability map (issue 4).

Never imports brazilnut: every formula is transcribed from the paper
(shared/paper/trujillo-herrmann-2003.tex, labels in comments) with the conventions
of issue 2, so that the chart and the map measure the library against an
independent evaluation. The float64 scene values are taken as exact inputs.

The two-region field is joined by solving the value/derivative matching at r_I
(Eqs. (Bound1), (Bound2)) for the coefficients directly, not through the printed
Theta_AB algebra; the 3D radial functions are written as half-integer Bessel
functions, i_n(x) = sqrt(pi/(2x)) I_{n+1/2}(x) and k_n(x) = sqrt(2/(pi x)) K_{n+1/2}(x)
(so i0 = sinh x / x, k0 = e^{-x}/x, i1 = i0', k1 = -k0'), which mpmath evaluates
without the cancellation of x cosh x - sinh x. mpmath's exponent range is unbounded,
so lambda r0 in the thousands needs no scaling.
"""

from __future__ import annotations

import mpmath as mp
from mpmath import mpf

DPS = 50

#: T = f**POWER[field]; lambda^2 = L2[field] * xi / kappa0 (computed at DPS digits:
#: a module-level mpf(2) / 3 would be rounded at mpmath's default 15 digits)
with mp.workdps(DPS):
    POWER = {"linearised": mpf(2), "exact": mpf(2) / 3}
    L2 = {"linearised": mpf(1) / 2, "exact": mpf(3) / 2}


def _omega(D):
    return 2 * mp.pi if D == 2 else 4 * mp.pi


def _g0(D, nu):
    return (1 - 7 * nu / 16) / (1 - nu) ** 2 if D == 2 else (2 - nu) / (2 * (1 - nu) ** 3)  # (Verlet), (Carnahan)


def _C_printed(D, nu):
    """C(nu) of Appendix B as printed (the library's default expansion="printed")."""
    if D == 2:
        return (nu**2 + 8) ** 2 / ((nu**3 - 3 * nu**2 - 8 * nu - 8) * (nu - 1))
    return (nu**3 - nu**2 - nu - 1) * (nu - 1) / (nu**4 - 4 * nu**3 + 4 * nu**2 + 4 * nu + 1)


class Scene:
    """One scene at DPS digits; arguments as brazilnut.Scene (float64 values, taken exactly)."""

    def __init__(self, D, e, nu, phi, N, r0_ratio, r_F, rho, T0, g):
        with mp.workdps(DPS):
            self.D = int(D)
            self.e, self.nu, self.phi, self.N = (mpf(float(x)) for x in (e, nu, phi, N))
            self.r0_ratio, self.r_F, self.rho, self.T0, self.g = (mpf(float(x)) for x in (r0_ratio, r_F, rho, T0, g))
            D, nu, rF = self.D, self.nu, self.r_F
            self.r_I = self.phi * rF
            self.r0 = self.r0_ratio * self.r_I
            n = D * nu / (_omega(D) * rF**D)
            V = self.N / n
            mF = 4 * mp.pi / 3 * self.rho * rF**3
            mI = self.phi**3 * mF
            g0 = _g0(D, nu)
            G = nu * g0
            if D == 2:  # Appendix A
                self.kappa0 = 3 * n * rF * mp.sqrt(mp.pi / mF) * (1 + 1 / (3 * G) + mpf(3) / 4 * (1 + 16 / (9 * mp.pi)) * G)
                self.mu0 = n * rF * mp.sqrt(mp.pi * mF) / 4 * (2 + 1 / G + (1 + 8 / mp.pi) * G)
            else:
                self.kappa0 = mpf(15) / 8 * n * rF * mp.sqrt(mp.pi / mF) * (1 + 5 / (24 * G) + mpf(6) / 5 * (1 + 32 / (9 * mp.pi)) * G)
                self.mu0 = n * rF * mp.sqrt(mp.pi * mF) / 3 * (1 + 5 / (16 * G) + mpf(4) / 5 * (1 + 12 / mp.pi) * G)
            pre = _omega(D) / (2 * mp.sqrt(2 * mp.pi)) * (1 - self.e**2) * g0
            self.xi_F = pre * n**2 * (2 * rF) ** (D - 1) * mp.sqrt(2 / mF)                 # (gammaF)
            self.xi_I = pre * (n / V) * (rF + self.r_I) ** (D - 1) * mp.sqrt((mI + mF) / (mI * mF))  # (gammaI)

    def decay_rates(self, field):
        with mp.workdps(DPS):
            k = L2[field] / self.kappa0
            return mp.sqrt(k * self.xi_I), mp.sqrt(k * self.xi_F)

    # ---------------------------------------------------------- the field
    def _radial(self, x):
        """(I0, I1, K0, K1) at x: 2D Bessel, 3D spherical (i1 = i0', k1 = -k0')."""
        if self.D == 2:
            return mp.besseli(0, x), mp.besseli(1, x), mp.besselk(0, x), mp.besselk(1, x)
        a, b = mp.sqrt(mp.pi / (2 * x)), mp.sqrt(2 / (mp.pi * x))
        return a * mp.besseli(0.5, x), a * mp.besseli(1.5, x), b * mp.besselk(0.5, x), b * mp.besselk(1.5, x)

    def centre(self, field):
        """(T1(0), T2(0)) [erg] at DPS digits."""
        with mp.workdps(DPS):
            lam_I, lam_F = self.decay_rates(field)
            p, T0 = POWER[field], self.T0
            if lam_F == 0:  # e = 1: no dissipation, T = T0 everywhere
                return T0, T0
            a, b, c = lam_I * self.r_I, lam_F * self.r_I, lam_F * self.r0
            Ia, I1a = self._radial(a)[:2] if a > 0 else (mpf(1), mpf(0))
            Ib, I1b, Kb, K1b = self._radial(b)
            Ic, _, Kc, _ = self._radial(c)
            # inner f = A I(lam_I r) with A = 1; outer f = B I(lam_F r) + C K(lam_F r):
            #   B I(b) + C K(b) = I(a),  lam_F (B I1(b) - C K1(b)) = lam_I I1(a)
            rhs2 = lam_I / lam_F * I1a
            det = -Ib * K1b - Kb * I1b
            B = (-Ia * K1b - Kb * rhs2) / det
            C = (Ib * rhs2 - I1b * Ia) / det
            f1_centre = 1 / (B * Ic + C * Kc)   # f1(0) / f(r0)
            f2_centre = 1 / Ic                  # (Temp22D): I(0) / I(c)
            return T0 * f1_centre**p, T0 * f2_centre**p

    def temperature_difference(self, field):
        with mp.workdps(DPS):
            T1, T2 = self.centre(field)
            return T1 - T2

    def temperature_ratio(self, field):
        with mp.workdps(DPS):
            T1, T2 = self.centre(field)
            return T1 / T2

    # ---------------------------------------------------------- the motion
    def relaxation_time(self):
        """tau_r = t0 phi^{D-1}, t0 = Omega_D rho r_F^{D-1} / (6 pi D mu), mu = mu0 T0^{1/2}."""
        with mp.workdps(DPS):
            mu = self.mu0 * mp.sqrt(self.T0)
            t0 = _omega(self.D) * self.rho * self.r_F ** (self.D - 1) / (6 * mp.pi * self.D * mu)
            return t0 * self.phi ** (self.D - 1)

    def height(self, t, field="linearised"):
        """z(t) = u_s (t - tau_r (1 - e^{-t/tau_r})), u_s = alpha Delta T g tau_r, alpha = C(nu)/T0 (printed)."""
        with mp.workdps(DPS):
            t = mpf(float(t))
            tau_r = self.relaxation_time()
            u_s = _C_printed(self.D, self.nu) / self.T0 * self.temperature_difference(field) * self.g * tau_r
            return u_s * (t - tau_r * (1 - mp.exp(-t / tau_r)))


def as_columns(x):
    """A DPS-digit value as CSV columns: the correctly rounded float64 (0 or inf outside
    its normal range), log10 |x| and the sign, and the value as text with 25 digits."""
    with mp.workdps(DPS):
        x = mpf(x)
        sign = int(mp.sign(x))
        log10_abs = float(mp.log10(abs(x))) if x != 0 else float("-inf")
        return {"reference": float(x), "ref_log10_abs": log10_abs, "ref_sign": sign,
                "ref_text": mp.nstr(x, 25)}
