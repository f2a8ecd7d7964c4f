"""The exceptions and the warning of posetween."""

__all__ = ["Error", "UsageError", "InputError", "OutputError", "PosetweenWarning"]


class Error(Exception):
    """Every error of posetween's own."""


class UsageError(Error, ValueError):
    """Options that cannot work (what tween_cli exits 2 for)."""


class InputError(Error, ValueError):
    """A bad or unreadable file, poses that are not one rigid motion, a symmetric shape."""


class OutputError(Error, OSError):
    """An output that cannot be written (nothing is left behind)."""


class PosetweenWarning(UserWarning):
    """Something the user should know: a barely determined rotation, a symmetry resolved,
    vertices merged by a reader. tween() also lists them in its report's 'warnings'."""


for _cls in (Error, UsageError, InputError, OutputError, PosetweenWarning):
    _cls.__module__ = "posetween"
