"""Outward vertex reduction of a convex ring: the result contains the input.

One step removes edge (b, c) of the ring ... a, b, c, d ... by extending the
neighbouring edges a->b and d->c until they meet at p: b and c are replaced by
p, the triangle (b, p, c) is added. The step taken is the one adding the least
area; an edge whose neighbours do not meet ahead (their turns add up to 180
degrees or more) cannot be removed. The ring stays convex: every kept edge
keeps its line, only its end moves outward along it."""

from __future__ import annotations

import numpy as np

MIN_VERTICES = 4    # a convex ring cannot always be grown into a triangle by extending edges


def _cross(ux: np.ndarray, uy: np.ndarray, vx: np.ndarray, vy: np.ndarray) -> np.ndarray:
    return ux * vy - uy * vx


def _removal_costs(ring: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Added area and new vertex p for removing each edge (i, i+1) of a CCW ring."""
    a = np.roll(ring, 1, axis=0)
    b = ring
    c = np.roll(ring, -1, axis=0)
    d = np.roll(ring, -2, axis=0)
    ux, uy = b[:, 0] - a[:, 0], b[:, 1] - a[:, 1]
    wx, wy = d[:, 0] - c[:, 0], d[:, 1] - c[:, 1]
    den = _cross(ux, uy, wx, wy)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):   # parallel neighbours: t = inf
        t = _cross(c[:, 0] - b[:, 0], c[:, 1] - b[:, 1], wx, wy) / den
        px, py = b[:, 0] + t * ux, b[:, 1] + t * uy
        area = 0.5 * _cross(px - b[:, 0], py - b[:, 1], c[:, 0] - b[:, 0], c[:, 1] - b[:, 1])
    ok = (den > 0.0) & (t >= 0.0) & np.isfinite(area)
    cost = np.where(ok, np.abs(area), np.inf)
    return cost, np.stack([px, py], axis=1)


def reduce_outward(ring: np.ndarray, max_vertices: int) -> np.ndarray:
    """A convex CCW ring (k, 2), no closing vertex, grown to at most `max_vertices` vertices."""
    if max_vertices < MIN_VERTICES:
        raise ValueError(f"max_vertices: {max_vertices} < {MIN_VERTICES}")
    pts = np.asarray(ring, dtype=np.float64).copy()
    while pts.shape[0] > max_vertices:
        cost, newp = _removal_costs(pts)
        i = int(np.argmin(cost))
        if not np.isfinite(cost[i]):
            raise ValueError("ring: no edge can be removed outward (is it convex and counter-clockwise?)")
        j = (i + 1) % pts.shape[0]
        pts[i] = newp[i]
        pts = np.delete(pts, j, axis=0)
    return pts
