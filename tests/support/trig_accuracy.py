"""Errors of wxavoid.spec.core.trig in ulps against mpmath (200 bits), and the inputs that matter most.

`python -m tests.support.trig_accuracy [N] [SEED]` prints the largest error of each function over N
random inputs (uniform over each domain and log-uniform in magnitude) and over the edge points."""

from __future__ import annotations

import math
import random
import sys
from collections.abc import Callable, Iterator

import mpmath as mp

from wxavoid.spec.core import trig

PREC = 200


def ulps(got: float, exact: mp.mpf) -> float:
    """|got - exact| in units of the last place of exact's binade (the smaller ulp at a power of two)."""
    with mp.workprec(PREC):
        if exact == 0:
            return 0.0 if got == 0.0 else math.inf
        _, e = mp.frexp(exact)
        ulp = mp.ldexp(1, max(int(e) - 53, -1074))
        return float(abs(mp.mpf(got) - exact) / ulp)


def _sin(x: float) -> float:
    return trig.sin_cos(x)[0]


def _cos(x: float) -> float:
    return trig.sin_cos(x)[1]


FUNCTIONS: dict[str, tuple[Callable[..., float], Callable[..., mp.mpf]]] = {
    "sin": (_sin, mp.sin), "cos": (_cos, mp.cos), "atan2": (trig.atan2, mp.atan2), "asin": (trig.asin, mp.asin)}


def error(name: str, *args: float) -> float:
    """The error of one call, in ulps."""
    f, ref = FUNCTIONS[name]
    with mp.workprec(PREC):
        return ulps(f(*args), ref(*(mp.mpf(a) for a in args)))


def edge_points() -> Iterator[tuple[str, tuple[float, ...]]]:
    """(function, args): zeros, tiny arguments, the ends of each domain, every quadrant boundary k pi/2
    (the doubles on both sides) and odd multiples of pi/4 up to SIN_COS_MAX, atan2's interval bounds and
    octant diagonals, asin near +-1 and +-1/2."""
    with mp.workprec(PREC):
        xs = [0.0, -0.0, 5e-324, 1e-300, trig.TINY, math.nextafter(trig.TINY, 0.0), 1e-9, trig.PIO4,
              math.nextafter(trig.PIO4, 1.0), trig.SIN_COS_MAX, math.nextafter(trig.SIN_COS_MAX, 0.0)]
        for k in range(1, int(2 * trig.SIN_COS_MAX / math.pi) + 1):
            for m in (2 * k, 2 * k - 1):                 # k pi/2 and the odd multiples of pi/4 between
                v = float(mp.pi * m / 4)
                if v <= trig.SIN_COS_MAX:
                    xs += [v, math.nextafter(v, 0.0), math.nextafter(v, math.inf)]
        for x in xs:
            for s in (x, -x):
                yield "sin", (s,)
                yield "cos", (s,)
    for b in (trig.ATAN_B1, trig.ATAN_B2, 1.0, 0.5, 1e-20):
        for v in (b, math.nextafter(b, 0.0), math.nextafter(b, 2.0)):
            for y, x in ((v, 1.0), (1.0, v), (-v, 1.0), (v, -1.0), (-1.0, -v), (v * 3e7, 3e7)):
                yield "atan2", (y, x)
    for y, x in ((1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0), (1e-300, 1.0), (1.0, 1e-300),
                 (trig.ATAN2_MAX, trig.ATAN2_MAX), (trig.ATAN2_MAX, 1.0), (-trig.ATAN2_MAX, -1e-100)):
        yield "atan2", (y, x)
    for a in (0.0, 1e-300, 1e-9, 0.5, math.nextafter(0.5, 0.0), 1.0, math.nextafter(1.0, 0.0), 1.0 - 2 ** -30,
              0.9999, 0.7071067811865476):
        yield "asin", (a,)
        yield "asin", (-a,)


def random_points(n: int, seed: int) -> Iterator[tuple[str, tuple[float, ...]]]:
    """n draws of each function's arguments."""
    rng = random.Random(seed)
    for i in range(n):
        x = rng.uniform(-trig.SIN_COS_MAX, trig.SIN_COS_MAX) if i % 2 else rng.choice((1, -1)) * 10 ** rng.uniform(-9, 1.4)
        yield "sin", (x,)
        yield "cos", (x,)
        yield "atan2", tuple(rng.choice((1, -1)) * 10 ** rng.uniform(-6, 9) for _ in range(2))
        a = rng.uniform(-1.0, 1.0) if i % 2 else rng.choice((1, -1)) * (1.0 - rng.random() ** 4)
        yield "asin", (a,)


def worst(points: Iterator[tuple[str, tuple[float, ...]]]) -> dict[str, tuple[float, tuple[float, ...]]]:
    """The largest error of each function and where."""
    out: dict[str, tuple[float, tuple[float, ...]]] = {}
    for name, args in points:
        e = error(name, *args)
        if name not in out or e > out[name][0]:
            out[name] = (e, args)
    return out


def main(argv: list[str]) -> None:
    n = int(argv[0]) if argv else 20000
    seed = int(argv[1]) if len(argv) > 1 else 1
    for label, pts in (("edge points", edge_points()), (f"{n} random draws (seed {seed})", random_points(n, seed))):
        print(label)
        for name, (e, args) in sorted(worst(pts).items()):
            print(f"  {name:6s} max {e:.3f} ulp at {', '.join(repr(a) for a in args)}")


if __name__ == "__main__":
    main(sys.argv[1:])
