"""Errors of the estimator package: one root, specific subclasses; messages carry the values."""


class EstimatorError(Exception):
    """Root of every error raised by :mod:`estimator`."""


class ConfigError(EstimatorError):
    """A DSS configuration file that is malformed; the message names the file and line."""


class ModelFileError(EstimatorError):
    """A model file that is truncated, wrongly shaped or of an unknown format version."""


class TrainingError(EstimatorError):
    """Training cannot proceed (too few examples of a maneuver, no convergence, ...)."""
