"""A consumer GNSS receiver: 10 Hz fixes with a slowly wandering bias plus white noise.

The horizontal error per axis is a first-order Gauss-Markov process (time constant
``bias_tau_s``, the multipath / atmosphere part that makes consecutive fixes agree with each other)
plus independent white noise. With the default split, 80 % of the error variance is bias:
sigma_bias = 0.894 sigma, sigma_white = 0.447 sigma, so each axis has standard deviation sigma and
the horizontal error has RMS sqrt(2) sigma. ``sigma_m`` = 1.06 gives the ~1.5 m horizontal RMS of a
good phone or automotive receiver under open sky.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from replay.records import GpsFix

GPS_TOPIC = "/gps/fix"
STATUS_FIX = 0  # sensor_msgs/NavSatStatus.STATUS_FIX


@dataclass(frozen=True)
class GpsErrorModel:
    """Per-axis error standard deviation and how it is split between bias and white noise."""

    sigma_m: float = 1.06
    bias_fraction: float = 0.8  # share of the variance that is slowly varying
    bias_tau_s: float = 60.0
    altitude_m: float = 20.0

    @property
    def horizontal_rms_m(self) -> float:
        return float(np.sqrt(2.0) * self.sigma_m)

    def errors(self, t_s: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """East, north and up errors (m) at times *t_s* (increasing)."""
        sigma_b = self.sigma_m * np.sqrt(self.bias_fraction)
        sigma_w = self.sigma_m * np.sqrt(1.0 - self.bias_fraction)
        out = []
        for scale in (1.0, 1.0, 1.5):  # vertical error ~1.5x horizontal, as for GNSS geometry
            bias = np.empty(len(t_s))
            bias[0] = rng.normal(0.0, sigma_b)
            dt = np.diff(t_s, prepend=t_s[0])
            for i in range(1, len(t_s)):
                phi = np.exp(-dt[i] / self.bias_tau_s)  # b_k = phi b_{k-1} + sqrt(1 - phi^2) sigma_b w_k
                bias[i] = phi * bias[i - 1] + np.sqrt(1.0 - phi * phi) * sigma_b * rng.normal()
            out.append(scale * (bias + rng.normal(0.0, sigma_w, size=len(t_s))))
        return out[0], out[1], out[2]

    def covariance(self) -> tuple[float, ...]:
        """The NavSatFix ``position_covariance`` (row-major ENU, m^2, type DIAGONAL_KNOWN)."""
        var = self.sigma_m**2
        return (var, 0.0, 0.0, 0.0, var, 0.0, 0.0, 0.0, (1.5 * self.sigma_m) ** 2)


def gps_fixes(
    t_ns: np.ndarray,
    lat: np.ndarray,
    lon: np.ndarray,
    error_east: np.ndarray,
    error_north: np.ndarray,
    error_up: np.ndarray,
    model: GpsErrorModel,
) -> list[GpsFix]:
    """NavSatFix records at the true positions displaced by the given ENU errors."""
    metres_per_deg_lat = 111_132.0
    metres_per_deg_lon = 111_320.0 * np.cos(np.radians(lat))
    noisy_lat = lat + error_north / metres_per_deg_lat
    noisy_lon = lon + error_east / metres_per_deg_lon
    cov = model.covariance()
    return [
        GpsFix(int(t), GPS_TOPIC, float(la), float(lo), float(model.altitude_m + up), STATUS_FIX, cov)
        for t, la, lo, up in zip(t_ns, noisy_lat, noisy_lon, error_up, strict=True)
    ]
