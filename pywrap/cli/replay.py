"""`wxavoid replay`: the closed loop flown through a real sequence of scans (wxavoid.pywrap.replay).

    wxavoid replay LEG.json --scans FILE... --start ISO [--speed-kt 180] [--sensor ground|radar|radar+ground]
                   [--latency-s 0] [--spacing-km X] [--engine c|python] [--quiet] [--json OUT.json] [--plot OUT.png]
                   [--gif OUT.gif] [--html OUT.html] [--kml F] [--gpx F] [--waypoints-csv F]
                   [--kml FILE] [--gpx FILE] [--waypoints-csv FILE] [--waypoints-json FILE]

The scans (radar files or cell GeoJSON) are the truth weather at their times (the
scan nearest in time); the ground service delivers each at its time plus
--latency-s. Prints the run's metrics and the time in weather as the independent
judge counts it (every 20 s against the scan nearest in time). --json writes the
simulate JSON plus "flown": [[lon, lat, t_s], ...] (t_s after --start) and
"time_in_weather_s". Bad input: the error JSON on stdout, one line on stderr, exit 2."""

from __future__ import annotations

import argparse
from typing import Any

from wxavoid.pywrap.cli.outputs import add_output_options, write_json, write_run_outputs
from wxavoid.pywrap.cli.progress import bar, enabled, finish, print_error, print_warnings
from wxavoid.pywrap.cli.simulate import _report
from wxavoid.pywrap.cli.weather import add_margin_options, margin_of
from wxavoid.pywrap.cli.argtypes import non_negative, number, positive
from wxavoid.spec.core.errors import WxaError


def _run(a: argparse.Namespace) -> Any:
    from wxavoid.pywrap.cli.plan import _read
    from wxavoid.pywrap.replay import replay
    from wxavoid.spec.core.params import SPECS
    from wxavoid.spec.ingest import IngestError
    from wxavoid.spec.ingest.crop import leg_bbox
    from wxavoid.spec.ingest.scans import parse_start, read_scans

    try:
        doc = _read(a.leg)
        scans = read_scans(a.scans, leg_bbox(doc, margin_m=1000.0 * a.margin_km, spec=SPECS[a.spec]),
                           a.threshold_dbz, a.site)
        start = parse_start(a.start)
        spacing = 1000.0 * a.spacing_km if a.spacing_km is not None else None
        with bar("replay", total=100.0, show=enabled(a.quiet), unit="%") as b:
            run = replay(doc, scans, start, a.sensor, a.engine, a.latency_s, spacing, a.spec, a.speed_kt,
                         progress=lambda f: b.update(max(0.0, 100.0 * f - b.n)), margin=margin_of(a))
            finish(b)
        return run
    except IngestError as exc:
        raise WxaError(exc.code, exc.field, exc.detail) from None


def _replay(a: argparse.Namespace) -> int:
    try:
        run = _run(a)
    except (WxaError, ValueError) as exc:
        return print_error(getattr(exc, "code", "bad_argument"), str(exc))
    s, judged = run.run.summary, run.judged()
    print_warnings(s.get("warnings", []), a.quiet)
    doc = run.json()
    doc["judged"] = {"time_in_weather_s": judged.time_in_weather_s, "first_30_min_s": judged.first_30_min_s,
                     "entries": [list(e) for e in judged.entries], "max_dbz": judged.max_dbz, "step_s": 20.0}
    try:
        if a.json:
            write_json("--json", a.json, doc)
        write_run_outputs(a, run.run, run.start, "replay through the observed scans")
    except WxaError as exc:
        return print_error(exc.code, str(exc))
    print(_report(s, False))
    print(f"scans            {len(run.scans)} from {doc['replay']['scans'][0]['time']} to "
          f"{doc['replay']['scans'][-1]['time']}, start {doc['replay']['start']}, grid {s['grid']['n']}x"
          f"{s['grid']['n']} at {s['grid']['spacing_m'] / 1000.0:.3f} km")
    print(f"judged           {judged.time_in_weather_s:.0f} s in observed weather (every 20 s against the scan "
          f"nearest in time), {len(judged.entries)} entries")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `replay` subcommand."""
    from wxavoid.spec.sim.sensors import SENSORS

    p = sub.add_parser("replay", help="closed loop through a real sequence of radar scans", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("leg", help="leg JSON (source, target, optional speed_kt and params)")
    p.add_argument("--scans", nargs="+", required=True, metavar="FILE", help="radar files or cell GeoJSON")
    p.add_argument("--start", required=True, metavar="ISO", help="when the aircraft is at the source (UTC)")
    p.add_argument("--speed-kt", type=positive("kt"), default=None, help="speed, kt (default: the leg's, else 180)")
    p.add_argument("--sensor", choices=[s for s in SENSORS if s != "truth"], default="ground")
    p.add_argument("--latency-s", type=non_negative("s"), default=0.0, help="ground delivery delay after a scan's time, s")
    p.add_argument("--spacing-km", type=positive("km"), default=None, help="grid spacing, km (default: chosen for the cells)")
    p.add_argument("--margin-km", type=non_negative("km"), default=50.0, help="km around the leg's grid in which cells are read")
    add_margin_options(p)
    p.add_argument("--threshold-dbz", type=number("dBZ"), default=40.0, help="weather threshold, dBZ (default 40)")
    p.add_argument("--site", help="NEXRAD ICAO override for files without a site position")
    p.add_argument("--engine", choices=("c", "python"), default="c")
    p.add_argument("--spec", choices=("default", "small"), default="default")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no warning lines on stderr")
    p.add_argument("--json", metavar="OUT.json", help="write the run (flown track, judged time in weather)")
    add_output_options(p, run=True)          # --plot, --gif, --html, --kml, --gpx, --waypoints-csv/-json
    p.set_defaults(func=_replay)
