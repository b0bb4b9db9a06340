"""The thesis's §4 as a scenario suite: cases, figures, Table 3 and the report.

Nothing here imports pywrap: the planners (and the closed loop's planner and
forecaster) are passed in as functions, so the same code runs on the C engine
from the CLI (`wxavoid figures`, `wxavoid report`) and on the Python reference
in the tests."""
