"""JSON text -> a document, every way it can fail answered with one error (not mirrored in C: the C
core takes its inputs as structs). Python's reader recurses once per nesting level, so a
document nested deeper than the interpreter's recursion limit is an input error, not a crash."""

from __future__ import annotations

import json
from typing import Any

from wxavoid.spec.core.errors import WxaError


def loads(text: str | bytes, name: str) -> Any:
    """The JSON document in `text` (from `name`, a path or "-"); bad_json WxaError naming it."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise WxaError("bad_json", name, f"line {exc.lineno} column {exc.colno}: {exc.msg}") from None
    except RecursionError:
        raise WxaError("bad_json", name, "nested too deeply to read (arrays or objects inside each other "
                                         "thousands of times)") from None
    except UnicodeDecodeError as exc:
        raise WxaError("bad_json", name, f"not UTF-8 text (byte {exc.start})") from None
    except ValueError as exc:           # e.g. an integer of more than 4300 digits
        raise WxaError("bad_json", name, f"cannot be read ({exc})") from None
