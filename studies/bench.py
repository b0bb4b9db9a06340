"""`make bench`: one run, wall-clock medians side by side (noisy on a shared machine; decisions
were made on callgrind instruction counts).

 1. Peer table: the C core (spec large) against pyastar2d and tcod A* (solve only, the N x N weight
    grid made beforehand) on the same grid, N = 21, 65, 129, 255, two layouts (five cells, 30 cells);
    the Python reference where it is quick enough; larcfm reRouteWx when build/larcfm/bench exists.
    larcfm: NASA's ACCoRD library (github:nasa/icarous Modules/ACCoRD, `make larcfm-src bench-larcfm`), bench only;
    whether its route intrudes a cell, and how deep, is checked by the harness's own geometry, not larcfm's.
 2. The §4.11 default scenario (bench_scenario(): the §4.11 leg, 10 octagonal cells of 8 vertices near
    it, 3 forecasts, cells drifting 50 km/h, lon/lat): Python reference / C core, wxavoid.pywrap.plan(engine="c")
    end to end / C core, wxavoid.pywrap.plan_many and wxavoid.pywrap.plan_arrays throughput (plans/s on one core);
    then the same ratios on examples/thesis_4_11.json (the §4.11 leg with its one cell).
    Each ratio is paired (paired_times): the median of ratios taken within rounds, with their range.
 3. The fitted exponent of C time in expanded states; the worst case found and the bound 3n^2+1.
 4. A* and the column sweep side by side (search_table()): the C core of each search on the peer layouts,
    N = 21 .. 255 (A*: spec default up to its 65 nodes, then large_astar, studies/large_astar.toml, which
    `make bench` builds as a user spec; sweep: spec large), medians, states expanded / evaluated, costs.

`python -m studies.bench ratios` prints part 2 only. Peers come from requirements-bench.txt
(bench only). The first line gives the machine's measured
load average and core count (medians are noisy when the load nears the core count)."""

from __future__ import annotations

import json
import math
import os
import statistics
import subprocess
import sys
import time
import timeit
from pathlib import Path
from typing import Any, Callable

import numpy as np

import wxavoid.pywrap
from wxavoid.spec.core.frame import Aeqd
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.core.scenario import parse_scenario
from studies.peers import layouts, worst

ROOT = Path(__file__).resolve().parents[1]
SIZES = (21, 65, 129, 255)
ASTAR_LARGE = "large_astar"
"""The A* core of the large sizes (studies/large_astar.toml, a user spec `make bench` builds)."""


def bench_scenario(seed: int = 7, n_cells: int = 10, n_vertices: int = 8) -> dict[str, Any]:
    src, dst = (9.2, 47.5), (12.0, 50.0)
    proj = Aeqd.at_midpoint(src, dst, SPECS["default"].earth_radius_m)
    (sx, sy), (tx, ty) = proj.forward(*src), proj.forward(*dst)
    L = math.hypot(tx - sx, ty - sy)
    ux, uy = (tx - sx) / L, (ty - sy) / L
    rng = np.random.default_rng(seed)
    dt = 225.2                           # s, about dT of this leg at 180 kt
    v = 50.0 / 3.6                       # m/s
    sets: list[list[dict[str, list[float]]]] = [[], [], []]
    for _ in range(n_cells):
        along = rng.uniform(0.1, 0.9) * L
        lateral = rng.uniform(-30e3, 30e3)
        r = rng.uniform(8e3, 22e3)
        heading = rng.uniform(0, 2 * math.pi)
        cx, cy = sx + along * ux + lateral * uy, sy + along * uy - lateral * ux
        for k in range(3):
            ox, oy = cx + (k + 1) * dt * v * math.cos(heading), cy + (k + 1) * dt * v * math.sin(heading)
            ring = [proj.inverse(ox + r * math.cos(2 * math.pi * i / n_vertices + 0.1),
                                 oy + r * math.sin(2 * math.pi * i / n_vertices + 0.1)) for i in range(n_vertices)]
            sets[k].append({"lon": [p[0] for p in ring], "lat": [p[1] for p in ring]})
    return {"source": list(src), "target": list(dst), "speed_kt": 180, "forecasts": sets}


def as_arrays(docs: list[dict[str, Any]]) -> dict[str, Any]:
    """Scenario dicts sharing frame, params and speed_kt, without active/previous -> the keyword
    arguments of wxavoid.pywrap.plan_arrays (cells padded to the largest count in the batch)."""
    frame = docs[0].get("frame", "geo")
    kx, ky = ("lon", "lat") if frame == "geo" else ("x", "y")
    f_n = max(len(d["forecasts"]) for d in docs)
    c_n = max((len(ws) for d in docs for ws in d["forecasts"]), default=0)
    v_n = max((len(c[kx]) for d in docs for ws in d["forecasts"] for c in ws), default=0)
    cells = np.zeros((len(docs), f_n, c_n, v_n, 2))
    n_forecasts = np.array([len(d["forecasts"]) for d in docs], dtype=np.int64)
    n_cells = np.zeros((len(docs), f_n), dtype=np.int64)
    n_vertices = np.zeros((len(docs), f_n, c_n), dtype=np.int64)
    for b, d in enumerate(docs):
        assert d.get("frame", "geo") == frame and d.get("params") == docs[0].get("params") \
            and d.get("speed_kt") == docs[0].get("speed_kt") and "active" not in d and "previous" not in d
        for k, ws in enumerate(d["forecasts"]):
            n_cells[b, k] = len(ws)
            for c, cell in enumerate(ws):
                m = len(cell[kx])
                n_vertices[b, k, c] = m
                cells[b, k, c, :m, 0], cells[b, k, c, :m, 1] = cell[kx], cell[ky]
    return {"source": np.array([d["source"] for d in docs], dtype=float),
            "target": np.array([d["target"] for d in docs], dtype=float), "cells": cells, "n_forecasts": n_forecasts,
            "n_cells": n_cells, "n_vertices": n_vertices, "frame": frame, "params": docs[0].get("params"),
            "speed_kt": docs[0].get("speed_kt")}


def machine() -> str:
    """The measured load average and the core count (a shared machine's timings depend on both)."""
    one, five, fifteen = os.getloadavg()
    return (f"machine: load average {one:.2f} / {five:.2f} / {fifteen:.2f} (1 / 5 / 15 min) on {os.cpu_count()} cores"
            + (": loaded, medians are noisy" if one > 0.5 * (os.cpu_count() or 1) else ""))


def scenario_ratios(title: str, doc: dict[str, Any], batch_size: int = 2000) -> bool:
    """Print the C core, Python reference / core, end to end / core and the batch throughputs for
    one scenario; True when the C and Python results are equal. Each ratio is the median of ratios
    taken within rounds (paired_times), with their range."""
    eng = wxavoid.pywrap.c_engine("default")
    eng.fill(parse_scenario(doc, SPECS["default"]))
    assert eng.run() == 0
    expanded = int(eng.result.expanded)
    same = wxavoid.pywrap.plan(doc, engine="c") == wxavoid.pywrap.plan(doc, engine="python")
    t = paired_times({"core": eng.run, "py": lambda: wxavoid.pywrap.plan(doc, engine="python"),
                      "api": lambda: wxavoid.pywrap.plan(doc, engine="c"),
                      "nw": lambda: wxavoid.pywrap.plan(doc, engine="c", warnings=False)}, rounds=31, budget_s=0.02)
    batch = [doc] * batch_size
    fns: dict[str, Callable[[], Any]] = {"core": eng.run, "many": lambda: wxavoid.pywrap.plan_many(batch)}
    suffix = {"many": ""}
    if "active" not in doc and "previous" not in doc:
        arrays = as_arrays(batch)
        out = wxavoid.pywrap.plan_arrays(**arrays)
        one = wxavoid.pywrap.plan(doc, engine="c", warnings=False)
        same_arrays = bool((out["status"] == 0).all()) and out["path"][0, :out["n_path"][0]].tolist() == one["path"]
        fns["arrays"] = lambda: wxavoid.pywrap.plan_arrays(**arrays)
        suffix["arrays"] = f"   (same plans: {same_arrays})"
        same = same and same_arrays
    tb = paired_times(fns, rounds=5, budget_s=0.2)
    core = statistics.median(t["core"])
    print(f"{title}, {expanded} expanded, C == Python: {same}")
    print(f"  C core wxa_plan()                 : {core * 1e6:8.2f} µs")
    for name, label, what in (("py", "Python reference", "ratio"), ("api", "wxavoid.pywrap.plan(engine='c')", "end to end / core"),
                              ("nw", "wxavoid.pywrap.plan(..., warnings=False)", "end to end / core")):
        print(f"  {label:34s}: {statistics.median(t[name]) * 1e6:8.2f} µs   {what} {paired_ratio(t[name], t['core'])}")
    for name in suffix:
        per = [x / batch_size for x in tb[name]]
        m = statistics.median(per)
        label = f"wxavoid.pywrap.plan_{name} ({batch_size})"
        print(f"  {label:34s}: {m * 1e6:8.2f} µs/plan = {1.0 / m:,.0f} plans/s"
              f" (rounds {1.0 / max(per):,.0f}–{1.0 / min(per):,.0f}); per plan / core "
              f"{paired_ratio(per, tb['core'])}{suffix[name]}")
    return same


def paired_times(fns: dict[str, Callable[[], Any]], rounds: int = 7, budget_s: float = 0.08) -> dict[str, list[float]]:
    """One call's time of each function in each of `rounds` rounds, the functions measured in turn
    within a round (a batch of about budget_s each): a ratio taken within a round compares calls
    made at one machine speed (this VM's speed drifts by tens of per cent from minute to minute)."""
    numbers = {name: batch_number(fn, budget_s) for name, fn in fns.items()}
    out: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(rounds):
        for name, fn in fns.items():
            out[name].append(timeit.timeit(fn, number=numbers[name]) / numbers[name])
    return out


def paired_ratio(num: list[float], den: list[float]) -> str:
    """The median of the per-round ratios num[i] / den[i], and their range."""
    r = [a / b for a, b in zip(num, den)]
    return f"{statistics.median(r):6.2f}x (rounds {min(r):.2f}–{max(r):.2f})"


def ratios() -> bool:
    """The §4.11 lines: bench_scenario() (the issue's default scenario), then examples/thesis_4_11.json."""
    same = scenario_ratios("§4.11 default scenario (bench_scenario(): 10 cells x 8 vertices x 3 forecasts, lon/lat)",
                           bench_scenario())
    doc = json.loads((ROOT / "examples" / "thesis_4_11.json").read_text())
    return scenario_ratios("§4.11 leg of examples/thesis_4_11.json (1 cell, 1 weather set)", doc) and same


def batch_number(fn: Callable[[], Any], budget_s: float) -> int:
    """How many calls of fn fill about budget_s (at least one), from one timed call."""
    t0 = time.perf_counter()
    fn()
    return max(1, int(budget_s / max(time.perf_counter() - t0, 1e-7)))


def median_time(fn: Callable[[], Any], budget_s: float = 0.4, repeat: int = 7) -> float:
    """Median over `repeat` batches of one call's time; the batch size fills budget_s / repeat."""
    number = batch_number(fn, budget_s / repeat)
    return statistics.median(timeit.repeat(fn, number=number, repeat=repeat)) / number


def peers() -> dict[str, Callable[[np.ndarray, int], Callable[[], Any]]]:
    out: dict[str, Callable[[np.ndarray, int], Callable[[], Any]]] = {}
    try:
        import pyastar2d

        def pya(w: np.ndarray, n: int) -> Callable[[], Any]:
            mid = (n - 1) // 2
            return lambda: pyastar2d.astar_path(w, (0, mid), (n - 1, mid), allow_diagonal=True)
        out["pyastar2d"] = pya
    except ImportError:
        pass
    try:
        import tcod.path

        def tc(w: np.ndarray, n: int) -> Callable[[], Any]:
            mid = (n - 1) // 2
            astar = tcod.path.AStar(w.astype(np.int32), diagonal=1.41)
            return lambda: astar.get_path(0, mid, n - 1, mid)
        out["tcod"] = tc
    except ImportError:
        pass
    return out


def larcfm(cells: list, n: int) -> tuple[float, bool, float] | None:
    """build/larcfm/bench (studies/peers/larcfm_bench.cpp): (s per reroute, route intrudes a cell, deepest
    intrusion in m), intrusion measured by the harness's own geometry."""
    exe = ROOT / "build" / "larcfm" / "bench"
    if not exe.is_file():
        return None
    lines = [f"{layouts.LEG_M / (n - 1)!r} {layouts.LEG_M!r} {len(cells)}"]
    for c in cells:
        pts = layouts.to_metres(c)
        lines.append(f"{len(pts)} " + " ".join(f"{x!r} {y!r}" for x, y in pts))
    out = subprocess.run([str(exe)], input="\n".join(lines) + "\n", capture_output=True, text=True, timeout=600)
    if out.returncode != 0:
        return None
    r = json.loads(out.stdout)
    return float(r["s_per_reroute"]), bool(r["intrudes"]), float(r.get("max_depth_m", 0.0))


def peer_table() -> tuple[list[str], dict[str, list[tuple[int, float]]]]:
    """Markdown rows; "C through weather": the C route has a move costing the weather factor W (yes/no)."""
    eng = wxavoid.pywrap.c_engine("large")
    rows, fits = [], {}
    ps = peers()
    have_larc = (ROOT / "build" / "larcfm" / "bench").is_file()
    head = "| layout | N | C core (large: sweep) | C through weather | " + " | ".join(ps) + \
        (" | larcfm reRouteWx |" if have_larc else " |") + " Python ref | states evaluated | ns/state |"
    rows += [head, "|" + " --- |" * (head.count("|") - 1)]
    for name, cells in layouts.LAYOUTS.items():
        fits[name] = []
        for n in SIZES:
            doc = layouts.scenario(cells, n)
            eng.fill(parse_scenario(doc, SPECS["large"]))
            assert eng.run() == 0 and int(eng.result.n) == n
            e = int(eng.result.expanded)
            thru = "yes" if int(eng.result.through_weather) else "no"
            t_c = median_time(eng.run)
            w = layouts.weight_grid(cells, n)
            t_peers = [median_time(mk(w, n)) for mk in ps.values()]
            t_py = median_time(lambda: wxavoid.pywrap.plan(doc, engine="python", spec="large"), budget_s=1.0, repeat=3) \
                if n <= 65 else None
            cols = [f"{t * 1e6:.1f} µs" for t in t_peers]
            if have_larc:
                lr = larcfm(cells, n) if n <= 129 else None
                cols.append("–" if lr is None else
                            f"{lr[0] * 1e6:,.0f} µs" + (f" (intrudes {lr[2]:,.0f} m)" if lr[1] else " (no intrusion)"))
            rows.append(f"| {name} | {n} | {t_c * 1e6:.1f} µs | {thru} | " + " | ".join(cols) +
                        f" | {'–' if t_py is None else f'{t_py * 1e3:.2f} ms'} | {e:,} | {t_c * 1e9 / e:.0f} |")
            fits[name].append((e, t_c))
    return rows, fits


def astar_spec(n: int) -> str | None:
    """The A* spec for an N-node grid: default when it fits, else large_astar when built (make bench)."""
    if n <= SPECS["default"].max_grid_side:
        return "default"
    return ASTAR_LARGE if ASTAR_LARGE in SPECS else None


def search_table() -> tuple[list[str], bool]:
    """A* beside the column sweep, C core only, on the peer layouts: medians (median_time), the work
    (A*: states expanded; sweep: states evaluated) and the costs; the flag: the sweep never costs more."""
    sweep_eng = wxavoid.pywrap.c_engine("large")
    head = "| layout | N | A* median | sweep median | sweep / A* | A* expanded | sweep evaluated | cost A* - sweep (ulp) | same path |"
    rows, ok = [head, "|" + " --- |" * (head.count("|") - 1)], True
    for name, cells in layouts.LAYOUTS.items():
        for n in SIZES:
            doc = layouts.scenario(cells, n)
            sweep_eng.fill(parse_scenario(doc, SPECS["large"]))
            assert sweep_eng.run() == 0 and int(sweep_eng.result.n) == n
            t_s, e_s = median_time(sweep_eng.run), int(sweep_eng.result.expanded)
            s_res = wxavoid.pywrap.plan(doc, engine="c", spec="large", warnings=False)
            spec_a = astar_spec(n)
            if spec_a is None:
                rows.append(f"| {name} | {n} | (make bench builds {ASTAR_LARGE}) | {t_s * 1e6:.1f} µs | – | – | {e_s:,} | – | – |")
                continue
            a_eng = wxavoid.pywrap.c_engine(spec_a)
            a_eng.fill(parse_scenario(doc, SPECS[spec_a]))
            assert a_eng.run() == 0
            t_a, e_a = median_time(a_eng.run), int(a_eng.result.expanded)
            a_res = wxavoid.pywrap.plan(doc, engine="c", spec=spec_a, warnings=False)
            ok &= s_res["cost"] <= a_res["cost"]
            ulps = (a_res["cost"] - s_res["cost"]) / math.ulp(s_res["cost"])
            rows.append(f"| {name} | {n} | {t_a * 1e6:.1f} µs | {t_s * 1e6:.1f} µs | {t_s / t_a:.2f} | {e_a:,} | {e_s:,} | "
                        f"{ulps:g} | {'yes' if a_res['path_nodes'] == s_res['path_nodes'] else 'no'} |")
    return rows, ok


def search_ratio(doc: dict[str, Any], title: str) -> None:
    """One scenario: the C core's median time with A* (spec default) and with the sweep (spec large)."""
    out = []
    for spec in ("default", "large"):
        eng = wxavoid.pywrap.c_engine(spec)
        eng.fill(parse_scenario(doc, SPECS[spec]))
        assert eng.run() == 0
        out.append((median_time(eng.run), int(eng.result.expanded), float(eng.result.cost)))
    (ta, ea, ca), (ts, es, cs) = out
    print(f"{title}: A* {ta * 1e6:.1f} µs ({ea:,} expanded), sweep {ts * 1e6:.1f} µs ({es:,} evaluated), "
          f"sweep / A* {ts / ta:.2f}, cost A* - sweep {ca - cs:g} m")


def exponent(points: list[tuple[int, float]]) -> float:
    x = np.log([p[0] for p in points])
    y = np.log([p[1] for p in points])
    return float(np.polyfit(x, y, 1)[0])


def main(argv: list[str]) -> int:
    """The whole bench; `ratios` as the argument: only the machine line and the §4.11 ratios; `searches`:
    only the machine line and A* beside the column sweep."""
    print(machine())
    if argv == ["ratios"]:
        return 0 if ratios() else 1
    if argv == ["searches"]:
        return 0 if searches() else 1
    rows, fits = peer_table()
    print("\n".join(rows))
    for name, pts in fits.items():
        print(f"fitted exponent of C time in expanded states, layout {name}: {exponent(pts):.3f}")

    same = ratios()

    ns_state = max(t / e for pts in fits.values() for e, t in pts)
    # the A* core of the large sizes (when make bench built it) beside large's sweep: the worst case found
    for spec_name in ("small", "default", "large", *((ASTAR_LARGE,) if ASTAR_LARGE in SPECS else ())):
        big = SPECS[spec_name].max_grid_side > 65
        e, wdoc = worst.search(spec_name, n_random=30 if big else 60, n_hyp=20 if big else 60)
        n = SPECS[spec_name].max_grid_side
        eng_s = wxavoid.pywrap.c_engine(spec_name)
        eng_s.fill(parse_scenario(wdoc, SPECS[spec_name]))
        eng_s.run()
        t_w = median_time(eng_s.run)
        b = worst.bound(n)
        # time per state: the peer table's worst (the sweep of large) for a sweep, this worst case's own for A*
        per = ns_state if SPECS[spec_name].search == "sweep" else t_w / max(e, 1)
        print(f"worst case, spec {spec_name} ({SPECS[spec_name].search}): {e:,} expanded found (grid {int(eng_s.result.n)}), {t_w * 1e6:.0f} µs; "
              f"bound 3n²+1 = {b:,} expansions ≈ {b * per * 1e3:.1f} ms at {per * 1e9:.0f} ns/state")
    same = searches() and same
    return 0 if same else 1


def searches() -> bool:
    """Part 4: A* and the column sweep side by side; True when the sweep never cost more."""
    print("A* and the column sweep (C core; A*: spec default, N > 65 spec large_astar; sweep: spec large):")
    rows, ok = search_table()
    print("\n".join(rows))
    search_ratio(bench_scenario(), "§4.11 default scenario (bench_scenario())")
    search_ratio(json.loads((ROOT / "examples" / "thesis_4_11.json").read_text()), "§4.11 leg of examples/thesis_4_11.json")
    return ok


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
