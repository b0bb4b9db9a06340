"""The FMS integration example: links the static library, builds the scenario
in code, flies plan -> waypoint -> replan; must reach the target without weather."""

from __future__ import annotations

from evidence.common import Check, Context, sh

ORDER = 8                  # place in the report (evidence.gates.names)


def run(ctx: Context) -> Check:
    r = sh(["make", "-s", "fms-example"])
    out = (r.stdout + r.stderr).strip()
    head = next((l for l in out.splitlines() if l.startswith("FMS example")), out[:200])
    return Check("FMS integration example", r.returncode == 0, {"summary": head.split(": ", 1)[-1]},
                 f"`make fms-example` (c_core/examples/fms_loop.c + fms_main.c against build/default/libwxa.a):\n\n```\n{out}\n```")
