"""Where the constants of spec/core/trig.py come from: minimax polynomials by the Remez exchange
algorithm and the split constants of pi, all in mpmath (60 digits), rounded to the nearest double.

`python -m tests.support.trig_remez` prints them as spec/core/trig.py writes them;
tests/core/test_trig.py derives them again and compares bit for bit.

Each kernel is a polynomial P in z = r*r, fitted to the relative error of the function it serves:
    sin r  = r + r*z*P_sin(z)            on 0 < z <= SIN_COS_ZMAX
    cos r  = 1 - z/2 + z*z*P_cos(z)      on 0 < z <= SIN_COS_ZMAX
    atan r = r + r*z*P_atan(z)           on 0 < z <= ATAN_ZMAX
minimising max |w(z) * (P(z) - f(z))| with w the factor that turns an error of P into a relative
error of the function (w = r^3/sin r, z^2/cos r, r^3/atan r)."""

from __future__ import annotations

from collections.abc import Callable

import mpmath as mp

DPS = 60
GRID = 1200          # points of the error scan (Chebyshev-spaced), every iteration
ITERATIONS = 12      # exchanges (each levels the error further; 12 is well past convergence)
SIN_COS_R = 0.7854   # > pi/4 (the reduced argument may exceed pi/4 by rounding: wxavoid.spec.core.trig.sin_cos)
ATAN_R = 7.0 / 16.0  # the first interval of wxavoid.spec.core.trig.atan2
DEGREES = {"sin": 5, "cos": 5, "atan": 10}

Fn = Callable[[mp.mpf], mp.mpf]


def remez(f: Fn, w: Fn, zmax: mp.mpf, degree: int) -> tuple[list[mp.mpf], mp.mpf]:
    """Coefficients c0..c_degree of the weighted minimax polynomial on (0, zmax], and its levelled error."""
    n = degree + 2
    ref = [zmax * (1 - mp.cos(mp.pi * (i + 1) / n)) / 2 for i in range(n)]
    zs = [zmax * (1 - mp.cos(mp.pi * (i + 1) / GRID)) / 2 for i in range(GRID)]
    fz, wz = [f(z) for z in zs], [w(z) for z in zs]
    coef: list[mp.mpf] = []
    level = mp.mpf(0)
    for _ in range(ITERATIONS):
        a = mp.matrix(n, n)
        b = mp.matrix(n, 1)
        for i, z in enumerate(ref):
            for j in range(degree + 1):
                a[i, j] = z ** j
            a[i, degree + 1] = (-1) ** i / w(z)
            b[i] = f(z)
        sol = mp.lu_solve(a, b)
        coef, level = [sol[j] for j in range(degree + 1)], abs(sol[degree + 1])
        err = [wz[i] * (mp.polyval(coef[::-1], zs[i]) - fz[i]) for i in range(GRID)]
        peaks = [i for i in range(GRID) if (i == 0 or abs(err[i]) >= abs(err[i - 1]))
                 and (i == GRID - 1 or abs(err[i]) >= abs(err[i + 1]))]
        alt: list[int] = []
        for i in peaks:                       # one extremum per run of equal sign, the largest
            if alt and mp.sign(err[alt[-1]]) == mp.sign(err[i]):
                if abs(err[i]) > abs(err[alt[-1]]):
                    alt[-1] = i
            else:
                alt.append(i)
        while len(alt) > n:                   # too many: drop the smaller end
            alt.pop(0 if abs(err[alt[0]]) < abs(err[alt[-1]]) else -1)
        if len(alt) < n:
            raise ArithmeticError("remez: lost alternation")
        ref = [zs[i] for i in alt]
    return coef, level


def _sin_f(z: mp.mpf) -> mp.mpf:
    r = mp.sqrt(z)
    return (mp.sin(r) - r) / (z * r)


def _sin_w(z: mp.mpf) -> mp.mpf:
    r = mp.sqrt(z)
    return z * r / mp.sin(r)


def _cos_f(z: mp.mpf) -> mp.mpf:
    return (mp.cos(mp.sqrt(z)) - 1 + z / 2) / (z * z)


def _cos_w(z: mp.mpf) -> mp.mpf:
    return z * z / mp.cos(mp.sqrt(z))


def _atan_f(z: mp.mpf) -> mp.mpf:
    r = mp.sqrt(z)
    return (mp.atan(r) - r) / (z * r)


def _atan_w(z: mp.mpf) -> mp.mpf:
    r = mp.sqrt(z)
    return z * r / mp.atan(r)


def hi_lo(x: mp.mpf) -> tuple[float, float]:
    """x as hi + lo: hi the nearest double, lo the nearest double to the rest."""
    hi = float(x)
    return hi, float(x - mp.mpf(hi))


def kernels() -> dict[str, tuple[tuple[float, ...], float]]:
    """Each kernel's coefficients (c0 first, rounded to doubles) and its levelled minimax relative error
    (before rounding)."""
    with mp.workdps(DPS):
        zsc, zat = mp.mpf(SIN_COS_R) ** 2, mp.mpf(ATAN_R) ** 2
        out = {}
        for name, f, w, zmax in (("sin", _sin_f, _sin_w, zsc), ("cos", _cos_f, _cos_w, zsc),
                                 ("atan", _atan_f, _atan_w, zat)):
            coef, level = remez(f, w, zmax, DEGREES[name])
            out[name] = (tuple(float(c) for c in coef), float(level))
        return out


def derive() -> dict[str, object]:
    """Every constant of wxavoid.spec.core.trig, by name (tuples for the polynomials, c0 first)."""
    out: dict[str, object] = {name.upper() + "_POLY": coef for name, (coef, _) in kernels().items()}
    with mp.workdps(DPS):
        pio2 = mp.pi / 2
        p1 = mp.floor(pio2 * 2 ** 32) / 2 ** 32            # 33 significant bits
        p2 = mp.floor((pio2 - p1) * 2 ** 65) / 2 ** 65     # the next 33 bits (at most)
        out["PIO2_1"], out["PIO2_2"], out["PIO2_3"] = float(p1), float(p2), float(pio2 - p1 - p2)
        out["TWO_OVER_PI"] = float(2 / mp.pi)
        out["PIO4"] = float(mp.pi / 4)
        # atan2's offsets: index 4 i + j, i the interval of u (m = 0, atan(1/2), pi/4), j = 2 (x < 0) + (|y| > |x|):
        # m + k, pi/2 - m - k, pi - m - k, pi/2 + m + k for the kernel's k.
        offs = []
        for m in (mp.mpf(0), mp.atan(mp.mpf(1) / 2), mp.pi / 4):
            offs += [hi_lo(v) for v in (m, mp.pi / 2 - m, mp.pi - m, mp.pi / 2 + m)]
        out["ATAN2_OFF_HI"] = tuple(h for h, _ in offs)
        out["ATAN2_OFF_LO"] = tuple(lo for _, lo in offs)
    return out


def main() -> None:
    for name, v in derive().items():
        if isinstance(v, tuple):
            print(f"{name} = (" + ", ".join(f'_h("{c.hex()}")' for c in v) + ")")
        else:
            print(f'{name} = _h("{float(v).hex()}")')  # type: ignore[arg-type]
    for name, (_, e) in kernels().items():
        print(f"# {name}: minimax relative error {e:.3g} (2^{float(mp.log(e, 2)):.1f})")


if __name__ == "__main__":
    main()
