"""A front camera for simulated drives: a perspective rendering of the mapped roads around the ego.

Not photo-realism: enough for a person to relate the picture to the drive (the road ahead, its
lanes, the junction coming up, the turn being made). Every lane of the SUMO network is cut into
short ground quads once; each frame transforms the quads near the ego into a pinhole camera
(1.3 m above the ground, pitched down 7 degrees), clips them at the near plane, and paints them far
to near with Pillow: sky, ground, asphalt (lanes and junction areas), white lane markings.
"""

from __future__ import annotations

import io
import zlib
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np
from PIL import Image, ImageDraw

from replay.records import CameraImage
from sim.kinematics import Kinematics
from sim.network import Network
from sim.run import NO_SURROUNDINGS, Surroundings

CAMERA_NAME = "front"
CAMERA_TOPIC = "/camera/front/image/compressed"
WIDTH, HEIGHT = 256, 144
HFOV_DEG = 80.0
CAMERA_HEIGHT_M = 1.3
PITCH_DOWN_DEG = 7.0
VIEW_RANGE_M = 150.0
NEAR_M = 0.5
QUAD_LENGTH_M = 3.0
JPEG_QUALITY = 35

SKY_TOP, SKY_HORIZON = (110, 150, 205), (190, 210, 230)
GROUND = (105, 120, 95)
ASPHALT = (70, 70, 74)
JUNCTION = (78, 78, 82)
MARKING = (235, 235, 235)
VEHICLE_COLOURS = ((150, 30, 30), (30, 60, 140), (40, 40, 40), (200, 200, 200), (120, 120, 125), (20, 90, 60))


@dataclass(frozen=True)
class RoadGeometry:
    """Ground polygons (N, K, 2) in net x, y, their centres (N, 2), fill colours, marking segments."""

    polygons: list[np.ndarray]
    centres: np.ndarray
    colours: list[tuple[int, int, int]]
    marking_segments: np.ndarray  # (M, 2, 2) start/end points of marking pieces
    marking_centres: np.ndarray  # (M, 2)


def _offset_polyline(points: np.ndarray, offset: float) -> np.ndarray:
    """The polyline shifted *offset* metres to its left."""
    d = np.gradient(points, axis=0)
    n = np.stack([-d[:, 1], d[:, 0]], axis=1)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-9)
    return points + offset * n


def _resample(points: np.ndarray, step: float) -> np.ndarray:
    seg = np.hypot(*np.diff(points, axis=0).T)
    s = np.concatenate(([0.0], np.cumsum(seg)))
    if s[-1] < 1e-6:
        return points[:1]
    n = max(2, int(np.ceil(s[-1] / step)) + 1)
    si = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(si, s, points[:, 0]), np.interp(si, s, points[:, 1])], axis=1)


def road_geometry(network: Network) -> RoadGeometry:
    """Cut every lane into ground quads and every lane border into marking segments (once per net)."""
    polygons: list[np.ndarray] = []
    colours: list[tuple[int, int, int]] = []
    marks: list[np.ndarray] = []
    for node in network.net.getNodes():
        shape = np.asarray(node.getShape(), dtype=float)
        if len(shape) >= 3:
            polygons.append(shape[:, :2])
            colours.append(JUNCTION)
    for edge in network.net.getEdges(withInternal=False):
        lanes = edge.getLanes()
        for lane in lanes:
            centre = _resample(np.asarray(lane.getShape(), dtype=float)[:, :2], QUAD_LENGTH_M)
            if len(centre) < 2:
                continue
            half = lane.getWidth() / 2
            left, right = _offset_polyline(centre, half), _offset_polyline(centre, -half)
            for i in range(len(centre) - 1):
                polygons.append(np.stack([left[i], left[i + 1], right[i + 1], right[i]]))
                colours.append(ASPHALT)
            dashed = lane.getIndex() < len(lanes) - 1  # a same-direction lane to the left
            border = _offset_polyline(centre, half)
            for i in range(len(border) - 1):
                if not dashed or i % 2 == 0:
                    marks.append(border[i : i + 2])
            if lane.getIndex() == 0:  # road edge on the right
                edge_line = _offset_polyline(centre, -half)
                marks.extend(edge_line[i : i + 2] for i in range(len(edge_line) - 1))
    centres = np.array([p.mean(axis=0) for p in polygons])
    segments = np.array(marks) if marks else np.zeros((0, 2, 2))
    return RoadGeometry(polygons, centres, colours, segments, segments.mean(axis=1))


class PinholeCamera:
    """World ground points (z = 0) -> pixel coordinates for a camera at a given ego pose."""

    def __init__(self) -> None:
        self.f = (WIDTH / 2) / np.tan(np.radians(HFOV_DEG / 2))
        self.cx, self.cy = WIDTH / 2, HEIGHT / 2
        self.sin_p, self.cos_p = np.sin(np.radians(PITCH_DOWN_DEG)), np.cos(np.radians(PITCH_DOWN_DEG))

    def to_camera(
        self, pts: np.ndarray, x: float, y: float, heading: float, z: np.ndarray | float = 0.0
    ) -> np.ndarray:
        """(..., 2) points at height *z* above the ground -> (..., 3) camera (right, down, forward)."""
        dx, dy = pts[..., 0] - x, pts[..., 1] - y
        fwd = dx * np.cos(heading) + dy * np.sin(heading)
        left = -dx * np.sin(heading) + dy * np.cos(heading)
        down = CAMERA_HEIGHT_M - np.broadcast_to(z, fwd.shape)
        # pitch the camera down: rotate (down, forward) about the right axis
        return np.stack(
            [-left, down * self.cos_p - fwd * self.sin_p, down * self.sin_p + fwd * self.cos_p], -1
        )

    def project(self, cam: np.ndarray) -> list[tuple[float, float]]:
        return [(self.cx + self.f * p[0] / p[2], self.cy + self.f * p[1] / p[2]) for p in cam]

    @property
    def horizon_v(self) -> float:
        return self.cy - self.f * self.sin_p / self.cos_p


def _clip_near(poly: np.ndarray) -> np.ndarray:
    """Sutherland-Hodgman clip of a camera-frame polygon against the plane forward = NEAR_M."""
    out = []
    for i in range(len(poly)):
        a, b = poly[i - 1], poly[i]
        a_in, b_in = a[2] >= NEAR_M, b[2] >= NEAR_M
        if a_in != b_in:
            t = (NEAR_M - a[2]) / (b[2] - a[2])
            out.append(a + t * (b - a))
        if b_in:
            out.append(b)
    return np.array(out)


def _background(camera: PinholeCamera) -> Image.Image:
    img = Image.new("RGB", (WIDTH, HEIGHT), GROUND)
    draw = ImageDraw.Draw(img)
    horizon = round(camera.horizon_v)
    for v in range(max(horizon, 0)):
        w = v / max(horizon, 1)
        draw.line(
            [(0, v), (WIDTH, v)],
            fill=tuple(int(a + (b - a) * w) for a, b in zip(SKY_TOP, SKY_HORIZON, strict=False)),
        )
    return img


def render_frame(geometry: RoadGeometry, camera: PinholeCamera, background: Image.Image,
                 x: float, y: float, heading: float,
                 vehicles: Sequence[VehicleBox] = ()) -> bytes:  # fmt: skip
    """One JPEG frame of the view from the ego at (x, y, heading), with the given other vehicles."""
    img = background.copy()
    draw = ImageDraw.Draw(img)
    rel = geometry.centres - (x, y)
    ahead = rel @ np.array([np.cos(heading), np.sin(heading)])
    near = np.flatnonzero((np.hypot(rel[:, 0], rel[:, 1]) < VIEW_RANGE_M) & (ahead > -15.0))
    for i in near[np.argsort(-ahead[near])]:  # painter's algorithm: far to near
        cam = _clip_near(camera.to_camera(geometry.polygons[i], x, y, heading))
        if len(cam) >= 3:
            draw.polygon(camera.project(cam), fill=geometry.colours[i])
    if len(geometry.marking_centres):
        mrel = geometry.marking_centres - (x, y)
        m_ahead = mrel @ np.array([np.cos(heading), np.sin(heading)])
        for i in np.flatnonzero((np.hypot(mrel[:, 0], mrel[:, 1]) < 60.0) & (m_ahead > 0.0)):
            seg = camera.to_camera(geometry.marking_segments[i], x, y, heading)
            if (seg[:, 2] > NEAR_M).all():
                draw.line(camera.project(seg), fill=MARKING, width=1)
    _draw_vehicles(draw, camera, vehicles, x, y, heading)
    buf = io.BytesIO()
    img.save(buf, format="JPEG", quality=JPEG_QUALITY, optimize=True)
    return buf.getvalue()


@dataclass(frozen=True)
class VehicleBox:
    """Another vehicle as a box: rear-centre-to-front footprint on the ground and a height."""

    front_x: float
    front_y: float
    heading: float  # rad, CCW from east
    length: float
    width: float
    height: float
    colour: tuple[int, int, int]


def _vehicle_colour(vehicle_id: str, is_truck: bool) -> tuple[int, int, int]:
    if is_truck:
        return (215, 215, 205)
    return VEHICLE_COLOURS[zlib.crc32(vehicle_id.encode()) % len(VEHICLE_COLOURS)]


def vehicles_at(surroundings: Surroundings, t_s: float, ego_id: str) -> list[VehicleBox]:
    """The other vehicles SUMO recorded at time *t_s* (the ego itself excluded)."""
    boxes = []
    for i in surroundings.at(t_s):
        vid = str(surroundings.vehicle_id[i])
        if vid == ego_id:
            continue
        length = float(surroundings.length_m[i])
        truck = length > 8.0
        boxes.append(
            VehicleBox(
                float(surroundings.x[i]), float(surroundings.y[i]),
                float(np.radians(90.0 - surroundings.angle_deg[i])), length,
                2.5 if truck else 1.8, 3.4 if truck else 1.45, _vehicle_colour(vid, truck),
            )
        )  # fmt: skip
    return boxes


def _draw_vehicles(
    draw: ImageDraw.ImageDraw, camera: PinholeCamera, vehicles: Sequence[VehicleBox], x: float, y: float,
    heading: float,
) -> None:  # fmt: skip
    """Each vehicle's silhouette (convex hull of its projected box), far to near, roof shaded."""
    forward = np.array([np.cos(heading), np.sin(heading)])
    ahead = [(float((np.array([v.front_x, v.front_y]) - (x, y)) @ forward), v) for v in vehicles]
    for _dist, v in sorted((a for a in ahead if 0.0 < a[0] < VIEW_RANGE_M), key=lambda a: -a[0]):
        d = np.array([np.cos(v.heading), np.sin(v.heading)])
        n = np.array([-d[1], d[0]]) * v.width / 2
        front = np.array([v.front_x, v.front_y])
        rear = front - d * v.length
        foot = np.array([front + n, front - n, rear - n, rear + n])
        corners = np.concatenate([foot, foot])
        z = np.array([0.0] * 4 + [v.height] * 4)
        cam = camera.to_camera(corners, x, y, heading, z)
        if (cam[:, 2] < NEAR_M).any():
            continue
        pts = np.array(camera.project(cam))
        hull = _convex_hull(pts)
        draw.polygon([tuple(p) for p in hull], fill=v.colour, outline=(40, 40, 40))
        top = np.array(camera.project(cam[4:]))
        draw.polygon([tuple(p) for p in top], fill=tuple(int(c * 0.8) for c in v.colour))


def _cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _convex_hull(points: np.ndarray) -> np.ndarray:
    """Andrew's monotone chain on a few 2-D points."""
    pts = sorted(map(tuple, points))

    def half(seq: list[tuple[float, float]]) -> list[tuple[float, float]]:
        out: list[tuple[float, float]] = []
        for p in seq:
            while len(out) >= 2 and _cross(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(pts[::-1])
    return np.array(lower[:-1] + upper[:-1])


def camera_images(
    network: Network,
    kin: Kinematics,
    t_ns: np.ndarray,
    rate_hz: float,
    surroundings: Surroundings = NO_SURROUNDINGS,
    ego_id: str = "",
) -> Iterator[CameraImage]:
    """JPEG frames at *rate_hz* along the drive (generated lazily, in time order)."""
    geometry = road_geometry(network)
    camera = PinholeCamera()
    background = _background(camera)
    every = max(1, round(1.0 / (rate_hz * float(kin.t_s[1] - kin.t_s[0]))))
    for i in range(0, len(kin.t_s), every):
        others = vehicles_at(surroundings, float(kin.t_s[i]), ego_id)
        pose = float(kin.x[i]), float(kin.y[i]), float(kin.heading_rad[i])
        data = render_frame(geometry, camera, background, *pose, vehicles=others)
        yield CameraImage(int(t_ns[i]), CAMERA_TOPIC, CAMERA_NAME, data, "jpeg")
