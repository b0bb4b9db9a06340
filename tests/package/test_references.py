"""Issue 25, stale names: every dotted path (`wxavoid.spec.core.timing`, `wxavoid.pywrap.api.plan`; never the bare
folder name `spec` as the root of one) and every repository
file path (`spec/core/astar.py`, `c_core/flags.mk`, `docs/design.md`) written in a docstring, a comment,
a Markdown page or the generated C's banner and comments resolves, and the design notes are cited as
`docs/design.md` (or the card's `../shared/DESIGN.md`), never by a bare design-file name.

Only prose is read: Python docstrings (every bare string statement) and comments, via `ast` and
`tokenize`, not code strings; whole Markdown pages, with their relative links and, below the root, the
bare file names they quote; C/C++ and Jinja comments (the templates with their expressions blanked); `#`
comments of the make, TOML, requirements, shell and CMake/pkg-config template files. A dotted path
resolves when it imports or is an attribute (a dataclass field counts) of an importable module; a file
path when it exists relative to the repository root (a Markdown link: to its page). A path written with
a placeholder (`c_core/generated/<spec>/`, `tests/*/test_*.py`, `{name}`) only needs the part before the
placeholder to exist."""

from __future__ import annotations

import ast
import importlib
import importlib.util
import io
import re
import subprocess
import tokenize
from functools import cache
from pathlib import Path
from types import ModuleType

ROOT = Path(__file__).resolve().parents[2]

DOTTED_ROOTS = ("spec", "codegen", "pywrap", "wxavoid", "tests", "evidence", "studies")
# The rooms' import names are wxavoid.spec, wxavoid.codegen, wxavoid.pywrap (one installed name); a dotted
# path under the folder's bare name is stale even where a checkout's cwd would still import it.
FOLDER_ONLY = ("spec", "codegen", "pywrap")
FILE_ROOTS = ("spec", "codegen", "c_core", "pywrap", "tests", "docs", "examples", "scenarios", "wxavoid", ".ci", "evidence",
              "studies")

_SKIP_DIRS = {".git", ".venv", "venv", "build", "dist", "node_modules", "__pycache__", ".pytest_cache", ".ruff_cache",
              ".hypothesis", ".import_linter_cache", ".mypy_cache"}
_C_SUFFIXES = {".c", ".h", ".cpp", ".hpp"}
_HASH_SUFFIXES = {".toml", ".mk", ".in", ".cfg"}
_HASH_NAMES = {"Makefile", "run"}
_PLACEHOLDER = re.compile(r"[<*{\[]")

# Not inside a longer word, path or attribute chain.
_START = r"(?<![\w./\-])"
# A dotted path: a root package, then one or more `.name`.
_DOTTED = re.compile(_START + r"(?:" + "|".join(DOTTED_ROOTS) + r")(?:\.[A-Za-z_]\w*)+")
# A file path: a root folder, a slash, then path characters (placeholders kept, to be recognised).
_FILE = re.compile(_START + r"(?:" + "|".join(re.escape(r) for r in FILE_ROOTS) + r")/[\w./\-<>*{}\[\]]*")
# The design notes cited by the card's upper-case file name, with or without its suffix or a section.
_DESIGN = re.compile(r"(?<![\w\-])(?:\.\./shared/)?DESIGN\b(?:\.md)?")
_MD_LINK = re.compile(r"\]\(([^)\s]+)\)")
_MD_NAME = re.compile(r"`([\w.\-]+\.(?:py|md|json|toml|c|h|txt|mk|xsd|j2|h5|npz))`")
# Endings that make `spec.toml`, `wxavoid.egg-info` a file name, not a dotted path.
_FILE_ENDINGS = {"py", "pyi", "md", "toml", "json", "c", "h", "cpp", "so", "a", "mk", "txt", "j2", "in", "egg", "npz",
                 "h5", "hdf", "png", "svg", "html", "geojson", "xml", "xsd", "csv", "cfg", "pc", "cmake", "whl", "gz"}


def _files() -> list[Path]:
    """The repository's files (git's view when there is one, so that ignored build output is left out)."""
    try:
        out = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT, capture_output=True,
                             check=True, timeout=30).stdout.decode()
        paths = [ROOT / p for p in out.split("\0") if p]
    except (OSError, subprocess.SubprocessError):
        paths = list(ROOT.rglob("*"))
    return sorted(p for p in paths if p.is_file() and not _SKIP_DIRS.intersection(p.relative_to(ROOT).parts)
                  and not any(part.endswith(".egg-info") for part in p.relative_to(ROOT).parts))


def _python_prose(text: str) -> list[tuple[int, str]]:
    """(line, text) of every comment and every bare string statement (docstrings) of a Python file."""
    out = [(tok.start[0], tok.string) for tok in tokenize.generate_tokens(io.StringIO(text).readline)
           if tok.type == tokenize.COMMENT]
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant) and isinstance(node.value.value, str):
            out.extend((node.lineno + i, line) for i, line in enumerate(node.value.value.splitlines()))
    return out


def _matches(text: str, pattern: str) -> list[tuple[int, str]]:
    """(line, text) of every line of every match of `pattern`."""
    out = []
    for m in re.finditer(pattern, text, flags=re.DOTALL | re.MULTILINE):
        first = text.count("\n", 0, m.start()) + 1
        out.extend((first + i, line) for i, line in enumerate(m.group(0).splitlines()))
    return out


_C_COMMENT = r"/\*.*?\*/|//[^\n]*"
_HASH_COMMENT = r"(?:^|(?<=\s))#[^\n]*"


def _prose(path: Path) -> list[tuple[int, str]]:
    text = path.read_text(encoding="utf-8", errors="replace")
    if path.suffix == ".py":
        return _python_prose(text)
    if path.suffix == ".md":
        return list(enumerate(text.splitlines(), start=1))
    if path.suffix == ".j2":
        # Jinja expressions and statements are code (blanked to a placeholder, lines kept); the comments are prose.
        code = re.sub(r"\{\{.*?\}\}|\{%.*?%\}|\{#.*?#\}", lambda m: "{}" + "\n" * m.group(0).count("\n"), text,
                      flags=re.DOTALL)
        return _matches(text, r"\{#.*?#\}") + _matches(code, _C_COMMENT)
    if path.suffix in _C_SUFFIXES:
        return _matches(text, _C_COMMENT)
    if path.suffix in _HASH_SUFFIXES or path.name in _HASH_NAMES or re.fullmatch(r"requirements.*\.txt", path.name):
        return _matches(text, _HASH_COMMENT)
    return []


def references() -> list[tuple[str, int, str, str]]:
    """(file, line, kind, reference) of every path and design-notes citation in prose. Kinds: `file`
    (from the root), `dotted`, `design`, `link` and `name` (Markdown, relative to the page's folder)."""
    refs = []
    for path in _files():
        rel = path.relative_to(ROOT).as_posix()
        here = path.parent.relative_to(ROOT).as_posix()
        for line, text in _prose(path):
            for m in _FILE.finditer(text):
                refs.append((rel, line, "file", m.group(0).rstrip(".,;:)]'\"`")))
            for m in _DOTTED.finditer(text):
                after = text[m.end():m.end() + 1]
                ref = m.group(0)
                if ref.rsplit(".", 1)[1] in _FILE_ENDINGS or after == "/":
                    continue
                refs.append((rel, line, "dotted", ref + ("<" if after and _PLACEHOLDER.match(after) else "")))
            refs.extend((rel, line, "design", m.group(0)) for m in _DESIGN.finditer(text))
            if path.suffix == ".md":
                for m in _MD_LINK.finditer(text):
                    target = m.group(1).split("#", 1)[0]
                    if target and ":" not in target:
                        refs.append((rel, line, "link", f"{here}/{target}" if here != "." else target))
                if here != ".":
                    refs.extend((rel, line, "name", f"{here}/{m.group(1)}") for m in _MD_NAME.finditer(text)
                                if not m.group(1).startswith(FILE_ROOTS))
    return refs


@cache
def _import(name: str) -> ModuleType | None:
    try:
        if importlib.util.find_spec(name) is None:
            return None
    except (ImportError, ValueError):
        return None
    return importlib.import_module(name)


def _resolves_dotted(ref: str) -> bool:
    placeholder = ref.endswith("<")
    parts = ref.rstrip("<").split(".")
    if placeholder:
        parts = parts[:-1]                      # `wxavoid.pywrap._wxa_<spec>`: its last part is a template
    if parts[0] in FOLDER_ONLY:
        return False
    obj: object = _import(parts[0])
    name = parts[0]
    for part in parts[1:]:
        name = f"{name}.{part}"
        if obj is None:
            return False
        if isinstance(obj, ModuleType) and hasattr(obj, "__path__") and _import(name) is not None:
            obj = _import(name)
        elif hasattr(obj, part):
            obj = getattr(obj, part)
        elif isinstance(obj, type) and part in getattr(obj, "__dataclass_fields__", {}):
            return True                         # a field without a class-level default
        else:
            return False
    return obj is not None


def _resolves_file(ref: str) -> bool:
    m = _PLACEHOLDER.search(ref)
    if m:
        ref = ref[:m.start()].rsplit("/", 1)[0]  # `c_core/generated/<spec>/`: c_core/generated exists
    return (ROOT / ref).exists()


def _resolves(kind: str, ref: str) -> bool:
    if kind == "dotted":
        return _resolves_dotted(ref)
    if kind == "design":
        return ref == "../shared/DESIGN.md"
    if kind == "name":                          # a bare file name on a page: beside the page, or a test fixture's
        return _resolves_file(ref) or any(p.name == Path(ref).name for p in _files())
    return _resolves_file(ref)


def test_every_path_in_prose_resolves() -> None:
    refs = references()
    assert len(refs) > 500, f"the scanner found only {len(refs)} references; is the repository there?"
    bad = [f"{f}:{line}: {kind} {ref}" for f, line, kind, ref in sorted(refs) if not _resolves(kind, ref)]
    assert not bad, f"{len(bad)} of {len(refs)} references do not resolve:\n" + "\n".join(bad)
