"""The orientation predicate of the cell geometry, its sign decided exactly (WXA-REQ-037).

orient(a, b, c) is the sign of D = (bx - ax)(cy - ay) - (by - ay)(cx - ax): +1 when c lies left of
the line a->b, -1 right of it, 0 on it. The convex hull, the node test and the segment test
(wxavoid.spec.core.cells) use it and nothing else to compare points with lines, so a rounding error
can no more drop a hull vertex or misplace a point (issue 24: D rounded to 0 popped a strictly
convex point). Only +, -, *, / and comparisons, in an order the C (codegen/templates/planner/
orient.c.j2) repeats operation by operation; the error-free sum and product are trig's (two_sum,
two_prod), written once.

1. Filter. d = fl(fl(fl(bx - ax) fl(cy - ay)) - fl(fl(by - ay) fl(cx - ax))) = fl(t1 - t2). With
   eps = 2^-53, each subtraction is exact or within a relative eps (also below the normal range:
   a sum that underflows is exact), each product within a relative eps plus an absolute 2^-1075
   (gradual underflow), so with T = |t1| + |t2| the error is
       |d - D| <= eps T + phi T + (1 + phi) 2^-1074,  phi = (1 - eps)^-3 - 1 <= 3 eps + 7 eps^2,
   i.e. below (4 eps + 7 eps^2) T + 2.01 * 2^-1075. The bound is computed as
   fl(fl(FILTER_REL fl(|t1| + |t2|)) + FILTER_ABS), at least
   (5 eps T (1 - eps)^2 - 2^-1075 + 2^-1072)(1 - eps) >= (5 eps - 15 eps^2) T + 6.9 * 2^-1075,
   above the error. So |d| > bound gives D's sign; else (d within about 5 eps T of 0) step 2.
2. Exact stage. D = ax by - ax cy + bx cy - bx ay + cx ay - cx by, six products of the inputs,
   each split exactly into p + e (Dekker's product), the terms summed exactly into nonoverlapping
   expansions (Shewchuk's grow-expansion with Knuth's TwoSum: exact in any order, sums neither
   underflow nor overflow here), whose sign is that of the largest nonzero component. A product is
   exact when Dekker's partial products lie on the grid of 2^-1074 (no bit below the least
   subnormal) and nothing overflows. A coordinate of magnitude at least LIFT_BELOW = 2^-485 has its
   last bit at >= 2^-537; one below it (0 included) is lifted, times LIFT = 2^537 (exact: a power
   of two, the result below 2^52), and has its last bit at >= 2^-537 too. So every product of two
   (lifted) coordinates is exact, |coordinates| <= MAX = 2^32 keeping them below 2^104. The
   products of two unlifted coordinates go to the expansion E0 (value V0), the others, times 2^537
   when one factor was lifted, to EH (value 2^1074 VH, with |VH| <= 6 2^32 2^-485 < 2^-450), and
   D = V0 + VH. E0 is compressed (Shewchuk's COMPRESS: its top component approximates V0 to within
   one of its own ulps, every other component is smaller). Its components below SPLIT = 2^-449 in
   magnitude are lifted twice more (below 2^625, exact) into EH. If one was not (at least 2^-449),
   the top is not either, so |V0| > 2^-450 > |VH| and D has V0's sign; else all of E0 went into EH,
   whose sign is then that of 2^1074 D.
   So the sign is exact for every finite input with |coordinates| <= 2^32 (subnormals included).

Everything is a fixed number of operations: loops over the six products and the at most 2 TERMS
components, no recursion, fixed-size lists (the C's arrays)."""

from __future__ import annotations

from wxavoid.spec.core.trig import two_prod, two_sum

FILTER_REL = 5.0 * 2.0 ** -53
"""5 eps: the filter's relative coefficient (the error is below 4 eps + 7 eps^2 of |t1| + |t2|)."""
FILTER_ABS = 2.0 ** -1072
"""The filter's absolute term, 4 least subnormals: covers the products' underflow (2 * 2^-1075) and the
bound's own rounding."""
MAX = 2.0 ** 32
"""The domain of the exact sign: |coordinates| <= 2^32 m (the core's are within about 3e8 m)."""
LIFT_BELOW = 2.0 ** -485
"""Coordinates below it in magnitude (last bits possibly below 2^-537) are lifted in the exact stage."""
LIFT = 2.0 ** 537
"""The lift: a power of two, exact; a lifted coordinate is below 2^52 and has its last bit at >= 2^-537."""
SPLIT = 2.0 ** -449
"""A component of the compressed E0 this large means |V0| > 2^-450 > |VH|: E0 decides; else E0 joins EH."""
TERMS = 12
"""Each expansion of the exact stage takes two terms of each of the six products (EH: and E0's TERMS)."""


def orient(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> int:
    """+1 when c lies left of a->b, -1 right, 0 on the line: the exact sign of
    (bx - ax)(cy - ay) - (by - ay)(cx - ax) (the filter, else the exact stage)."""
    t1 = (bx - ax) * (cy - ay)
    t2 = (by - ay) * (cx - ax)
    d = t1 - t2
    bound = (FILTER_REL * (magnitude(t1) + magnitude(t2))) + FILTER_ABS
    if d > bound:
        s = 1
    elif d < -bound:
        s = -1
    else:
        s = orient_exact(ax, ay, bx, by, cx, cy)
    return s


def magnitude(v: float) -> float:
    """|v| by a comparison (the C's, no libm)."""
    return -v if v < 0.0 else v


def lift(v: float) -> tuple[float, int]:
    """(v 2^537, 1) when |v| < 2^-485 (exact), else (v, 0)."""
    if v > -LIFT_BELOW and v < LIFT_BELOW:
        return v * LIFT, 1
    return v, 0


def orient_exact(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> int:
    """The exact sign of ax by - ax cy + bx cy - bx ay + cx ay - cx by (module docstring, step 2)."""
    xs = (ax, ax, bx, bx, cx, cx)
    ys = (by, -cy, cy, -ay, ay, -by)
    e0 = [0.0] * TERMS
    eh = [0.0] * (2 * TERMS)
    n0 = 0
    nh = 0
    for k in range(6):
        x, kx = lift(xs[k])
        y, ky = lift(ys[k])
        p, err = two_prod(x, y)
        w0 = 1.0 if kx + ky == 0 else 0.0          # the product's weight in E0, 1 or 0
        wh = 0.0 if kx + ky == 0 else (LIFT if kx + ky == 1 else 1.0)     # in EH: 0, 2^537 or 1
        n0 = grow(e0, n0, p * w0)
        n0 = grow(e0, n0, err * w0)
        nh = grow(eh, nh, p * wh)
        nh = grow(eh, nh, err * wh)
    h = [0.0] * TERMS
    m = compress(e0, n0, h)
    big = False
    for i in range(m):
        if h[i] > -SPLIT and h[i] < SPLIT:
            nh = grow(eh, nh, (h[i] * LIFT) * LIFT)   # below 2^625: exact
        else:
            big = True                             # then the top, the largest, is >= SPLIT too
    return expansion_sign(h, m) if big else expansion_sign(eh, nh)


def grow(e: list[float], n: int, b: float) -> int:
    """Add b to the expansion e[0 .. n-1] (nonoverlapping, increasing magnitude, zeros allowed) exactly:
    e[0 .. n] afterwards, the same kind (grow-expansion: a TwoSum through the components); the new count."""
    q = b
    for i in range(n):
        q, h = two_sum(q, e[i])
        e[i] = h
    e[n] = q
    return n + 1


def compress(e: list[float], n: int, h: list[float]) -> int:
    """The expansion e[0 .. n-1] (n >= 1, nonoverlapping, increasing) as h[0 .. m-1], the same value, the
    top h[m-1] within one of its ulps of the value, every other component smaller (Shewchuk's COMPRESS:
    a TwoSum pass from the top down keeping the nonzero tails, then one back up; TwoSum stands in for
    FastTwoSum, whose results it equals where that applies, and the second pass keeps its zero tails
    in place, which changes no value, order or sign); m."""
    g = [0.0] * TERMS
    bottom = n - 1
    q = e[n - 1]
    for i in range(n - 2, -1, -1):
        s, t = two_sum(q, e[i])
        if t != 0.0:
            g[bottom] = s
            bottom = bottom - 1
            q = t
        else:
            q = s
    g[bottom] = q
    top = 0
    for i in range(bottom + 1, n):
        s, t = two_sum(g[i], q)
        h[top] = t
        top = top + 1
        q = s
    h[top] = q
    return top + 1


def expansion_sign(e: list[float], n: int) -> int:
    """The sign of a nonoverlapping expansion: that of its largest nonzero component (the last)."""
    s = 0
    for i in range(n):
        if e[i] > 0.0:
            s = 1
        elif e[i] < 0.0:
            s = -1
    return s
