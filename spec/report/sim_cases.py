"""§4.4-§4.7 and §4.11: the closed-loop cases (wxavoid.spec.sim), flown with the
simulator passed in (`Context.simulate(scn, algorithm=...)`)."""

from __future__ import annotations

import math
from typing import Any

from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.core.params import DEFAULT_SPEC, KT_TO_MPS
from wxavoid.spec.draw.panels import plot_curves
from wxavoid.spec.draw.runs import run_figure
from wxavoid.spec.report.suite import CaseResult, Context, load
from wxavoid.spec.sim.scenario import parse_sim_scenario


def _fly(ctx: Context, doc: dict[str, Any], **cfg: Any) -> Any:
    scn = parse_sim_scenario(doc).with_config(**cfg)
    return ctx.simulate(scn)


def _row(label: str, res: Any) -> dict[str, Any]:
    s = res.summary
    ahead = [e["reported_ahead_s"] for e in s["intent"] if e["frozen_at_s"] > 0.0]
    return {"run": label, "status": s["status"], "entries": s["cell_entries"],
            "time in weather s": round(s["time_in_weather_s"], 1),
            "max corridor violation km": round(s["max_corridor_violation_m"] / 1000.0, 2),
            "path / direct": round(s["path_ratio"], 4), "heading changes": s["heading_changes"],
            "blind waypoints": s["blind_waypoints"],
            "T_intent min": round(sum(ahead) / len(ahead) / 60.0, 2) if ahead else None}


def _picture(ctx: Context, res: Any, name: str, title: str) -> Any:
    return run_figure(ctx.fig(name), res, title=title, dpi=ctx.dpi)


def case_4_4(ctx: Context) -> CaseResult:
    r = CaseResult("4_04_weather_data", "4.4", "Effect of weather data: ground-service sampling, radar range",
                   "wxavoid figures --case 4.4",
                   thesis="§4.4.1: with 15-min OPERA snapshots the RPA finds itself inside a new cell (Fig. 55); "
                          "§4.4.2: without the radar limit the planned waypoint falls where the radar cannot see; "
                          "with it, in the feasible half-plane (Fig. 56)")
    doc = load("4_04_1_ground_sampling")
    runs = {s: _fly(ctx, doc, sensor=s) for s in ("ground", "radar", "truth")}
    for s, res in runs.items():
        r.rows.append(_row(f"§4.4.1 sensor {s}", res))
    r.check("§4.4.1 ground service: the aircraft enters the cell that appeared after a snapshot",
            runs["ground"].summary["cell_entries"] >= 1)
    r.check("§4.4.1 radar (real time) and truth: no entry", all(runs[s].summary["cell_entries"] == 0 for s in ("radar", "truth")))
    r.figures.append(_picture(ctx, runs["ground"], "4_04_1_ground", "§4.4.1 ground service, 15-min snapshots"))
    doc = load("4_04_2_radar_range")
    off, on = _fly(ctx, doc, radar_rule=False), _fly(ctx, doc, radar_rule=True)
    r.rows += [_row("§4.4.2 radar, half-plane rule off", off), _row("§4.4.2 radar, half-plane rule on", on)]
    r.check("§4.4.2 rule off: a waypoint planned outside the radar's view, and weather met",
            off.summary["blind_waypoints"] >= 1 and off.summary["time_in_weather_s"] > 0.0)
    r.check("§4.4.2 rule on: no blind waypoint, no weather", on.summary["blind_waypoints"] == 0
            and on.summary["time_in_weather_s"] == 0.0)
    r.figures.append(_picture(ctx, off, "4_04_2_radar_rule_off", "§4.4.2 radar, rule off"))
    r.figures.append(_picture(ctx, on, "4_04_2_radar_rule_on", "§4.4.2 radar, rule on"))
    return r


def case_4_5(ctx: Context) -> CaseResult:
    r = CaseResult("4_05_forecast", "4.5", "Forecasting: one and several moving cells", "wxavoid figures --case 4.5",
                   thesis="without forecast the RPA enters the moving cell(s) (Figs 57(b), 58); with forecast it "
                          "avoids them (Figs 57(d), 59)")
    for key, name in (("4_05_1_one_moving_cell", "one cell"), ("4_05_2_several_moving_cells", "four cells")):
        doc = load(key)
        off, on = _fly(ctx, doc, forecast=False), _fly(ctx, doc, forecast=True)
        r.rows += [_row(f"{name}, forecast off", off), _row(f"{name}, forecast on", on)]
        r.check(f"{name}: entered without forecast", off.summary["cell_entries"] >= 1)
        r.check(f"{name}: avoided with forecast", on.summary["cell_entries"] == 0 and on.summary["time_in_weather_s"] == 0.0)
        r.figures.append(_picture(ctx, off, f"{key}_forecast_off", f"§4.5 {name}, forecast off"))
        r.figures.append(_picture(ctx, on, f"{key}_forecast_on", f"§4.5 {name}, forecast on"))
    return r


def case_4_6(ctx: Context) -> CaseResult:
    spec = load("4_06_intent")
    r = CaseResult("4_06_intent", "4.6, 4.7", spec["title"], "wxavoid figures --case 4.6",
                   thesis="T_intent = 2.2, 4.41, 6.62, 8.83 min for N_intent = 1..4; with N_intent >= 3 the RPA has "
                          "to pass through weather (Fig. 61); forecasts reduce it (Fig. 62)")
    times: dict[bool, list[float]] = {False: [], True: []}
    t_intent: list[float] = []
    worst = None
    for fc in (False, True):
        for n in spec["n_intent"]:
            res = _fly(ctx, spec["scenario"], forecast=fc, n_intent=n)
            row = _row(f"N_intent {n}, forecast {'on' if fc else 'off'}", res)
            r.rows.append(row)
            times[fc].append(res.summary["time_in_weather_s"])
            if not fc:
                t_intent.append(row["T_intent min"] or 0.0)
            if not fc and n == spec["n_intent"][-1]:
                worst = res
    off, on = times[False], times[True]
    r.notes.append("T_intent (mean reported-ahead time, min) for N_intent = 1..4: "
                   + ", ".join(f"{t:.2f}" for t in t_intent) + " (thesis 2.2, 4.41, 6.62, 8.83 at its speed and grid)")
    r.check("forecast off: time in weather does not fall as N_intent grows", all(a <= b + 1e-9 for a, b in zip(off, off[1:])))
    r.check("forecast off: N_intent = 4 spends more time in weather than N_intent = 1", off[-1] > off[0])
    r.check("T_intent grows with N_intent", all(a < b for a, b in zip(t_intent, t_intent[1:])))
    r.check("forecast on: never more time in weather than off, and less in all",
            all(f <= o + 1e-9 for f, o in zip(on, off)) and sum(on) < sum(off))
    ns = spec["n_intent"]
    r.figures.append(plot_curves([("forecast off (§4.6)", ns, off), ("forecast on (§4.7)", ns, on)],
                                 ctx.fig("4_06_intent"), "N_intent (frozen waypoints)", "time in weather [s]",
                                 "§4.6/§4.7 intent reporting vs time in weather", ctx.dpi, ctx.size))
    r.figures.append(_picture(ctx, worst, "4_06_intent_4_forecast_off", "§4.6 N_intent = 4, forecast off"))
    return r


def _meet_doc(src: list[float], dst: list[float], meet: tuple[float, float], speed_kt: float, towards_deg: float,
              radius_km: float, speed_kmh: float, sensor: str, forecast: bool) -> dict[str, Any]:
    aeqd = Aeqd.at_midpoint(tuple(src), tuple(dst), DEFAULT_SPEC.earth_radius_m)
    leg = LegFrame.between(aeqd.forward(*src), aeqd.forward(*dst))
    at_s = leg.to_leg(*aeqd.forward(*meet))[1] / (speed_kt * KT_TO_MPS)
    a = math.radians(towards_deg)
    return {"name": f"§4.11 {speed_kt:.0f} kt, cell towards {towards_deg:.0f}°", "source": list(src), "target": list(dst),
            "speed_kt": speed_kt,
            "weather": [{"name": "cell", "circle": {"centre": list(meet), "radius_km": radius_km, "vertices": 24},
                         "velocity_kmh": [speed_kmh * math.sin(a), speed_kmh * math.cos(a)], "at_s": at_s}],
            "sim": {"sensor": sensor, "forecast": forecast}}


def _midpoint(src: list[float], dst: list[float]) -> tuple[float, float]:
    aeqd = Aeqd.at_midpoint(tuple(src), tuple(dst), DEFAULT_SPEC.earth_radius_m)
    return aeqd.inverse(0.0, 0.0)


def case_4_11(ctx: Context) -> CaseResult:
    import numpy as np

    spec = load("4_11_operational")
    r = CaseResult("4_11_operational", "4.11", spec["title"], "wxavoid report (full profile)",
                   thesis="OPERA (ground service, 15 min): encounters widespread over speeds and areas; radar: few "
                          "(Fig. 67; mean [area km², ...] OPERA [1131.8, 186.8], radar [2316.1, 180.8]); with forecast "
                          "the 27.15 km cell at 50 km/h is always avoided")
    cell = spec["cell"]
    speeds = spec["speeds_kt"] if ctx.full else [spec["speeds_kt"][0], spec["speeds_kt"][-1]]
    src, dst = spec["leg"]["source"], spec["leg"]["target"]
    entries = {(s, fc): 0 for s in spec["sensors"] for fc in (False, True)}
    area = math.pi * cell["radius_km"] ** 2
    sample = None
    for a, b, way in ((src, dst, "out"), (dst, src, "back")):
        meet = _midpoint(a, b)
        for v in speeds:
            for sensor in spec["sensors"]:
                for fc in (False, True):
                    res = _fly(ctx, _meet_doc(a, b, meet, v, cell["towards_deg"], cell["radius_km"], cell["speed_kmh"],
                                              sensor, fc))
                    entries[(sensor, fc)] += res.summary["cell_entries"]
                    r.rows.append({**_row(f"{way} {v} kt {sensor} forecast {'on' if fc else 'off'}", res),
                                   "cell area km²": round(area, 1)})
                    r.check(f"{way} {v} kt {sensor} forecast {fc}: arrives", res.summary["status"] == "arrived")
                    if sample is None and sensor == "ground" and not fc and res.summary["cell_entries"]:
                        sample = res
    r.notes.append("entries summed over speeds and directions: " + ", ".join(
        f"{s} forecast {'on' if fc else 'off'} {n}" for (s, fc), n in entries.items()))
    r.check("ground service (forecast off) enters at least as often as the radar (forecast off)",
            entries[("ground", False)] >= entries[("radar", False)])
    c = spec["campaign"]
    runs = c["runs"] if ctx.full else 8
    dirs = [float(x) for x in np.random.default_rng(c["seed"]).uniform(0.0, 360.0, runs)]
    hit_on = hit_off = 0
    for deg in dirs:
        for fc in (True, False):
            res = _fly(ctx, _meet_doc(c["source"], c["target"], tuple(c["meet"]), c["speed_kt"], deg, cell["radius_km"],
                                      cell["speed_kmh"], "truth", fc))
            if res.summary["cell_entries"]:
                if fc:
                    hit_on += 1
                else:
                    hit_off += 1
    r.rows.append({"run": f"campaign {runs} directions (seed {c['seed']}), 180 kt, truth", "entered, forecast on": hit_on,
                   "entered, forecast off": hit_off})
    r.check(f"campaign: with forecast the cell is avoided in all {runs} directions", hit_on == 0)
    if sample is not None:
        r.figures.append(_picture(ctx, sample, "4_11_ground_forecast_off", "§4.11 ground service, forecast off"))
    res = _fly(ctx, _meet_doc(src, dst, _midpoint(src, dst), 180.0, cell["towards_deg"], cell["radius_km"],
                              cell["speed_kmh"], "radar", True))
    r.figures.append(_picture(ctx, res, "4_11_radar_forecast_on", "§4.11 radar, forecast on, 180 kt"))
    return r
