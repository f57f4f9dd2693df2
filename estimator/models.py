"""The trained metastates: one GMM-HMM per maneuver, the feature normalisation, and the model file.

A model file is an ``.npz`` of plain numeric arrays plus one JSON metadata string, never a pickle
(unpickling a file runs its code). Array names:

* ``feature_mean``, ``feature_std`` — shape (F,): the normalisation ``z = (x - mean) / std``;
* ``<Maneuver>/startprob`` (N,), ``/transmat`` (N, N), ``/weights`` (N, M), ``/means`` (N, M, F),
  ``/covars`` (N, M, F) — hmmlearn ``GMMHMM`` parameters (diagonal covariances) in normalised units;
* ``fsm/next_prob`` (K, K), ``fsm/mean_duration_frames`` (K,) — the learned metastate FSM (optional);
* ``arbiter/coef`` (C, D), ``/intercept`` (C,), ``/input_mean`` (D,), ``/input_std`` (D,) — the carry
  DSS's arbiter (optional, :mod:`estimator.arbiter`; its classes, margin and input names are in the
  metadata's ``arbiter``); a file without one runs the posterior's argmax as before;
* ``metadata`` — a 1-element unicode array holding JSON: format version, maneuvers, feature names
  and units, hyperparameters, training provenance.

:meth:`MetastateModels.load` checks all of it and raises :class:`~estimator.errors.ModelFileError`
with a one-line message naming the file.
"""

from __future__ import annotations

import json
import logging
import os
import zipfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from estimator.arbiter import Arbiter
from estimator.errors import EstimatorError, ModelFileError
from estimator.fsm import MetastateFsm
from estimator.vocabulary import MANEUVERS, STRAIGHT

_log = logging.getLogger(__name__)

FORMAT_VERSION = 1
#: The only covariance type the online forward bank implements (see docs/ESTIMATOR.md).
COVARIANCE_TYPE = "diag"
#: Largest model file (and largest uncompressed content) we agree to read: far above a real model
#: (8 maneuvers x 8 states x 4 mixtures x 64 features is ~1 MB), far below a memory problem.
MAX_FILE_BYTES = 64 * 1024 * 1024
_PARAM_NAMES = ("startprob", "transmat", "weights", "means", "covars")
_PROB_ATOL = 1e-6


@dataclass(frozen=True, eq=False)
class MetastateParams:
    """The fitted parameters of one metastate's GMM-HMM (hmmlearn names, normalised units)."""

    startprob: np.ndarray  # (N,)
    transmat: np.ndarray  # (N, N)
    weights: np.ndarray  # (N, M)
    means: np.ndarray  # (N, M, F)
    covars: np.ndarray  # (N, M, F), diagonal variances

    @property
    def n_states(self) -> int:
        return int(self.startprob.shape[0])

    @property
    def n_mix(self) -> int:
        return int(self.weights.shape[1])

    def problems(self, n_features: int) -> list[str]:
        """Every inconsistency of shape or value, as short phrases (empty when valid)."""
        n = self.startprob.shape[0] if self.startprob.ndim == 1 else -1
        m = self.weights.shape[1] if self.weights.ndim == 2 else -1
        expected = {
            "startprob": (n,), "transmat": (n, n), "weights": (n, m),
            "means": (n, m, n_features), "covars": (n, m, n_features),
        }
        found = []
        for name, shape in expected.items():
            arr = getattr(self, name)
            if arr.shape != shape or n < 1 or m < 1:
                found.append(f"{name} has shape {arr.shape}, expected {shape}")
        if found:
            return found
        for name in _PARAM_NAMES:
            if not np.all(np.isfinite(getattr(self, name))):
                found.append(f"{name} holds non-finite values")
        if found:
            return found
        for name in ("startprob", "transmat", "weights"):
            arr = getattr(self, name)
            if np.any(arr < 0) or not np.allclose(arr.sum(axis=-1), 1.0, atol=_PROB_ATOL):
                found.append(f"{name} is not a probability distribution (rows sum to {arr.sum(axis=-1)})")
        if np.any(self.covars <= 0):
            found.append("covars are not positive definite (a variance <= 0)")
        return found


@dataclass(frozen=True, eq=False)
class MetastateModels:
    """Per-maneuver GMM-HMM parameters, feature normalisation and metadata.

    ``hyperparameters`` and ``provenance`` are JSON-compatible dicts (the training configuration;
    drives, example counts, per-model log-likelihood history and converged flags).
    """

    params: Mapping[str, MetastateParams]
    feature_names: tuple[str, ...]
    feature_units: tuple[str, ...]
    feature_mean: np.ndarray
    feature_std: np.ndarray
    hyperparameters: Mapping[str, Any] = field(default_factory=dict)
    provenance: Mapping[str, Any] = field(default_factory=dict)
    fsm: MetastateFsm | None = None
    #: the carry DSS's estimate from the metastates' outputs (None: the posterior's argmax)
    arbiter: Arbiter | None = None

    FORMAT_VERSION = FORMAT_VERSION

    def __post_init__(self) -> None:
        problems = self.problems()
        if problems:
            raise EstimatorError(f"inconsistent metastate models: {problems[0]}")

    # -- accessors ----------------------------------------------------------------------------
    @property
    def maneuvers(self) -> tuple[str, ...]:
        """The maneuvers that have a model, in vocabulary order."""
        return tuple(m for m in MANEUVERS if m in self.params)

    @property
    def n_features(self) -> int:
        return len(self.feature_names)

    def normalise(self, features: np.ndarray) -> np.ndarray:
        """``(x - mean) / std`` for a (F,) vector or a (T, F) matrix in the model's feature order."""
        x = np.asarray(features, dtype=float)
        if x.shape[-1] != self.n_features:
            raise EstimatorError(f"features have {x.shape[-1]} columns, the models expect {self.n_features}")
        return (x - self.feature_mean) / self.feature_std

    def to_hmm(self, maneuver: str) -> Any:
        """An hmmlearn ``GMMHMM`` holding *maneuver*'s parameters (scores normalised features)."""
        from hmmlearn.hmm import GMMHMM

        p = self.params[maneuver]
        hmm = GMMHMM(n_components=p.n_states, n_mix=p.n_mix, covariance_type=COVARIANCE_TYPE,
                     init_params="", params="")
        hmm.n_features = self.n_features
        hmm.startprob_ = p.startprob.copy()
        hmm.transmat_ = p.transmat.copy()
        hmm.weights_ = p.weights.copy()
        hmm.means_ = p.means.copy()
        hmm.covars_ = p.covars.copy()
        return hmm

    def log_likelihood(self, maneuver: str, features: np.ndarray) -> float:
        """log p(x_1..x_T | maneuver) of raw (T, F) features, including the normalisation's Jacobian."""
        z = self.normalise(features)
        jacobian = -z.shape[0] * float(np.sum(np.log(self.feature_std)))
        return float(self.to_hmm(maneuver).score(z)) + jacobian

    # -- validation ---------------------------------------------------------------------------
    def problems(self) -> list[str]:
        """Every inconsistency, as short phrases (empty when the models are usable)."""
        f = len(self.feature_names)
        found: list[str] = []
        if f == 0 or len(self.feature_units) != f:
            found.append(f"{f} feature names but {len(self.feature_units)} units")
        if len(set(self.feature_names)) != f:
            found.append("feature names repeat")
        for name, arr in (("feature_mean", self.feature_mean), ("feature_std", self.feature_std)):
            if arr.shape != (f,) or not np.all(np.isfinite(arr)):
                found.append(f"{name} has shape {arr.shape} or non-finite values, expected ({f},)")
        if not found and np.any(self.feature_std <= 0):
            found.append("feature_std has a value <= 0")
        unknown = [m for m in self.params if m not in MANEUVERS]
        if unknown:
            found.append(f"unknown maneuver(s) {unknown}; expected names from {MANEUVERS}")
        if STRAIGHT not in self.params:
            found.append(f"no {STRAIGHT} model (it is in every DSS)")
        for maneuver, p in self.params.items():
            found.extend(f"{maneuver}: {problem}" for problem in p.problems(f))
        if self.fsm is not None and set(self.fsm.maneuvers) != set(self.params):
            found.append(f"FSM maneuvers {self.fsm.maneuvers} differ from the models {tuple(self.params)}")
        if self.arbiter is not None and not found:
            found.extend(f"arbiter: {problem}" for problem in self.arbiter.problems(f))
        return found

    # -- the file -----------------------------------------------------------------------------
    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the model file (to a temporary name first, renamed when complete)."""
        path = Path(path)
        arrays: dict[str, np.ndarray] = {
            "feature_mean": np.asarray(self.feature_mean, dtype=np.float64),
            "feature_std": np.asarray(self.feature_std, dtype=np.float64),
        }
        for maneuver in self.maneuvers:
            for name in _PARAM_NAMES:
                arrays[f"{maneuver}/{name}"] = np.asarray(getattr(self.params[maneuver], name), np.float64)
        if self.fsm is not None:
            arrays["fsm/next_prob"] = self.fsm.next_prob
            arrays["fsm/mean_duration_frames"] = self.fsm.mean_duration_frames
        if self.arbiter is not None:
            arrays.update(self.arbiter.to_arrays())
        metadata = {
            "format_version": FORMAT_VERSION,
            "covariance_type": COVARIANCE_TYPE,
            "maneuvers": list(self.maneuvers),
            "fsm_maneuvers": list(self.fsm.maneuvers) if self.fsm is not None else None,
            "feature_names": list(self.feature_names),
            "feature_units": list(self.feature_units),
            "hyperparameters": dict(self.hyperparameters),
            "provenance": dict(self.provenance),
        }
        if self.arbiter is not None:
            metadata["arbiter"] = self.arbiter.metadata(self.feature_names)
        arrays["metadata"] = np.array([json.dumps(metadata, sort_keys=True)])
        tmp = path.with_name(path.name + ".tmp")
        with open(tmp, "wb") as fh:
            np.savez_compressed(fh, **arrays)  # type: ignore[arg-type]
        os.replace(tmp, path)

    @classmethod
    def load(cls, path: str | os.PathLike[str], *, max_bytes: int = MAX_FILE_BYTES) -> MetastateModels:
        """Read and validate a model file; any problem raises ``ModelFileError`` naming the file.

        *max_bytes* caps both the file size and the size of its unpacked arrays.
        """
        path = Path(path)
        try:
            size = path.stat().st_size
        except OSError as err:
            raise ModelFileError(f"{path}: cannot read model file ({err.strerror})") from err
        if size > max_bytes:
            raise ModelFileError(
                f"{path}: model file is {size} bytes, larger than the {max_bytes}-byte limit")
        try:
            with zipfile.ZipFile(path) as archive:  # sizes first: refuse a zip bomb unread
                unpacked = sum(info.file_size for info in archive.infolist())
            if unpacked > max_bytes:
                raise ModelFileError(f"{path}: model file unpacks to {unpacked} bytes, over the limit")
            with np.load(path, allow_pickle=False) as npz:
                arrays = {key: npz[key] for key in npz.files}
        except ModelFileError:
            raise
        except ValueError as err:  # numpy's refusal of pickled content lands here
            raise ModelFileError(f"{path}: not a model file ({err})") from err
        except (OSError, EOFError, zipfile.BadZipFile, KeyError, RuntimeError) as err:
            raise ModelFileError(f"{path}: truncated or corrupt model file ({err})") from err
        except Exception as err:  # zlib.error and friends from a damaged member
            raise ModelFileError(f"{path}: corrupt model file ({type(err).__name__}: {err})") from err
        return _models_from_arrays(path, arrays)


def _models_from_arrays(path: Path, arrays: dict[str, np.ndarray]) -> MetastateModels:
    """Build and validate the models from the file's arrays."""

    def fail(problem: str) -> ModelFileError:
        return ModelFileError(f"{path}: {problem}")

    meta = _read_metadata(path, arrays)
    maneuvers = meta["maneuvers"]
    names, units = meta["feature_names"], meta["feature_units"]
    if not (isinstance(maneuvers, list) and all(isinstance(m, str) for m in maneuvers)):
        raise fail("metadata 'maneuvers' is not a list of names")
    if not (isinstance(names, list) and isinstance(units, list)
            and all(isinstance(s, str) for s in names + units)):
        raise fail("metadata feature names/units are not lists of strings")
    unknown = [m for m in maneuvers if m not in MANEUVERS]
    if unknown:
        raise fail(f"unknown maneuver(s) {unknown}; expected names from {', '.join(MANEUVERS)}")
    fsm_maneuvers = meta.get("fsm_maneuvers")
    expected = {"metadata", "feature_mean", "feature_std"}
    expected |= {f"{m}/{p}" for m in maneuvers for p in _PARAM_NAMES}
    if fsm_maneuvers is not None:
        expected |= {"fsm/next_prob", "fsm/mean_duration_frames"}
    arbiter_meta = meta.get("arbiter")
    if arbiter_meta is not None:
        expected |= {"arbiter/coef", "arbiter/intercept", "arbiter/input_mean", "arbiter/input_std"}
    missing, extra = sorted(expected - arrays.keys()), sorted(arrays.keys() - expected)
    if missing or extra:
        raise fail(f"missing arrays {missing}" if missing else f"unexpected arrays {extra}")
    for key, arr in arrays.items():
        if key != "metadata" and (arr.dtype.kind not in "fi" or arr.dtype.itemsize > 8):
            raise fail(f"array {key!r} has dtype {arr.dtype}, expected float64")
    params = {
        m: MetastateParams(*(np.asarray(arrays[f"{m}/{p}"], np.float64) for p in _PARAM_NAMES))
        for m in maneuvers
    }
    fsm = None
    if fsm_maneuvers is not None:
        try:
            fsm = MetastateFsm(tuple(fsm_maneuvers), np.asarray(arrays["fsm/next_prob"], np.float64),
                               np.asarray(arrays["fsm/mean_duration_frames"], np.float64))
        except (EstimatorError, ValueError, TypeError) as err:
            raise fail(f"invalid FSM ({err})") from err
    arbiter = None
    if arbiter_meta is not None:
        try:
            arbiter = Arbiter.from_file(arrays, arbiter_meta)
        except (EstimatorError, KeyError, ValueError, TypeError) as err:
            raise fail(f"invalid arbiter ({err})") from err
    try:
        return MetastateModels(
            params=params, feature_names=tuple(names), feature_units=tuple(units),
            feature_mean=np.asarray(arrays["feature_mean"], np.float64),
            feature_std=np.asarray(arrays["feature_std"], np.float64),
            hyperparameters=meta.get("hyperparameters") or {},
            provenance=meta.get("provenance") or {}, fsm=fsm, arbiter=arbiter,
        )
    except EstimatorError as err:
        raise fail(str(err).removeprefix("inconsistent metastate models: ")) from err


def _read_metadata(path: Path, arrays: dict[str, np.ndarray]) -> dict[str, Any]:
    raw = arrays.get("metadata")
    if raw is None or raw.dtype.kind != "U" or raw.shape != (1,):
        raise ModelFileError(f"{path}: no JSON 'metadata' string array")
    try:
        meta = json.loads(str(raw[0]))
    except json.JSONDecodeError as err:
        raise ModelFileError(f"{path}: metadata is not valid JSON ({err})") from err
    if not isinstance(meta, dict):
        raise ModelFileError(f"{path}: metadata is not a JSON object")
    version = meta.get("format_version")
    if version != FORMAT_VERSION:
        raise ModelFileError(f"{path}: model format version {version!r}, this program reads {FORMAT_VERSION}")
    if meta.get("covariance_type") != COVARIANCE_TYPE:
        raise ModelFileError(f"{path}: covariance type {meta.get('covariance_type')!r}, expected 'diag'")
    for key in ("maneuvers", "feature_names", "feature_units"):
        if key not in meta:
            raise ModelFileError(f"{path}: metadata lacks {key!r}")
    return meta
