"""The arm's segments in the robot's images, told apart by colour as the thesis taped them (§5.2, Fig. 5.10):
each segment's pixels, and a segment's axis in an image.

A segment's axis is found in each image, not triangulated: a line through a point projects onto a line
through that point's image, so a lower arm aimed at a target passes through the target in both images,
while the two cameras' planes of the axis, 45 mm apart, meet too obliquely for its 3-D direction to be
reliable from pixels.
"""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np

from nico._core.vision import CameraModel, HsvRange

#: The tape's colours (RGB in [0, 1]). Fig. 5.10's caption marks the upper arm red and the lower arm pink
#: (its text says the reverse); the shades are ours, apart in hue from each other and from the target ball.
TAPE_RGB = {"upper": (0.9, 0.05, 0.05), "lower": (1.0, 0.45, 0.75)}
HUE_HALF_WIDTH = 5  #: OpenCV hue units (0..179) either side of a tape's hue
MIN_PIXELS = 30  #: fewer pixels of a segment in an image than this and it is not seen there
#: the segment's pixels at least this much longer than wide, or its direction is not seen (a stub cut by the
#: border, or the thick lower arm seen nearly end on)
MIN_ELONGATION = 1.5
#: the segment cut by the image's edge along more than this share of its length: what is left of it is a stub
#: whose long side is the edge, not the segment
MAX_EDGE_SHARE = 0.5
MAX_PIXELS = 400  #: pixels per image the axis fit undistorts (evenly spaced through the segment's)


@dataclasses.dataclass(frozen=True)
class ImageAxis:
    centre_px: np.ndarray  #: the segment's pixels' centroid, lens distortion removed [px]
    direction: np.ndarray  #: unit direction of their principal axis in the image (its sign arbitrary)


def colour_mask(image: np.ndarray, rgb: tuple[float, float, float], hue_half_width: int = HUE_HALF_WIDTH):
    """(H, W) bool: the pixels of an RGB uint8 ``image`` within ``hue_half_width`` of ``rgb``'s hue and
    saturated and bright enough to be tape (not the grey robot, the table or shadow)."""
    box = HsvRange.around_rgb(*rgb, hue_half_width=hue_half_width)
    hsv = cv2.cvtColor(np.ascontiguousarray(image), cv2.COLOR_RGB2HSV)
    h, s, v = hsv[..., 0], hsv[..., 1], hsv[..., 2]
    if box.h_lo <= box.h_hi:
        hue = (h >= box.h_lo) & (h <= box.h_hi)
    else:  # the box wraps through red
        hue = (h >= box.h_lo) | (h <= box.h_hi)
    return hue & (s >= box.s_lo) & (s <= box.s_hi) & (v >= box.v_lo) & (v <= box.v_hi)


def tape_pixels(image: np.ndarray) -> dict[str, int]:
    """Each taped segment's pixel count in ``image``."""
    return {segment: int(colour_mask(image, rgb).sum()) for segment, rgb in TAPE_RGB.items()}


def image_axis(camera: CameraModel, mask: np.ndarray) -> ImageAxis | None:
    """The principal axis of the mask's pixels with the camera's lens distortion removed (where a straight
    segment images straight); None if fewer than MIN_PIXELS, not MIN_ELONGATION times longer than wide, or
    cut by the image's edge along more than MAX_EDGE_SHARE of its length."""
    rows, cols = np.nonzero(mask)
    if len(rows) < MIN_PIXELS:
        return None
    edge = int(mask[0].sum() + mask[-1].sum() + mask[1:-1, 0].sum() + mask[1:-1, -1].sum())
    pick = np.linspace(0, len(rows) - 1, min(len(rows), MAX_PIXELS)).astype(int)
    pixels = np.array([camera.undistort_pixel(np.array([cols[k], rows[k]], float)) for k in pick])
    spread, axes = np.linalg.eigh(np.cov(pixels.T))
    if spread[1] < MIN_ELONGATION**2 * max(spread[0], 1e-12):
        return None
    along = (pixels - pixels.mean(axis=0)) @ axes[:, 1]
    if edge > MAX_EDGE_SHARE * (along.max() - along.min()):
        return None
    return ImageAxis(pixels.mean(axis=0), axes[:, 1])


def angle_to_deg(axis: ImageAxis, towards_px: np.ndarray, target_px: np.ndarray) -> float:
    """The angle in the image between the axis, directed towards ``towards_px``, and the line from its centre
    to ``target_px`` (undistorted pixels) [deg]."""
    direction = (
        axis.direction if (np.asarray(towards_px) - axis.centre_px) @ axis.direction >= 0 else -axis.direction
    )
    to_target = np.asarray(target_px) - axis.centre_px
    cos = float(direction @ to_target) / max(float(np.linalg.norm(to_target)), 1e-12)
    return float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))))
