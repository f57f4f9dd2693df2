"""Local metric coordinates around an origin, with pyproj.

Every drive is processed in a local tangent frame: x metres east, y metres north of an origin,
from a transverse Mercator projection centred on that origin (scale factor 1 on the central
meridian, so distances within a few kilometres are true to well under 0.1 %). The origin of a drive
is its first valid GPS fix; the map is projected with the same object so both share one frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike
from pyproj import Transformer
from pyproj.enums import TransformDirection

_INVERSE = TransformDirection.INVERSE


@dataclass(frozen=True)
class LocalProjection:
    """WGS84 lat/lon (degrees) <-> local x east / y north (metres) around (origin_lat, origin_lon)."""

    origin_lat: float
    origin_lon: float
    _transformer: Transformer = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not (-90.0 <= self.origin_lat <= 90.0 and -180.0 <= self.origin_lon <= 180.0):
            raise ValueError(f"projection origin out of range: lat={self.origin_lat}, lon={self.origin_lon}")
        # The PROJ pipeline that Transformer.from_crs("EPSG:4326", "+proj=tmerc ...") resolves to,
        # given directly: the same operation and bit-identical results, made in 0.06 ms instead of
        # ~10 ms per direction (from_crs searches the CRS database: a third of a short drive's work
        # in a fleet run). The inverse runs the same pipeline backwards.
        pipeline = (
            "+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad "
            f"+step +proj=tmerc +lat_0={self.origin_lat!r} +lon_0={self.origin_lon!r} "
            "+k=1 +x_0=0 +y_0=0 +ellps=WGS84"
        )
        object.__setattr__(self, "_transformer", Transformer.from_pipeline(pipeline))

    def to_local(self, lat: ArrayLike, lon: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Project degrees to metres; accepts scalars or arrays, returns float arrays."""
        x, y = self._transformer.transform(np.asarray(lon, dtype=float), np.asarray(lat, dtype=float))
        return np.asarray(x, dtype=float), np.asarray(y, dtype=float)

    def to_geodetic(self, x: ArrayLike, y: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Inverse of :meth:`to_local`: returns (lat, lon) in degrees."""
        lon, lat = self._transformer.transform(np.asarray(x, dtype=float), np.asarray(y, dtype=float),
                                               direction=_INVERSE)
        return np.asarray(lat, dtype=float), np.asarray(lon, dtype=float)

    def point_to_local(self, lat: float, lon: float) -> tuple[float, float]:
        """Scalar fast path (no array allocation) for per-fix use."""
        x, y = self._transformer.transform(lon, lat)
        return float(x), float(y)

    def point_to_geodetic(self, x: float, y: float) -> tuple[float, float]:
        lon, lat = self._transformer.transform(x, y, direction=_INVERSE)
        return float(lat), float(lon)
