"""Reading the project's TOML files (vehicle, controller, sweep grids) with errors that name the file."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

__all__ = ["read_toml"]


def read_toml(path: str | Path, what: str, error: type[Exception] = ValueError) -> dict[str, Any]:
    """The parsed contents of the TOML file ``path``.

    Raises ``error`` with a one-line message naming the file when it is missing, cannot be read
    or is not valid TOML; ``what`` says what the file is for the message (e.g. ``"vehicle file"``).
    """
    path = Path(path)
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise error(f"{what} not found: {path}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise error(f"{path}: cannot read the {what}: {exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise error(f"{path}: not a valid TOML file: {exc}") from None
