"""Stereo vision: camera model, Eq. 4.1 lookup-table undistortion, colour blobs, triangulation.

The algorithms are C++ (``nico._core.vision``); this module re-exports them and adds what needs the
model files: the peripheral stereo rig and the object colours read from ``models/nico/*.xml``.

Conventions (see ``cpp/nico/vision/camera_model.hpp``): eye frame of thesis Fig. 6.5 (origin at the
left camera's focal point, X toward the right camera, Y down, Z forward), positions in mm; OpenCV
pixel centres; distortion x' = x (1 + K1 r^2 + K2 r^4) on normalised coordinates; images are numpy
uint8 (H, W, 3) in RGB order unless a ``ChannelOrder.BGR`` is configured.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np

from nico._core.vision import (
    NICO_BASELINE_MM,
    NICO_DEFAULT_K1,
    NICO_DEFAULT_K2,
    NICO_PERIPHERAL_FOVY_DEG,
    AnalyticObservation,
    AnalyticOptions,
    Blob,
    BlobDetector,
    BlobParams,
    BlobStatus,
    CameraModel,
    ChannelOrder,
    ColourPreset,
    HsvRange,
    Interpolation,
    ObjectColour,
    PixelDomain,
    PointResult,
    RenderOptions,
    SphereSpec,
    StereoEstimate,
    StereoObservation,
    StereoPipeline,
    StereoPipelineConfig,
    StereoRig,
    TriangulationMethod,
    UndistortLut,
    VisionError,
    colour_preset,
    colour_presets,
    default_object_colours,
    distort_image,
    load_camera_yaml,
    load_stereo_yaml,
    perceive_point,
    perceive_points,
    quantise_pixel,
    reference_process,
    render_spheres,
    rgb_to_hsv,
    save_camera_yaml,
    save_stereo_yaml,
    sphere_image_area,
    sphere_image_centre,
    triangulate_normalised,
    triangulate_pixels,
)
from nico.core.paths import models_dir
from nico.core.robot_description import NICO, RobotDescription

__all__ = [
    "NICO_BASELINE_MM",
    "NICO_DEFAULT_K1",
    "NICO_DEFAULT_K2",
    "NICO_PERIPHERAL_FOVY_DEG",
    "RESOLUTIONS",
    "height_of",
    "BALL_METHODS",
    "BALL_RADIUS_MM",
    "AnalyticObservation",
    "AnalyticOptions",
    "Blob",
    "BlobDetector",
    "BlobParams",
    "BlobStatus",
    "CameraModel",
    "ChannelOrder",
    "ColourPreset",
    "HsvRange",
    "Interpolation",
    "ObjectColour",
    "PixelDomain",
    "PointResult",
    "RenderOptions",
    "SphereSpec",
    "StereoEstimate",
    "StereoObservation",
    "StereoPipeline",
    "StereoPipelineConfig",
    "StereoRig",
    "TriangulationMethod",
    "UndistortLut",
    "VisionError",
    "ball_pipeline",
    "colour_preset",
    "colour_presets",
    "default_object_colours",
    "distort_image",
    "load_camera_yaml",
    "load_stereo_yaml",
    "object_colours_from_model",
    "peripheral_rig_from_model",
    "perceive_point",
    "perceive_points",
    "perception_errors",
    "quantise_pixel",
    "reference_process",
    "render_spheres",
    "rgb_to_hsv",
    "robot_rig",
    "save_camera_yaml",
    "save_stereo_yaml",
    "sphere_image_area",
    "sphere_image_centre",
    "triangulate_normalised",
    "triangulate_pixels",
]

#: The camera resolutions the thesis uses, (width, height).
RESOLUTIONS: tuple[tuple[int, int], ...] = ((80, 60), (160, 120), (320, 240), (640, 480))
#: Radius of the phi 19.05 mm end-effector and target balls [mm].
BALL_RADIUS_MM = 19.05 / 2
#: How ``ball_pipeline`` locates a ball's image: "centroid", the colour blob's centroid (the thesis's, §4.2.1:
#: "The projection ... on each camera image plane is replaced by its centroid"), or "outline", the sphere's
#: predicted outline fitted to the blob's edge (beyond the thesis).
BALL_METHODS = ("centroid", "outline")

# Geom names in the model files -> object names of the vision defaults: Nico's hand balls are "hand_ball".
_GEOM_OBJECTS = {
    NICO.hand_geom: "hand_ball",
    **dict.fromkeys(NICO.other_hand_geoms, "hand_ball"),
    "target_ball": "target_ball",
}


def _model_files(paths: Iterable[str | Path] | None) -> list[Path]:
    if paths is not None:
        return [Path(p) for p in paths]
    folder = models_dir() / "nico"
    return [folder / "nico.xml", *sorted(folder.glob("scene_*.xml"))]


def _camera_position_m(root: ET.Element, camera: str) -> tuple[np.ndarray, float]:
    """World position at qpos = 0 (body frames are axis-aligned there, nico.xml) and fovy of a camera."""
    parents = {child: parent for parent in root.iter() for child in parent}
    for element in root.iter("camera"):
        if element.get("name") != camera:
            continue
        position = np.zeros(3)
        node: ET.Element | None = element
        while node is not None:
            if node.tag in ("camera", "body") and node.get("pos"):
                position += np.array([float(v) for v in node.get("pos", "0 0 0").split()])
            node = parents.get(node)
        return position, float(element.get("fovy", "45"))
    raise VisionError(f"no camera named '{camera}' in the model")


def height_of(width: int) -> int:
    """The image height at the cameras' 4:3 aspect [px]."""
    return width * 3 // 4


def peripheral_rig_from_model(
    width: int = 320,
    height: int | None = None,
    k1: float = NICO_DEFAULT_K1,
    k2: float = NICO_DEFAULT_K2,
    robot: RobotDescription = NICO,
) -> StereoRig:
    """The parallel stereo rig of ``robot``'s cameras.left and cameras.right with fovy and baseline read from
    its model (Nico's ``models/nico/nico.xml`` by default).

    Intrinsics are the simulator's (square pixels, principal point at the image centre, fy from fovy);
    K1/K2 default to the simulator's peripheral lens until calibration replaces them. ``height`` defaults to
    the 4:3 height of ``width``.
    """
    height = height_of(width) if height is None else height
    root = ET.parse(robot.model).getroot()
    left, fovy_left = _camera_position_m(root, robot.left_camera)
    right, fovy_right = _camera_position_m(root, robot.right_camera)
    baseline_mm = float(np.linalg.norm(left - right) * 1000.0)
    cam_left = CameraModel.from_fovy(width, height, fovy_left, k1, k2)
    cam_right = CameraModel.from_fovy(width, height, fovy_right, k1, k2)
    return StereoRig.parallel(cam_left, cam_right, baseline_mm)


def robot_rig(
    width: int = 320, calibration: str | Path | None = None, robot: RobotDescription = NICO
) -> StereoRig:
    """The peripheral rig the robot perceives with at ``width`` (4:3): its own stereo calibration (a
    stereo.yaml of ``nico calibrate-cameras`` or ``nico develop``'s cameras stage) scaled to that resolution,
    or, without one, the simulator's true cameras (``peripheral_rig_from_model``)."""
    if calibration is None:
        return peripheral_rig_from_model(width, robot=robot)
    return load_stereo_yaml(str(calibration)).scaled_to(width, height_of(width))


def object_colours_from_model(
    paths: Iterable[str | Path] | None = None, hue_half_width: int = 7
) -> list[ObjectColour]:
    """Thresholds from the rgba of the ball and ``obj_*`` geoms in the model files.

    Objects the files do not define keep their default (``default_object_colours()``); the order is
    the defaults' (hand_ball, target_ball, obj_LL, obj_M, obj_RR, obj_L, obj_R, obj_B).
    """
    materials: dict[str, str] = {}
    geoms: dict[str, tuple[str | None, str | None]] = {}
    for path in _model_files(paths):
        if not path.is_file():
            continue
        root = ET.parse(path).getroot()
        for m in root.iter("material"):
            if m.get("name") and m.get("rgba"):
                materials[m.get("name", "")] = m.get("rgba", "")
        for g in root.iter("geom"):
            name = g.get("name", "")
            if name in _GEOM_OBJECTS or name.startswith("obj_"):
                geoms[name] = (g.get("rgba"), g.get("material"))
    found: dict[str, ObjectColour] = {}
    for name, (rgba, material) in geoms.items():
        text = rgba or (materials.get(material) if material else None)
        if not text:
            continue
        r, g, b = (float(v) for v in text.split()[:3])
        obj = _GEOM_OBJECTS.get(name, name)
        found[obj] = ObjectColour(obj, HsvRange.around_rgb(r, g, b, hue_half_width))
    out = [found.pop(d.object, d) for d in default_object_colours()]
    return out + list(found.values())


def ball_pipeline(
    rig: StereoRig,
    objects: Sequence[ObjectColour] | None = None,
    interpolation: Interpolation = Interpolation.INTEGER_PART,
    correct_whole_frame: bool = False,
    min_area_fraction: float = 0.0,
    method: str = "centroid",
) -> StereoPipeline:
    """A pipeline for the phi 19.05 mm balls, locating each ball's image by ``method`` (``BALL_METHODS``):

    - "centroid" (the thesis's): the blob's centroid is triangulated as it is, so a rim hidden by the hand
      pulls it away from the ball's centre, and so does the perspective offset of the sphere's image.
    - "outline" (beyond the thesis): the sphere's predicted outline (perspective included) is fitted to the
      blob's edge, so a hidden rim does not pull it away (the centroid, corrected for the perspective
      offset, is the fallback where the fit fails).

    ``min_area_fraction`` > 0 reports a ball partly hidden (e.g. behind the hand) when its blob covers less
    than that fraction of a whole ball's image — with "outline" only: the thesis's centroid has no model of
    the ball's image to tell, and keeps a partly hidden ball's centroid.
    """
    if method not in BALL_METHODS:
        raise VisionError(f"ball method must be one of {BALL_METHODS}, got '{method}'")
    config = StereoPipelineConfig(
        interpolation=interpolation,
        correct_whole_frame=correct_whole_frame,
        sphere_radius_mm=BALL_RADIUS_MM if method == "outline" else 0.0,
        min_area_fraction=min_area_fraction if method == "outline" else 0.0,
    )
    return StereoPipeline(rig, list(objects) if objects is not None else None, config)


def perception_errors(rig: StereoRig, points_mm: np.ndarray, quantise: bool = True) -> dict[str, np.ndarray]:
    """The analytic stereo perception error of N eye-frame points [mm] (thesis "stereo perception error").

    Returns ``perceived_mm`` (N, 3; NaN rows where not visible), ``visible`` (N,), ``error_mm`` (N,;
    NaN where not visible), ``bound_mm`` and ``bound_linear_mm`` (N,), ``sigma_mm`` (N, 3).
    """
    points = np.ascontiguousarray(points_mm, dtype=float).reshape(-1, 3)
    batch = perceive_points(rig, points, AnalyticOptions(quantise=quantise))
    error = np.linalg.norm(batch["position_mm"] - points, axis=1)
    error[~batch["visible"]] = math.nan
    return {
        "perceived_mm": batch["position_mm"],
        "visible": batch["visible"],
        "error_mm": error,
        "bound_mm": batch["bound_mm"],
        "bound_linear_mm": batch["bound_linear_mm"],
        "sigma_mm": batch["sigma_mm"],
    }
