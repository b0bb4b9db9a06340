"""Figures in the one style: matplotlib set up the same way everywhere, saved as the same bytes
for the same input (no software or date metadata, fixed fonts)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from wxavoid.spec.draw.style import FONT, PDF_METADATA, PNG_METADATA, SVG_METADATA
from wxavoid.spec.files import temporary_beside


def pyplot() -> Any:
    """matplotlib.pyplot on the Agg backend with the house style applied."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"font.family": FONT, "font.size": 9.0, "axes.titlesize": 10.0, "legend.fontsize": 8.0,
                         "svg.hashsalt": "wxavoid", "figure.dpi": 100.0, "savefig.facecolor": "white"})
    return plt


def save(fig: Any, out: str | Path, dpi: int = 120) -> Path:
    """Write `fig` to `out` (format from the suffix: png, pdf or svg) and close it."""
    plt = pyplot()
    out = Path(out)
    meta = {".pdf": PDF_METADATA, ".svg": SVG_METADATA}.get(out.suffix.lower(), PNG_METADATA)
    tmp = temporary_beside(out, out.suffix)
    try:
        fig.savefig(tmp, dpi=dpi, bbox_inches="tight", metadata=meta)
        tmp.replace(out)
    finally:
        plt.close(fig)
        if tmp.exists():
            tmp.unlink()
    return out
