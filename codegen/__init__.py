"""Code generator: PlannerSpec -> C99 core (jinja2 templates)."""

import hashlib
from pathlib import Path

CODEGEN_RELEASE = "1.0.0"
TEMPLATES = Path(__file__).parent / "templates"


def template_files() -> list[str]:
    """Every template file (top files and the partials they include), as sorted
    POSIX paths relative to codegen/templates/."""
    return sorted(p.relative_to(TEMPLATES).as_posix() for p in TEMPLATES.rglob("*.j2"))


def codegen_version() -> str:
    """Release plus a hash of every template file, so every template edit
    (top file or partial) shows in the banner."""
    h = hashlib.sha256()
    for name in template_files():
        h.update(name.encode() + b"\0" + (TEMPLATES / name).read_bytes())
    return f"{CODEGEN_RELEASE}+{h.hexdigest()[:8]}"
