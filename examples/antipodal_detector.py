"""The antipodal grasp heuristic in Python, as an external detector for `nasgrasp`.

    detectors:
      - {name: antipodal_py, command: "/usr/bin/python3 antipodal_detector.py", timeout_s: 30}

A long-lived process speaking nasgrasp's line-delimited JSON protocol (docs/detectors.md): one
request per line on stdin, one reply per line on stdout. Each request names the frame's files
(rgb.png, depth.tiff in float32 metres, camera.json) and a crop; the reply lists ranked grasps in
image pixels. Anything else it wants to say goes to stderr (nasgrasp keeps it in a log).

The heuristic is the one of model/antipodal_detector.cc, re-written with numpy and OpenCV, so the
two can be compared on the same frames: objects are pixels clearly above the table (the 90th
percentile of the valid depths), candidate centres on a 3 px grid, 12 closing directions; a
candidate is kept when the object's width along the line fits the gripper's stroke (85 mm seen at
the median depth), both jaws land on free space, and the outline normals at both contacts lie
within 20 degrees of the closing line. Needs only Debian's python3-numpy and python3-opencv.
"""
import json
import math
import sys

import cv2
import numpy as np

OBJECT_HEIGHT_M = 0.005
TABLE_PERCENTILE = 0.9
STRIDE_PX = 3
ANGLES = 12
JAW_MARGIN_PX = 4.0
JAW_PX = 20.0
FRICTION_CONE_RAD = 0.35
TOP_K = 5
MIN_DISTANCE_PX = 10
STROKE_M = 0.085


def lround(x):
    """C's lround: halves away from zero."""
    return (np.sign(x) * np.floor(np.abs(x) + 0.5)).astype(np.int64)


def gaussian_blur(image, sigma):
    """Separable Gaussian with edge clamping, float32 accumulation (model/grasp_postprocess.cc)."""
    radius = max(1, int(math.ceil(3.0 * sigma)))
    k = np.array([math.exp(-0.5 * i * i / (sigma * sigma)) for i in range(-radius, radius + 1)], np.float32)
    k = (k / float(np.sum(k.astype(np.float64)))).astype(np.float32)
    h, w = image.shape
    cols = np.clip(np.arange(w)[:, None] + np.arange(-radius, radius + 1)[None, :], 0, w - 1)
    tmp = np.zeros_like(image, np.float32)
    for i in range(2 * radius + 1):
        tmp += k[i] * image[:, cols[:, i]]
    rows = np.clip(np.arange(h)[:, None] + np.arange(-radius, radius + 1)[None, :], 0, h - 1)
    out = np.zeros_like(image, np.float32)
    for i in range(2 * radius + 1):
        out += k[i] * tmp[rows[:, i], :]
    return out


def object_mask(depth):
    filtered = cv2.medianBlur(depth, 5)
    valid = filtered[(filtered > 0) & np.isfinite(filtered)]
    if valid.size == 0:
        return None
    nth = min(valid.size - 1, int(TABLE_PERCENTILE * valid.size))
    table = np.partition(valid, nth)[nth]
    below = filtered.astype(np.float64) < float(table) - OBJECT_HEIGHT_M  # compared in double, as C++
    mask = ((filtered > 0) & below).astype(np.float32)
    return cv2.morphologyEx(mask, cv2.MORPH_OPEN, cv2.getStructuringElement(cv2.MORPH_RECT, (3, 3)))


def inside(mask, u, v):
    h, w = mask.shape
    ui, vi = lround(u), lround(v)
    ok = (ui >= 0) & (vi >= 0) & (ui < w) & (vi < h)
    out = np.zeros(u.shape, bool)
    out[ok] = mask[vi[ok], ui[ok]] > 0.5
    return out


def candidates(mask, smooth, max_opening_px):
    h, w = mask.shape
    vs, us = np.mgrid[0:h:STRIDE_PX, 0:w:STRIDE_PX]
    on = mask[vs, us] > 0.5
    u0, v0 = us[on].astype(np.float64), vs[on].astype(np.float64)
    found = []
    for a in range(ANGLES):
        angle = -math.pi / 2 + math.pi * (a + 1) / ANGLES
        du, dv = math.cos(angle), -math.sin(angle)
        alive = np.ones(u0.shape, bool)
        extent = np.zeros((2, u0.size))
        for side, sign in enumerate((1.0, -1.0)):
            t = np.zeros(u0.size)
            walking = alive.copy()
            while walking.any():
                step = inside(mask, u0 + sign * t * du, v0 + sign * t * dv) & walking
                t[step] += 1.0
                alive &= ~(step & (2 * t > max_opening_px))
                walking = step & alive
            extent[side] = t
            s = t.copy()
            while True:  # the jaw's strip beyond the contact must be free
                checking = alive & (s < t + JAW_MARGIN_PX)
                if not checking.any():
                    break
                hit = inside(mask, u0 + sign * s * du, v0 + sign * s * dv) & checking
                alive &= ~hit
                s += 1.0
        width = extent[0] + extent[1]
        alive &= width + 2 * JAW_MARGIN_PX <= max_opening_px
        alignment = np.ones(u0.size)
        for side, sign in enumerate((1.0, -1.0)):
            cu = np.clip(lround(u0 + sign * (extent[side] - 1) * du), 0, w - 1)
            cv = np.clip(lround(v0 + sign * (extent[side] - 1) * dv), 0, h - 1)
            # float32 differences, then double (as the C++)
            gx = (smooth[cv, np.clip(cu + 1, 0, w - 1)] - smooth[cv, np.clip(cu - 1, 0, w - 1)]).astype(np.float64)
            gy = (smooth[np.clip(cv + 1, 0, h - 1), cu] - smooth[np.clip(cv - 1, 0, h - 1), cu]).astype(np.float64)
            n = np.hypot(gx, gy)
            safe = np.where(n > 1e-6, n, 1.0)
            nx, ny = np.where(n > 1e-6, -gx / safe, 0.0), np.where(n > 1e-6, -gy / safe, 0.0)
            alignment = np.minimum(alignment, sign * (nx * du + ny * dv))
        alive &= alignment >= math.cos(FRICTION_CONE_RAD)
        centring = 1.0 - np.abs(extent[0] - extent[1]) / np.maximum(1.0, width)
        quality = centring * alignment * (1.0 - 0.5 * width / max_opening_px)
        for i in np.flatnonzero(alive):
            half = 0.5 * (extent[0][i] - extent[1][i])
            found.append({"u": u0[i] + half * du, "v": v0[i] + half * dv, "angle_rad": angle,
                          "opening_px": width[i] + 2 * JAW_MARGIN_PX, "jaw_px": JAW_PX, "quality": quality[i]})
    return found


def keep_best_separated(grasps, top_k, min_distance):
    grasps.sort(key=lambda g: (-g["quality"], g["v"], g["u"]))
    kept = []
    for g in grasps:
        if len(kept) >= top_k:
            break
        if all(math.hypot(k["u"] - g["u"], k["v"] - g["v"]) >= min_distance for k in kept):
            kept.append(g)
    return kept


def detect(depth, fx, top_k):
    valid = depth[(depth > 0) & np.isfinite(depth)]
    max_opening_px = 120.0
    if valid.size:
        median = np.partition(valid, valid.size // 2)[valid.size // 2]
        max_opening_px = STROKE_M * fx / median
    mask = object_mask(depth)
    if mask is None:
        return []
    smooth = gaussian_blur(mask, 1.5)
    return keep_best_separated(candidates(mask, smooth, max_opening_px), top_k, MIN_DISTANCE_PX)


def main():
    for line in sys.stdin:
        if not line.strip():
            continue
        request = json.loads(line)
        try:
            depth = cv2.imread(request["depth"], cv2.IMREAD_UNCHANGED)
            if depth is None or depth.dtype != np.float32:
                raise ValueError("cannot read a float32 depth image from " + request["depth"])
            with open(request["camera"]) as f:
                fx = json.load(f)["fx"]
            reply = {"id": request["id"], "grasps": detect(depth, fx, TOP_K)}
        except Exception as e:  # a failure of one frame is reported, the process goes on
            reply = {"id": request["id"], "error": str(e)}
        sys.stdout.write(json.dumps(reply) + "\n")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
