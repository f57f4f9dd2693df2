"""The local projection: PROJ's transverse Mercator around the drive's first fix."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from pyproj import Geod, Transformer

from geo.projection import LocalProjection

ORIGINS = [(60.1699, 24.9384), (-33.86, 151.21), (0.0, -179.99), (78.2, 15.6)]


@pytest.mark.parametrize(("lat0", "lon0"), ORIGINS)
def test_the_pipeline_equals_pyprojs_from_crs_exactly(lat0: float, lon0: float) -> None:
    """The pipeline given directly (fast to make) is the operation from_crs resolves to."""
    local = f"+proj=tmerc +lat_0={lat0!r} +lon_0={lon0!r} +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m +no_defs"
    forward = Transformer.from_crs("EPSG:4326", local, always_xy=True)
    inverse = Transformer.from_crs(local, "EPSG:4326", always_xy=True)
    rng = np.random.default_rng(7)
    lat = np.clip(lat0 + rng.uniform(-0.3, 0.3, 2000), -89.9, 89.9)
    lon = lon0 + rng.uniform(-0.3, 0.3, 2000)
    proj = LocalProjection(lat0, lon0)
    x, y = proj.to_local(lat, lon)
    ex, ey = forward.transform(lon, lat)
    np.testing.assert_array_equal(x, ex)
    np.testing.assert_array_equal(y, ey)
    back_lat, back_lon = proj.to_geodetic(x, y)
    e_lon, e_lat = inverse.transform(x, y)
    np.testing.assert_allclose(back_lat, e_lat, rtol=0, atol=1e-12)
    np.testing.assert_allclose(back_lon, e_lon, rtol=0, atol=1e-12)
    assert proj.point_to_local(float(lat[0]), float(lon[0])) == (float(x[0]), float(y[0]))
    back = proj.point_to_geodetic(float(x[0]), float(y[0]))
    assert back[0] == pytest.approx(lat[0], abs=1e-11)
    assert (back[1] - lon[0] + 180.0) % 360.0 - 180.0 == pytest.approx(0.0, abs=1e-11)  # the antimeridian


def test_distances_are_true_near_the_origin_and_the_projection_pickles() -> None:
    proj = LocalProjection(60.1699, 24.9384)
    assert proj.point_to_local(60.1699, 24.9384) == pytest.approx((0.0, 0.0), abs=1e-9)
    x, y = proj.point_to_local(60.1799, 24.9584)
    _, _, metres = Geod(ellps="WGS84").inv(24.9384, 60.1699, 24.9584, 60.1799)
    assert float(np.hypot(x, y)) == pytest.approx(metres, rel=1e-5)
    again = pickle.loads(pickle.dumps(proj))  # a fleet worker receives it pickled
    assert again.point_to_local(60.1799, 24.9584) == (x, y)


def test_an_origin_out_of_range_is_refused() -> None:
    with pytest.raises(ValueError, match="out of range"):
        LocalProjection(91.0, 0.0)
