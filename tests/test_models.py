"""The model file: round trip, and rejection of every kind of bad file with ModelFileError."""

from __future__ import annotations

import json
import pickle
import zipfile
from pathlib import Path

import numpy as np
import pytest

from estimator.errors import ModelFileError
from estimator.fsm import MetastateFsm
from estimator.models import MetastateModels, MetastateParams

SEED = 7


def small_models() -> MetastateModels:
    rng = np.random.default_rng(SEED)
    f = 3
    params = {}
    for maneuver, n in (("Straight", 2), ("LeftTurn", 3)):
        trans = np.triu(rng.dirichlet(np.ones(n), size=n))
        trans /= trans.sum(axis=1, keepdims=True)
        params[maneuver] = MetastateParams(np.eye(n)[0], trans, rng.dirichlet(np.ones(2), size=n),
                                           rng.normal(size=(n, 2, f)), rng.uniform(0.5, 1.5, (n, 2, f)))
    fsm = MetastateFsm.uniform(("Straight", "LeftTurn"), 30.0)
    return MetastateModels(params, ("speed", "yaw_rate", "blinker"), ("m/s", "deg/s", "1"),
                           np.array([10.0, 0.0, 0.1]), np.array([5.0, 3.0, 0.3]),
                           hyperparameters={"n_mix": 2}, provenance={"drives": ["a.mcap"]}, fsm=fsm)


def saved(tmp_path: Path) -> Path:
    path = tmp_path / "models.npz"
    small_models().save(path)
    return path


def rewrite(path: Path, change) -> None:
    """Load the raw arrays, let *change* edit the dict, write them back as a plain npz."""
    with np.load(path, allow_pickle=False) as npz:
        arrays = {k: npz[k] for k in npz.files}
    change(arrays)
    with open(path, "wb") as fh:
        np.savez(fh, **arrays)


def test_round_trip_keeps_everything(tmp_path: Path) -> None:
    original = small_models()
    path = saved(tmp_path)
    loaded = MetastateModels.load(path)
    assert loaded.maneuvers == original.maneuvers == ("Straight", "LeftTurn")
    assert loaded.feature_names == original.feature_names
    assert loaded.feature_units == original.feature_units
    assert loaded.hyperparameters == {"n_mix": 2}
    assert loaded.provenance == {"drives": ["a.mcap"]}
    for m in original.maneuvers:
        for name in ("startprob", "transmat", "weights", "means", "covars"):
            np.testing.assert_array_equal(getattr(loaded.params[m], name), getattr(original.params[m], name))
    assert loaded.fsm is not None and original.fsm is not None
    np.testing.assert_array_equal(loaded.fsm.next_prob, original.fsm.next_prob)
    x = np.array([[12.0, 1.0, 0.0], [11.0, 2.0, 1.0]])
    np.testing.assert_allclose(loaded.normalise(x), (x - [10.0, 0.0, 0.1]) / [5.0, 3.0, 0.3])
    assert not list(tmp_path.glob("*.tmp"))


def test_truncated_file_is_rejected(tmp_path: Path) -> None:
    path = saved(tmp_path)
    data = path.read_bytes()
    for cut in (len(data) // 2, len(data) - 30, 10, 0):
        path.write_bytes(data[:cut])
        with pytest.raises(ModelFileError, match=str(path)):
            MetastateModels.load(path)


def test_oversized_file_is_rejected(tmp_path: Path) -> None:
    path = saved(tmp_path)
    with pytest.raises(ModelFileError, match="larger than"):
        MetastateModels.load(path, max_bytes=100)


def test_zip_bomb_content_is_rejected(tmp_path: Path) -> None:
    path = saved(tmp_path)
    with zipfile.ZipFile(path, "a", compression=zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("padding.npy", b"\0" * 200_000)  # compresses to almost nothing
    with pytest.raises(ModelFileError, match="unpacks to"):
        MetastateModels.load(path, max_bytes=100_000)


def test_pickle_is_rejected(tmp_path: Path) -> None:
    path = tmp_path / "models.npz"
    with open(path, "wb") as fh:
        pickle.dump({"Straight": np.zeros(3)}, fh)
    with pytest.raises(ModelFileError, match=str(path)):
        MetastateModels.load(path)


def test_object_array_inside_the_npz_is_rejected(tmp_path: Path) -> None:
    path = saved(tmp_path)
    with np.load(path, allow_pickle=False) as npz:
        arrays = {k: npz[k] for k in npz.files}
    arrays["feature_mean"] = np.array([{"evil": 1}, 2, 3], dtype=object)
    with open(path, "wb") as fh:
        np.savez(fh, **arrays)  # numpy pickles the object array
    with pytest.raises(ModelFileError, match="not a model file"):
        MetastateModels.load(path)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda a: a.__setitem__("LeftTurn/means", a["LeftTurn/means"][:, :, :2]), "means has shape"),
        (lambda a: a.__setitem__("LeftTurn/transmat", a["LeftTurn/transmat"][:2]), "transmat has shape"),
        (lambda a: a.__setitem__("Straight/covars", -a["Straight/covars"]), "positive definite"),
        (lambda a: a.__setitem__("Straight/transmat", 2 * a["Straight/transmat"]), "probability"),
        (lambda a: a.__setitem__("feature_std", np.array([1.0, np.nan, 1.0])), "feature_std"),
        (lambda a: a.__setitem__("Straight/weights", np.full((2, 2), np.inf)), "non-finite"),
        (lambda a: a.pop("LeftTurn/weights"), "missing arrays"),
        (lambda a: a.__setitem__("extra", np.zeros(2)), "unexpected arrays"),
        (lambda a: a.__setitem__("Straight/means", a["Straight/means"].astype(np.complex128)), "dtype"),
    ],
)
def test_wrong_arrays_are_rejected(tmp_path: Path, change, message: str) -> None:
    path = saved(tmp_path)
    rewrite(path, change)
    with pytest.raises(ModelFileError, match=message) as info:
        MetastateModels.load(path)
    assert str(path) in str(info.value) and "\n" not in str(info.value)


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda m: m.__setitem__("format_version", 99), "format version 99"),
        (lambda m: m.__setitem__("maneuvers", ["Straight", "Drift"]), "unknown maneuver"),
        (lambda m: m.__setitem__("covariance_type", "full"), "covariance type"),
        (lambda m: m.pop("feature_names"), "lacks 'feature_names'"),
        (lambda m: m.__setitem__("feature_units", ["m/s"]), "units"),
    ],
)
def test_wrong_metadata_is_rejected(tmp_path: Path, edit, message: str) -> None:
    path = saved(tmp_path)

    def change(arrays: dict[str, np.ndarray]) -> None:
        meta = json.loads(str(arrays["metadata"][0]))
        edit(meta)
        arrays["metadata"] = np.array([json.dumps(meta)])

    rewrite(path, change)
    with pytest.raises(ModelFileError, match=message):
        MetastateModels.load(path)


def test_missing_file_and_non_json_metadata(tmp_path: Path) -> None:
    with pytest.raises(ModelFileError, match="cannot read"):
        MetastateModels.load(tmp_path / "absent.npz")
    path = saved(tmp_path)
    rewrite(path, lambda a: a.__setitem__("metadata", np.array(["{not json"])))
    with pytest.raises(ModelFileError, match="JSON"):
        MetastateModels.load(path)


def test_log_likelihood_includes_the_normalisation_jacobian() -> None:
    models = small_models()
    x = np.array([[12.0, 1.0, 0.0], [11.0, 2.0, 1.0], [9.0, -1.0, 0.0]])
    z_score = float(models.to_hmm("LeftTurn").score(models.normalise(x)))
    assert models.log_likelihood("LeftTurn", x) == pytest.approx(z_score - 3 * np.log(5.0 * 3.0 * 0.3))
