"""Code generator: PlannerSpec -> C99 core (jinja2 templates)."""

CODEGEN_VERSION = "1.0.0"
