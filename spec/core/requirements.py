"""The requirement table: one ID and one sentence per planner behaviour.

The code generator writes these IDs into the C trace comments, the tests tag
the IDs they verify (``@pytest.mark.req``), and the traceability check reads
all three. IDs are never reused; a withdrawn requirement keeps its number."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Requirement:
    rid: str
    text: str


REQUIREMENTS: tuple[Requirement, ...] = (
    Requirement("WXA-REQ-001", "Every API function checks its pointer arguments and answers NULL with status null_pointer, changing nothing else."),
    Requirement("WXA-REQ-002", "Every coordinate and parameter is checked to be finite before use; NaN or infinity gives status nonfinite."),
    Requirement("WXA-REQ-003", "Each parameter is checked against the closed or open range stated in the spec; a value outside gives status param_range."),
    Requirement("WXA-REQ-004", "The number of weather sets must be 1..max_forecasts (forecast_count), of cells per set at most max_cells (too_many_cells), of vertices per cell at most max_vertices counting a closing vertex (too_many_vertices)."),
    Requirement("WXA-REQ-005", "A cell ring whose last vertex equals its first has that closing vertex dropped; either orientation is accepted and normalised to counter-clockwise in the leg frame."),
    Requirement("WXA-REQ-006", "A cell must have at least 3 vertices, no zero-length edge, no reversal and non-zero area (else cell_degenerate), turn one way only and wind exactly once (else cell_nonconvex), judged in the frame the cell was given in (lon/lat degrees or local metres); the planner then uses the convex hull of its vertices projected to the leg frame (sorted by (x, y), strictly convex turns only: collinear and repeated points dropped), which has at least 3 vertices and positive area (else cell_degenerate)."),
    Requirement("WXA-REQ-007", "Geographic inputs are longitudes in [-180, 180] and latitudes in [-90, 90] degrees, local inputs |x|, |y| <= 1e8 m; otherwise coordinate_range."),
    Requirement("WXA-REQ-008", "Geographic points are mapped by the spherical azimuthal-equidistant projection (radius earth_radius_m) centred at the great-circle midpoint of source and target; outputs are mapped back by its exact inverse."),
    Requirement("WXA-REQ-009", "The leg frame has its origin at the source, y along source->target and x to the right of track; a leg of zero length gives degenerate_leg."),
    Requirement("WXA-REQ-010", "The grid side is n = max(ceil(L/d_corr)+1, 3) raised to the next odd number, spacing d = L/(n-1); n above max_grid_side gives leg_too_long."),
    Requirement("WXA-REQ-011", "The active waypoint (default: the source) is matched to the nearest grid node within active_tol_m (else active_off_grid) and must reach the target by forward moves (else active_unreachable)."),
    Requirement("WXA-REQ-012", "From a node only forward moves exist: next column, row change -1, 0 or +1 (0 deg or +-45 deg), staying on the grid and inside the cone from which the target is reachable."),
    Requirement("WXA-REQ-013", "The twist cost of a move is sin(theta/2) for the turn angle theta from the incoming move; the first move is measured against previous->active when previous is given, else it costs 0."),
    Requirement("WXA-REQ-014", "The corridor cost of a node is its perpendicular distance from the source-target line divided by d_corr."),
    Requirement("WXA-REQ-015", "The obstacle cost of a move a->b is W when b lies inside or on a cell of the weather set in force for b (node test) or, in the default segment test, when the closed segment a->b touches such a cell; else 1."),
    Requirement("WXA-REQ-016", "Cells whose area is below a_wmin_m2 are ignored by the obstacle test (weather filtering)."),
    Requirement("WXA-REQ-017", "With a previous waypoint and the radar rule on, a node p with (p - (previous + (1+epsilon)(active-previous))) . (active-previous) < 0 makes every move into it cost W."),
    Requirement("WXA-REQ-018", "A node k columns ahead of the active node is judged against weather set min(k, F) of the F sets given (1-based)."),
    Requirement("WXA-REQ-019", "The cost of a move of length l is obst * (1 + zeta_c * corr(b) + zeta_t * twist) * l, evaluated in that order; the path cost is the sum of its move costs."),
    Requirement("WXA-REQ-020", "The planner searches states (node, incoming heading) by the one search its spec names, A* with the Euclidean distance to the target as heuristic (search astar) or the column sweep of WXA-REQ-038 (search sweep), and returns a path of minimum path cost from the active node to the target; a path always exists."),
    Requirement("WXA-REQ-021", "A*'s ties are broken one way in both implementations: OPEN yields the state with the smallest (f, state id), state id = (col*n + row)*4 + heading, successors are generated in row change order -1, 0, +1 and a state's cost is replaced only by a strictly smaller one."),
    Requirement("WXA-REQ-022", "The result holds the path (every node from active to target), the first n_intent nodes after active (planned), the turn points (active, every change of heading, target), the cost, whether any move on the path cost W, the number of states expanded (A*) or evaluated (sweep), the search that planned, n, d and dT."),
    Requirement("WXA-REQ-023", "The time to cross one column is dT = (sqrt(2)*d + d) / (2*v) seconds for speed v."),
    Requirement("WXA-REQ-024", "The radar rule needs a previous waypoint, and a previous waypoint must lie more than active_tol_m from the active node (else its heading is undefined, or its squared length underflows): either failure gives previous_invalid."),
    Requirement("WXA-REQ-025", "The planner uses no dynamic memory, no recursion and no mutable global state; all working storage is the caller's workspace and every loop is bounded by a spec constant."),
    Requirement("WXA-REQ-026", "Inputs are validated in one fixed order (parameters, weather-set count, leg points, cells' counts and coordinates, leg, grid, active, previous, cell shapes) so both implementations name the same first error."),
    Requirement("WXA-REQ-027", "The forecast takes each cell's centroid as its shoelace area centroid relative to vertex 0 (the vertex mean when the area sum is zero), in index order (thesis Alg. 7)."),
    Requirement("WXA-REQ-028", "The forecast pairs each cell of the second scan with the first-scan cell of nearest centroid within gate_mps * T (lowest index on ties, not one-to-one); an unpaired cell gets zero velocity."),
    Requirement("WXA-REQ-029", "Forecast N_t = 1..n moves every vertex of each second-scan cell by (lead + N_t * dT) * v, v = centroid displacement / T, keeping cell and vertex order."),
    Requirement("WXA-REQ-030", "The forecast checks T and dT finite and > 0, lead finite with lead + dT >= 0, the gate > 0 and not NaN, n in 1..max_forecasts, then every cell of scan 1 and scan 2 (counts within the spec, at least 3 vertices, finite), answering a status code."),
    Requirement("WXA-REQ-031", "Every forecast output is finite: a velocity or moved vertex that overflows to infinity or NaN from finite inputs (subnormal T with the gate off, lead = -dT times an infinite velocity, a huge dT) gives forecast_nonfinite instead of ok."),
    Requirement("WXA-REQ-032", "Every input error of a plan or a forecast is located: the result (the forecast's error struct) names the field (source, target, active, previous, frame, each parameter, the weather-set count, forecasts[k], forecasts[k][c], vertex i of it and the axis; the forecast's T, dT, lead, gate, n, scan s, its cell c and vertex i, and the velocity or output vertex that overflowed), the offending value and the limits applied, and both implementations name the same field."),
    Requirement("WXA-REQ-033", "The header states the memory and time budgets of its spec as compile-time constants: sizeof each caller-owned struct (confirmed by the compiler), the worst-case stack per entry point (checked by the stack analysis) and the expansion bound 3n^2+1."),
    Requirement("WXA-REQ-034", "The projection of a geo leg (azimuthal equidistant at the great-circle midpoint of source and target) is available on its own, forward and inverse, with source, target and point checked like the plan's inputs, so forecasts in metres and plans in lon/lat use the same frame."),
    Requirement("WXA-REQ-035", "Every entry point that takes a struct learns, through the header's macros, the spec digest and the struct sizes the caller was compiled with, and answers abi_mismatch without touching any argument when they differ from the library's."),
    Requirement("WXA-REQ-036", "The projection's sin, cos, atan2 and asin are written once (spec/core/trig.py) from fixed polynomial kernels and range reductions using only +, -, *, /, sqrt and comparisons, mirrored operation by operation in the C, which requires FLT_EVAL_METHOD == 0 and is built with -ffp-contract=off; so the projection, and every plan, is the same bits on every C library (no libm trigonometry)."),
    Requirement("WXA-REQ-037", "The convex hull of a cell and both obstacle tests compare a point c with a line a->b by one orientation predicate (spec/core/orient.py, mirrored operation by operation in the C) whose sign is the exact sign of (bx - ax)(cy - ay) - (by - ay)(cx - ax) for every finite input with |coordinates| <= 2^32 m, subnormals included: the rounded determinant decides when it exceeds the forward error bound 5 * 2^-53 (|t1| + |t2|) + 2^-1072 of its two rounded products t1, t2; otherwise the six products of the coordinates (those below 2^-485 scaled by 2^537 first) are summed exactly as floating-point expansions, using only +, -, *, / and comparisons; so the hull holds every vertex of its cell."),
    Requirement("WXA-REQ-038", "The column sweep gives every state (col, row, heading) of columns col0+1 .. n-1, in that order, the least g(pred) + move cost (summed in that order) over its predecessor states (col-1, row-(heading-1), ph) of cost already given whose move is a forward move, taking ph in the order 0, 1, 2, 3 (3: start) and replacing only by a strictly smaller sum, so equal sums keep the lowest predecessor heading; the route ends in the target state of least cost, the lowest incoming heading on equal costs; `expanded` counts the states given a cost."),
)

SEARCH_ONLY: dict[str, str] = {"WXA-REQ-021": "astar", "WXA-REQ-038": "sweep"}
"""Requirements of one search only (wxavoid.spec.core.params.SEARCHES): the generated core of a spec
with the other search neither holds nor traces them."""


def required_ids(search: str) -> set[str]:
    """The requirement IDs the generated core of a spec with this search must trace."""
    return {r.rid for r in REQUIREMENTS if SEARCH_ONLY.get(r.rid, search) == search}

REQ_BY_ID: dict[str, Requirement] = {r.rid: r for r in REQUIREMENTS}


def check_ids(ids: tuple[str, ...] | list[str]) -> None:
    """Raise ValueError when an ID is not in the table (typo guard for traces)."""
    for rid in ids:
        if rid not in REQ_BY_ID:
            raise ValueError(f"trace: unknown requirement ID {rid!r}")
