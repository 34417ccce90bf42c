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


def user_path(value: str | Path) -> Path:
    """`expand` for a command's argument: an unknown user or home is a ScenarioError."""
    from wvb.errors import ScenarioError

    try:
        return expand(value)
    except ValueError as exc:
        raise ScenarioError(str(exc)) from None


MISSING = "no such"  # how the reason of a path that does not exist begins


def file_problem(path: Path, kind: str = "file") -> str | None:
    """Why `path` is not a regular file to read (None when it is one), in a few words naming it
    `kind` ("file", "scenario file", ...); a path that does not exist begins with MISSING."""
    if len(path.name.encode()) > NAME_MAX:
        return f"the {kind} name is longer than {NAME_MAX} bytes ({path.name[:40]}...)"
    try:
        if path.is_file():
            return None
        if path.is_dir():
            return f"a folder, not a {kind}"
        if path.exists():
            return f"not a regular {kind} (a device, pipe or socket)"
    except OSError as exc:  # a component too long, a loop of links, no permission
        return f"cannot be looked up ({exc.strerror or type(exc).__name__})"
    return f"{MISSING} {kind}"
