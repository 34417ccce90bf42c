"""Paths a user gives: `~` expanded, and the reason a path is not a file wvb can read."""

from __future__ import annotations

from pathlib import Path

NAME_MAX = 255  # [bytes] the longest file name of common file systems


def expand(value: str | Path) -> Path:
    """The path with `~` or `~user` expanded; an unknown user or home is a ValueError."""
    try:
        return Path(value).expanduser()
    except RuntimeError:
        raise ValueError(f"cannot expand ~ in {str(value)!r}: no such user or home directory") \
            from None  # fmt: skip


def file_problem(path: Path) -> str | None:
    """Why `path` is not a regular file to read (None when it is one), in a few words."""
    if len(path.name.encode()) > NAME_MAX:
        return f"the file name is longer than {NAME_MAX} bytes ({path.name[:40]}...)"
    try:
        if path.is_file():
            return None
        if path.is_dir():
            return "a folder, not a file"
        if path.exists():
            return "not a regular file (a device, pipe or socket)"
    except OSError as exc:  # a component too long, a loop of links, no permission
        return f"cannot be looked up ({exc.strerror or type(exc).__name__})"
    return "no such file"
