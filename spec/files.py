"""Writing files so that nothing is lost: every output goes to a temporary file beside its path and is
renamed into place (os.replace), so a reader sees the old file or the new one, never a torn one, and
an interrupted write leaves the old file as it was. Not mirrored in C."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def atomic_write(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write `data` to `path` through a temporary file beside it (created with the umask's permissions,
    parent folders made); OSError when the path cannot be written, the old file then untouched."""
    out = Path(path)
    tmp = temporary_beside(out)
    try:
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, out)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return out


def atomic_write_text(path: str | os.PathLike[str], text: str) -> Path:
    """atomic_write of UTF-8 text."""
    return atomic_write(path, text.encode("utf-8"))


def temporary_beside(path: str | os.PathLike[str], suffix: str = "") -> Path:
    """A fresh temporary file beside `path` (parent folders made, the umask's permissions), for
    atomic_write and for writers that need a file name (matplotlib, pyarrow); the caller renames it
    into place with os.replace, or removes it."""
    out = Path(path)
    if out.parent != Path(""):
        out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".tmp" + suffix, dir=out.parent)
    os.close(fd)
    umask = os.umask(0)                 # mkstemp makes it 0600: give it the permissions a plain open would
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    return Path(tmp)
