"""`make evidence`: certification evidence for the generated C core.

Each check module exposes `run(ctx: Context) -> Check`; run.py calls them in
order, writes build/evidence/REPORT.md and exits non-zero if any gate fails."""
