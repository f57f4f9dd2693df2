"""Errors of the replay package (the edge: drives, CAN, the CLI).

The CLI turns every :class:`ReplayError` (and the estimator's and geo's root errors) into a
one-line message and exit code 2; anything else is an internal error with its traceback (exit 1).
"""

from estimator.errors import EstimatorError
from geo.errors import GeoError


class ReplayError(Exception):
    """Root of every error raised by :mod:`replay`; ``str(err)`` is the one-line user message."""


class DriveError(ReplayError):
    """A drive that is missing, not a bag, or lacks the streams needed."""


class CanConfigError(ReplayError):
    """A DBC file or signal map that is unreadable or inconsistent."""


class DbcError(CanConfigError):
    """A DBC file that cannot be loaded, even leniently; names the file, the line and the cause."""


class SignalMapError(CanConfigError):
    """A signal map (TOML) with a bad key or value, or one the DBC cannot satisfy; names the file
    and the line."""


class LabelsError(ReplayError):
    """A ground-truth labels CSV that is malformed."""


class UsageError(ReplayError):
    """Bad command-line usage (conflicting options, output equal to input, ...)."""


class OutputError(ReplayError):
    """An output that could not be written completely (full disk, I/O error, failed verification)."""


#: Exit code of a multi-drive command in which some drives failed (the contract).
EXIT_SOME_FAILED = 3
#: The errors that mean "this drive is bad" (one line each), not "the tool is broken".
DRIVE_ERRORS = (ReplayError, EstimatorError, GeoError)
