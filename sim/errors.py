"""Errors of the sim package: one root, specific subclasses; messages name the file and the problem.

:class:`SimError` derives from :class:`replay.errors.ReplayError` (sim sits on top of replay), so
``replay simulate`` reports it as a one-line message with exit code 2 like any bad input.
"""

from replay.errors import ReplayError


class SimError(ReplayError):
    """Root of every error raised by :mod:`sim`; ``str(err)`` is the one-line user message."""


class SumoError(SimError):
    """A SUMO tool (netconvert, duarouter, sumo) that is missing or failed."""


class RouteError(SimError):
    """No ego route satisfying the requested properties exists in the network."""
