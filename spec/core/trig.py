"""The projection's trigonometry, written once (WXA-REQ-036): sin and cos, atan2, asin.

Built from +, -, *, /, comparisons and sqrt only (each IEEE-754 correctly rounded, so every
platform gives the same bits), no libm: the generated C (codegen/templates/planner/trig.c.j2) repeats every
operation in the same order, and so gives the same bits as this module on any C library.
It needs FLT_EVAL_METHOD == 0 and no FMA contraction (-ffp-contract=off), as the rest of
the core; the C refuses to compile otherwise.

Kernels: minimax polynomials in z = r*r (coefficients from the Remez exchange in mpmath,
rounded to doubles: tests/support/trig_remez.py derives them again, tests/core/test_trig.py
compares bit for bit), evaluated by Horner's rule:
    sin r ~ r + r z P_sin(z), cos r ~ 1 - z/2 + z^2 P_cos(z)   |r| <= 0.7854, rel. error 2^-57.9, 2^-64.0
    atan r ~ r + r z P_atan(z)                                  |r| <= 7/16,   rel. error 2^-57.7
Reduction: sin/cos by Cody-Waite, x - k pi/2 with pi/2 in three parts (the first two of 33
bits, so k times them is exact for k < 2^20), carried as a sum r + t of two doubles;
atan2 by octant (u = min/max of |x|, |y|), the offsets atan(1/2) and pi/4 on [7/16, 11/16)
and [11/16, 1], each quotient carried with its remainder (Dekker's exact product), the
octant's offset added once at the end; asin(a) = atan2(a, sqrt(1 - a^2)), 1 - a^2 and its
square root carried as pairs of doubles.

Accuracy against mpmath (python -m tests.support.trig_accuracy; tests/core/test_trig.py
asserts 1 ulp): measured at most 0.75 ulp (sin), 0.77 (cos), 0.71 (atan2), 0.72 (asin).
Domains: sin_cos |x| <= SIN_COS_MAX (= 1024 rad; the projection needs |x| <= 2 pi for
longitudes and c = rho/R <= sqrt(2) 1e8 m / 6e6 m < 24 for the inverse), atan2 finite
|x|, |y| <= ATAN2_MAX, asin |a| <= 1. Outside (NaN included) every function returns NaN."""

from __future__ import annotations

import math
from collections.abc import Sequence

_h = float.fromhex

# Kernels (tests/support/trig_remez.py): coefficient of z^0 first.
SIN_POLY = (_h("-0x1.5555555555548p-3"), _h("0x1.111111110f7d0p-7"), _h("-0x1.a01a019bfdeb9p-13"),
            _h("0x1.71de3567d0547p-19"), _h("-0x1.ae5e5a8f1edfbp-26"), _h("0x1.5d8fd0f29a83dp-33"))
COS_POLY = (_h("0x1.555555555554bp-5"), _h("-0x1.6c16c16c14f91p-10"), _h("0x1.a01a019c844bbp-16"),
            _h("-0x1.27e4f7eac1dd6p-22"), _h("0x1.1ee9d7b2cf285p-29"), _h("-0x1.8fa498e58401ap-37"))
ATAN_POLY = (_h("-0x1.555555555550bp-2"), _h("0x1.999999998e7d1p-3"), _h("-0x1.2492491ff2ff3p-3"),
             _h("0x1.c71c6fdb0ee2cp-4"), _h("-0x1.745cdba3d9f0bp-4"), _h("0x1.3b0f2057e6ed9p-4"),
             _h("-0x1.10d601858f161p-4"), _h("0x1.ddddae5bc67c8p-5"), _h("-0x1.97a08b5cb644dp-5"),
             _h("0x1.2b17c18b7b69bp-5"), _h("-0x1.0a7edac8dffe6p-6"))
# pi/2 = PIO2_1 + PIO2_2 + PIO2_3 (+ < 2^-120): 33, 33 and 53 significant bits.
PIO2_1 = _h("0x1.921fb54400000p+0")
PIO2_2 = _h("0x1.0b4611a600000p-34")
PIO2_3 = _h("0x1.3198a2e037073p-69")
TWO_OVER_PI = _h("0x1.45f306dc9c883p-1")
PIO4 = _h("0x1.921fb54442d18p-1")
# atan2's offsets, each the nearest double HI and the nearest double LO to the rest: index 4 i + j for u's
# interval i (m = 0, atan(1/2), pi/4) and j = 2 (x < 0) + (|y| > |x|), the angle is
# m + k, pi/2 - m - k, pi - m - k or pi/2 + m + k for the kernel's k.
ATAN2_OFF_HI = (_h("0x0.0p+0"), _h("0x1.921fb54442d18p+0"), _h("0x1.921fb54442d18p+1"), _h("0x1.921fb54442d18p+0"),
                _h("0x1.dac670561bb4fp-2"), _h("0x1.1b6e192ebbe44p+0"), _h("0x1.56c6e7397f5aep+1"), _h("0x1.0468a8ace4df6p+1"),
                _h("0x1.921fb54442d18p-1"), _h("0x1.921fb54442d18p-1"), _h("0x1.2d97c7f3321d2p+1"), _h("0x1.2d97c7f3321d2p+1"))
ATAN2_OFF_LO = (_h("0x0.0p+0"), _h("0x1.1a62633145c07p-54"), _h("0x1.1a62633145c07p-53"), _h("0x1.1a62633145c07p-54"),
                _h("0x1.a2b7f222f65e2p-56"), _h("0x1.b1b466a88828ep-54"), _h("0x1.660b64ece6f4bp-53"), _h("0x1.0620bf7406affp-55"),
                _h("0x1.1a62633145c07p-55"), _h("0x1.1a62633145c07p-55"), _h("0x1.a79394c9e8a0ap-54"), _h("0x1.a79394c9e8a0ap-54"))

SIN_COS_MAX = 1024.0
"""rad: the domain of sin_cos, |x| <= SIN_COS_MAX (k <= 652 < 2^20 quarter turns)."""
ATAN2_MAX = 2.0 ** 512
"""The domain of atan2, |x|, |y| <= ATAN2_MAX (no overflow in 2 max + min nor in two_prod's splits)."""
SPLITTER = 134217729.0
"""2^27 + 1: Veltkamp's constant, splitting a double into two halves of 26 bits."""
TINY = 2.0 ** -27
"""Below it sin x rounds to x and cos x to 1 (the next terms are under half an ulp)."""
ATAN_B1 = 7.0 / 16.0
ATAN_B2 = 11.0 / 16.0
"""The interval bounds of atan2's ratio u: [0, B1) kernel, [B1, B2) atan(1/2) + kernel, [B2, 1] pi/4 + kernel."""


def horner(coef: Sequence[float], z: float) -> float:
    """c0 + z*(c1 + z*(c2 + ...)), innermost first (the C writes the same nesting out)."""
    acc = coef[-1]
    for c in reversed(coef[:-1]):
        acc = c + (z * acc)
    return acc


def two_sum(a: float, b: float) -> tuple[float, float]:
    """(s, e) with s = fl(a + b) and s + e = a + b exactly (Knuth's TwoSum, no ordering needed)."""
    s = a + b
    bb = s - a
    e = (a - (s - bb)) + (b - bb)
    return s, e


def split(a: float) -> tuple[float, float]:
    """(hi, lo) with a = hi + lo exactly, each of at most 26 significant bits (Veltkamp; |a| <= 2^996)."""
    c = SPLITTER * a
    hi = c - (c - a)
    return hi, a - hi


def two_prod(a: float, b: float) -> tuple[float, float]:
    """(p, e) with p = fl(a b) and p + e = a b exactly (Dekker), when no partial product under- or overflows."""
    a_hi, a_lo = split(a)
    b_hi, b_lo = split(b)
    p = a * b
    e = ((((a_hi * b_hi) - p) + (a_hi * b_lo)) + (a_lo * b_hi)) + (a_lo * b_lo)
    return p, e


def quotient(n: float, nt: float, d_hi: float, d_lo: float) -> tuple[float, float]:
    """(v, dv): v = fl(n / d_hi) and v + dv = (n + nt) / (d_hi + d_lo) to about 2^-100 relative, for d_hi > 0 and
    tails |nt| <= ulp n, |d_lo| <= ulp d_hi: the remainder n - v d_hi is exact (v d_hi by two_prod, then Sterbenz)."""
    v = n / d_hi
    p_hi, p_lo = two_prod(v, d_hi)
    dv = ((((n - p_hi) - p_lo) + nt) - (v * d_lo)) / d_hi
    return v, dv


def reduce_quadrant(ax: float) -> tuple[int, float, float]:
    """For 0 <= ax <= SIN_COS_MAX: (q, r, t) with ax = k pi/2 + r + t, q = k mod 4, |r| <= pi/4 + 1 ulp,
    k = trunc(ax 2/pi + 1/2) (a conversion of a non-negative double below 653: the same integer in C).
    ax - k PIO2_1 is exact (Sterbenz), k PIO2_1 and k PIO2_2 are exact (33 + 10 bits)."""
    kf = (ax * TWO_OVER_PI) + 0.5
    k = int(kf)
    fk = float(k)
    r1 = ax - (fk * PIO2_1)
    r2, e2 = two_sum(r1, -(fk * PIO2_2))
    r, t = two_sum(r2, e2 - (fk * PIO2_3))
    return k % 4, r, t


def sin_cos_kernel(r: float, t: float) -> tuple[float, float]:
    """(sin(r + t), cos(r + t)) for |r| <= 0.7854 and |t| <= 1 ulp of r: the polynomials in z = r*r,
    t entering by its first-order terms t cos r ~ t (1 - z/2) and -t sin r ~ -t r. cos keeps
    w = 1 - z/2 and its rounding error (1 - w) - z/2 (exact) apart until the last addition."""
    z = r * r
    hz = 0.5 * z
    w = 1.0 - hz
    s = r + (((r * z) * horner(SIN_POLY, z)) + (t * w))
    c = w + ((((1.0 - w) - hz) + ((z * z) * horner(COS_POLY, z))) - (r * t))
    return s, c


def sin_cos(x: float) -> tuple[float, float]:
    """(sin x, cos x), each within 1 ulp, for |x| <= SIN_COS_MAX; (NaN, NaN) outside or for NaN.
    sin is odd and cos even by construction (the work is done on |x|); sin(-0) = -0."""
    ax = -x if x < 0.0 else x
    s = math.nan
    c = math.nan
    if ax < TINY:
        s = x
        c = 1.0
    elif ax <= SIN_COS_MAX:
        q, r, t = (0, ax, 0.0) if ax <= PIO4 else reduce_quadrant(ax)
        ks, kc = sin_cos_kernel(r, t)
        if q == 0:
            s, c = ks, kc
        elif q == 1:
            s, c = kc, -ks
        elif q == 2:
            s, c = -ks, -kc
        else:
            s, c = -kc, ks
        if x < 0.0:
            s = -s
    return s, c


def atan_kernel(v: float, dv: float) -> float:
    """atan(v + dv) for |v| <= 7/16, |dv| <= 1 ulp of v: v + v z P_atan(z), z = v*v, and dv by its
    first-order term dv/(1 + z) ~ dv (1 - z)."""
    z = v * v
    return v + (((v * z) * horner(ATAN_POLY, z)) + (dv * (1.0 - z)))


def atan2(y: float, x: float) -> float:
    """The angle of (x, y) in [-pi, pi], for |x|, |y| <= ATAN2_MAX (NaN outside). From the smaller and
    the larger of |x|, |y| (u = small/big in [0, 1] picks the interval): atan u, atan(1/2) +
    atan((2u - 1)/(2 + u)) or pi/4 + atan((u - 1)/(u + 1)), the quotient formed from |x|, |y| with
    an exact numerator and carried with its remainder; then the octant's offset (ATAN2_OFF_*) is
    added once, at the end. Zeros: atan2(+-0, x >= 0) = +-0, atan2(+-0, x < 0) = +pi, atan2(0, -0) = 0
    (libm: -pi for y = -0, x < 0, and pi for x = -0): no sign of zero is read (the projection never
    passes a zero y with x <= 0)."""
    return atan2_tail(y, x, 0.0)


def atan2_tail(y: float, x: float, xt: float) -> float:
    """atan2(y, x + xt) for a tail |xt| <= ulp x (0 unless x > 0; asin's): as atan2, the tail carried into
    the quotient (bt or st: the tail of big or of small)."""
    ax = -x if x < 0.0 else x
    ay = -y if y < 0.0 else y
    a = math.nan
    if (ax <= ATAN2_MAX) and (ay <= ATAN2_MAX):
        swap = ay > ax
        big = ay if swap else ax
        small = ax if swap else ay
        st = xt if swap else 0.0
        bt = 0.0 if swap else xt
        j = (2 if x < 0.0 else 0) + (1 if swap else 0)
        i = 0
        k = small                               # a zero when small or big is 0 (both zero: 0)
        if (big > 0.0) and (small > 0.0):
            u = small / big
            if u < ATAN_B1:
                v, dv = quotient(small, st, big, bt)
            elif u < ATAN_B2:
                i = 1
                d_hi, d_lo = two_sum(2.0 * big, small)
                v, dv = quotient((2.0 * small) - big, (2.0 * st) - bt, d_hi, d_lo + ((2.0 * bt) + st))
            else:
                i = 2
                d_hi, d_lo = two_sum(small, big)
                v, dv = quotient(small - big, st - bt, d_hi, d_lo + (st + bt))
            k = atan_kernel(v, dv)
        n = (4 * i) + j
        if n == 0:
            a = k                               # offset 0: k itself (its sign of zero kept)
        elif (j == 0) or (j == 3):
            a = ATAN2_OFF_HI[n] + (ATAN2_OFF_LO[n] + k)
        else:
            a = ATAN2_OFF_HI[n] + (ATAN2_OFF_LO[n] - k)
        if y < 0.0:
            a = -a
    return a


def asin(a: float) -> float:
    """asin a in [-pi/2, pi/2] for |a| <= 1 (NaN outside): atan2(a, sqrt(q)), q = 1 - a^2 formed as q_hi + q_lo
    ((1 - |a|)(1 + |a|) for |a| >= 1/2, 1 - a a below: exact products and sums), sqrt(q_hi) carried with its
    tail ((q_hi - x^2) + q_lo) / 2x."""
    r = math.nan
    if (a >= -1.0) and (a <= 1.0):
        aa = -a if a < 0.0 else a
        if aa >= 0.5:
            d = 1.0 - aa
            s_hi, s_lo = two_sum(1.0, aa)
            q_hi, q_lo = two_prod(d, s_hi)
            q_lo = q_lo + (d * s_lo)
        else:
            p, pe = two_prod(aa, aa)
            q_hi, e = two_sum(1.0, -p)
            q_lo = e - pe
        x = math.sqrt(q_hi)
        xt = 0.0
        if x > 0.0:
            x_hi, x_lo = two_prod(x, x)
            xt = (((q_hi - x_hi) - x_lo) + q_lo) / (2.0 * x)
        r = atan2_tail(a, x, xt)
    return r
