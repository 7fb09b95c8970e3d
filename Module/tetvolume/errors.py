"""Exceptions of the pure-Python layer.

Everything that is the user's input being wrong (a missing file, an unknown
array, a surface where a volume was expected, ...) raises a
:class:`TetVolumeError`; the command line prints its message as one line on
stderr and exits with status 1, without a traceback.
"""


class TetVolumeError(RuntimeError):
    """A problem with what the user asked for, with a message that says what."""


class InputError(TetVolumeError, ValueError):
    """The input data cannot be used (missing, unreadable, not volumetric...)."""

