"""Benchmark (not a test): temperature_ratio on 10^6 scenes against the bare cost of
the eight scaled Bessel calls it needs (i0e, i1e at a = lambda_I r_I; i0e, i1e, k0e,
k1e at b = lambda_F r_I; i0e, k0e at c = lambda_F r0), measured side by side in one
run. Prints the ratio; the issue's target is <= 2.

    .venv/bin/python benchmarks/tau_vs_bessel.py [--n 1000000] [--repeats 5]
"""

import argparse
import time

import numpy as np
from scipy import special

from brazilnut import Scene, temperature_ratio
from brazilnut.temperature import decay_rates


def best_of(fn, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    # Scenes spanning the paper's range: Fig. 2-5 parameters, phi 1..16, e 0.5..0.99.
    scene = Scene(D=2, e=rng.uniform(0.5, 0.99, args.n), nu=rng.uniform(0.2, 0.5, args.n),
                  phi=rng.uniform(1.0, 16.0, args.n))
    lam_I, lam_F = decay_rates(scene)
    a, b, c = lam_I * scene.r_I, lam_F * scene.r_I, lam_F * scene.r0

    def bessel_only():
        special.i0e(a); special.i1e(a)
        special.i0e(b); special.i1e(b); special.k0e(b); special.k1e(b)
        special.i0e(c); special.k0e(c)

    t_bessel = best_of(bessel_only, args.repeats)
    t_tau = best_of(lambda: temperature_ratio(scene), args.repeats)
    print(f"scenes: {args.n}, best of {args.repeats}")
    print(f"eight scaled Bessel calls: {t_bessel:.4f} s")
    print(f"temperature_ratio (incl. Scene-derived lambdas): {t_tau:.4f} s")
    print(f"ratio temperature_ratio / Bessel calls = {t_tau / t_bessel:.2f} (target <= 2)")


if __name__ == "__main__":
    main()
