"""Errors of the geo package: one root, specific subclasses; messages carry the file and values."""


class GeoError(Exception):
    """Root of every error raised by :mod:`geo`."""


class MapError(GeoError):
    """An OpenStreetMap file that cannot be read or holds no drivable roads."""
