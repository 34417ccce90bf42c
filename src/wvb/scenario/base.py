"""The base of every scenario section: frozen, no unknown keys, no NaN or infinity."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, ClassVar

from pydantic import AfterValidator, BaseModel, ConfigDict, ValidationInfo, model_validator
from pydantic_core import PydanticCustomError

from wvb.scenario.paths import expand, file_problem


class Section(BaseModel):
    """A validated, immutable table of the scenario file.

    Subclasses list in `derived` the keys whose default is derived at run time (from the bridge, the
    train or another key): they stay None here and `wvb check` lists them in a trailing comment.
    """

    model_config = ConfigDict(
        extra="forbid",
        frozen=True,
        allow_inf_nan=False,
        validate_default=True,
        populate_by_name=True,
    )

    derived: ClassVar[dict[str, str]] = {}

    @model_validator(mode="before")
    @classmethod
    def _no_boolean_numbers(cls, data: Any) -> Any:
        """`n_modes = true` is not one mode: a boolean where the key takes a number is refused."""
        if isinstance(data, dict):
            for name, value in data.items():
                field = cls.model_fields.get(name)
                if (
                    isinstance(value, bool)
                    and field is not None
                    and not _takes_bool(field.annotation)
                ):
                    raise key_error(name, f"must be a number or text, not the boolean {value}")
        return data

    def derived_keys(self) -> dict[str, str]:
        """Keys left to a derived default in this scenario, with where the value comes from."""
        return {k: why for k, why in self.derived.items() if getattr(self, k) is None}

    def not_in_force(self) -> dict[str, str]:
        """Keys of an exclusive pair that are left out, with the reason (for `wvb check`)."""
        return {}


def _takes_bool(annotation: Any) -> bool:
    """Whether a field's annotation accepts a boolean (bool itself, or in a union or Any)."""
    from typing import get_args

    if annotation is bool or annotation is Any:
        return True
    return any(_takes_bool(arg) for arg in get_args(annotation))


def _resolve_path(value: Path, info: ValidationInfo) -> Path:
    """Resolve a relative path from the scenario file's folder and require that the file exists."""
    base = (info.context or {}).get("base_dir")
    path = expand(value)
    if not path.is_absolute() and base is not None:
        path = Path(base) / path
    path = path.resolve()
    problem = file_problem(path)
    if problem is not None:
        raise ValueError(f"{problem}: {path}")
    return path


InputFile = Annotated[Path, AfterValidator(_resolve_path)]
"""A path to an existing file, resolved from the scenario file's folder."""


def key_error(key: str, reason: str) -> PydanticCustomError:
    """An error about `key` (dotted, relative to the model being validated), for model validators.

    The scenario loader joins the model's own location with `key`, so that the message names the key
    by its full dotted path.
    """
    return PydanticCustomError("wvb_key", "{key}: {reason}", {"key": key, "reason": reason})


def require(model: BaseModel, keys: tuple[str, ...], why: str) -> None:
    """Raise a key error for the first of `keys` that is None."""
    for key in keys:
        if getattr(model, key) is None:
            raise key_error(key, f"required {why}")


def forbid(model: BaseModel, keys: tuple[str, ...], why: str) -> None:
    """Raise a key error for the first of `keys` that is set although it does not apply."""
    for key in keys:
        if getattr(model, key) is not None:
            raise key_error(key, f"not a key {why}")


def dotted(loc: tuple[Any, ...]) -> str:
    """Join a validation location into a dotted key path (list indices as [i])."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out
