"""Real weather, true in time: routes judged against the scans that were really observed later.

    .venv/bin/python -m studies.real_weather [--cases all|shared|more] [--no-loop] [--json OUT]

On the OPERA sequence of 2018-08-24 (18:00-19:45 UTC, every 15 min; ../shared/data
or WXA_SHARED_DATA), for each case (leg, start time): the straight leg, persistence
(a plan on the newest scan alone), the one-shot plan (`wxavoid plan --scans` on the
newest two scans) and the closed loop (`wxavoid replay`, ground service) are flown at
180 kt from the start and judged every 20 s against the observed >= 40 dBZ cells of
the scan nearest in time (wxavoid.spec.ingest.truth). Prints a markdown table: seconds in
observed weather per case and method, the first 30 min of the one-shot route, whether
the one-shot route said it was clear, and the sums. A study, not a test."""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from datetime import datetime, timezone
from typing import Any

from tests.support.ingest_data import OPERA_DIR

SPEED_KT = 180.0


@dataclass(frozen=True)
class Case:
    name: str
    source: tuple[float, float]
    target: tuple[float, float]
    start: str            # HHMM on 2018-08-24, UTC: the newest scan used is the one at this time

    @property
    def when(self) -> datetime:
        return datetime(2018, 8, 24, int(self.start[:2]), int(self.start[2:]), tzinfo=timezone.utc)


# The cases of the issue that found the fault ...
SHARED = (Case("PL east 18:30", (20.5, 51.1), (24.0, 51.1), "1830"),
          Case("PL east 18:45", (20.5, 51.1), (24.0, 51.1), "1845"),
          Case("SK-PL 18:30", (18.8, 47.6), (20.2, 49.3), "1830"))
# ... and legs and times chosen here, not tuned on (where the composites hold convection).
MORE = (Case("PL east 18:15", (20.5, 51.1), (24.0, 51.1), "1815"),
        Case("PL east 19:00", (20.5, 51.1), (24.0, 51.1), "1900"),
        Case("SK-PL 18:45", (18.8, 47.6), (20.2, 49.3), "1845"),
        Case("PL north-south 18:30", (21.5, 52.5), (21.5, 50.0), "1830"),
        Case("PL west-east 18:45", (19.0, 50.5), (22.5, 50.8), "1845"),
        Case("HU-SK 19:00", (17.5, 47.2), (21.0, 48.6), "1900"))


def opera_files() -> list[str]:
    return sorted(str(p) for p in OPERA_DIR.glob("T_PAAH21_C_EUOC_*.hdf"))


def scan_file(files: list[str], when: datetime) -> int:
    stamp = when.strftime("%Y%m%d%H%M%S")
    return next(i for i, f in enumerate(files) if stamp in f)


def evaluate(case: Case, files: list[str], loop: bool = True, engine: str = "c") -> dict[str, Any]:
    """Seconds in observed weather for each method on one case."""
    import wxavoid.pywrap
    from wxavoid.spec.core.params import DEFAULT_SPEC
    from wxavoid.spec.ingest.crop import leg_bbox
    from wxavoid.spec.ingest.leg_plan import Leg, plan_from_scans
    from wxavoid.spec.ingest.scans import read_scans
    from wxavoid.spec.ingest.truth import judge

    doc = {"source": list(case.source), "target": list(case.target), "speed_kt": SPEED_KT}
    leg = Leg.of(doc, DEFAULT_SPEC)
    box = leg_bbox(doc, margin_m=50_000.0)
    truth = read_scans(files, box)
    k = scan_file(files, case.when)
    used = read_scans(files[k - 1:k + 1], box)

    def forecaster(s1: Any, s2: Any, t_s: float, dt_s: float, n: int = 3, lead_s: float = 0.0) -> Any:
        return wxavoid.pywrap.forecast(s1, s2, t_s, dt_s, n=n, lead_s=lead_s, engine=engine)

    def plan_fn(scn: dict[str, Any]) -> dict[str, Any]:
        return wxavoid.pywrap.plan(scn, engine=engine)

    v = leg.speed_mps
    out: dict[str, Any] = {"case": case.name}
    out["straight"] = judge([case.source, case.target], leg.aeqd, v, case.when, truth).time_in_weather_s
    persist, _ = plan_from_scans(leg, used[-1:], case.when, None, forecaster, plan_fn, DEFAULT_SPEC)
    out["persistence"] = judge(persist["path"], leg.aeqd, v, case.when, truth).time_in_weather_s
    one, _ = plan_from_scans(leg, used, case.when, None, forecaster, plan_fn, DEFAULT_SPEC)
    e = judge(one["path"], leg.aeqd, v, case.when, truth)
    out.update({"one_shot": e.time_in_weather_s, "one_shot_30min": e.first_30_min_s,
                "one_shot_says_clear": one["clear"], "spacing_km": one["grid"]["spacing_m"] / 1000.0})
    if loop:
        from wxavoid.pywrap.replay import replay

        run = replay(doc, truth, case.when, sensor="ground", engine=engine)
        out["closed_loop"] = run.judged(truth).time_in_weather_s
    return out


def table(rows: list[dict[str, Any]]) -> str:
    cols = ["straight", "persistence", "one_shot", "closed_loop"]
    cols = [c for c in cols if any(c in r for r in rows)]
    head = "| case | " + " | ".join(f"{c} s" for c in cols) + " | one-shot first 30 min s | one-shot says clear | spacing km |"
    lines = [head, "|" + "---|" * (len(cols) + 4)]
    for r in rows:
        lines.append(f"| {r['case']} | " + " | ".join(f"{r[c]:.0f}" for c in cols)
                     + f" | {r['one_shot_30min']:.0f} | {'yes' if r['one_shot_says_clear'] else 'no'} | "
                       f"{r['spacing_km']:.2f} |")
    sums = {c: sum(r[c] for r in rows) for c in cols}
    lines.append("| **sum** | " + " | ".join(f"**{sums[c]:.0f}**" for c in cols) + " | | | |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cases", choices=("all", "shared", "more"), default="all")
    p.add_argument("--no-loop", action="store_true", help="skip the closed loop")
    p.add_argument("--json", help="also write the rows as JSON")
    a = p.parse_args(argv)
    files = opera_files()
    if not files:
        print(f"no OPERA files in {OPERA_DIR}", file=sys.stderr)
        return 2
    groups = {"shared": [SHARED], "more": [MORE], "all": [SHARED, MORE]}[a.cases]
    for group in groups:
        rows = [evaluate(c, files, loop=not a.no_loop) for c in group]
        print(table(rows))
        print()
        if a.json:
            with open(a.json, "a") as fh:
                fh.write(json.dumps(rows) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
