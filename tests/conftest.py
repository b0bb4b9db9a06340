"""Hypothesis profiles: `ci` (default, >= 300 examples per property) and
`deep` (>= 10 000; `make test-deep`). Select with HYPOTHESIS_PROFILE."""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

# derandomize + no example database: every run draws the same examples (reproducible evidence).
_COMMON = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large], derandomize=True,
               database=None)
settings.register_profile("ci", max_examples=300, **_COMMON)
settings.register_profile("deep", max_examples=10_000, **_COMMON)
settings.register_profile("dev", max_examples=50, **_COMMON)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def pytest_sessionfinish(session, exitstatus):
    """With WXA_OBSERVED_OUT set, record the C engine's largest expansion count per spec."""
    out = os.environ.get("WXA_OBSERVED_OUT")
    if out:
        import json
        import sys

        mod = sys.modules.get("wxavoid.pywrap.engine_c")
        with open(out, "w") as f:
            json.dump(getattr(mod, "STATS", {}), f, indent=1, sort_keys=True)
