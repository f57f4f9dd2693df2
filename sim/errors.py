"""Errors of the sim package: one root, specific subclasses; messages name the file and the problem."""


class SimError(Exception):
    """Root of every error raised by :mod:`sim`; ``str(err)`` is the one-line user message."""


class SumoError(SimError):
    """A SUMO tool (netconvert, duarouter, sumo) that is missing or failed."""


class RouteError(SimError):
    """No ego route satisfying the requested properties exists in the network."""
