"""Code generator: PlannerSpec -> C99 core (jinja2 templates)."""

import hashlib
from pathlib import Path

CODEGEN_RELEASE = "1.0.0"


def codegen_version() -> str:
    """Release plus a hash of the templates, so every template edit shows in the banner."""
    h = hashlib.sha256()
    for t in sorted((Path(__file__).parent / "templates").glob("*.j2")):
        h.update(t.name.encode() + b"\0" + t.read_bytes())
    return f"{CODEGEN_RELEASE}+{h.hexdigest()[:8]}"
