"""Depth-image statistics for comparing real samples with rendered frames (docs/sensor.md).

    /usr/bin/python3 scripts/sensor_stats.py --cornell DIR --rendered DIR... [--fx 525]

For each set of depth images (float32 TIFF, metres):
- table noise against depth: a plane fitted to the table (RANSAC, 1 cm band, then least squares);
  the standard deviation of the inliers' distance to it, per 0.2 m bin of range;
- holes: the fraction of pixels without a return, overall and within 3 px of a depth edge
  (a 4-neighbour more than 1 cm nearer or farther), both among the pixels where the hole-free
  reference (Jacquard's perfect depth, a noise-free render) has a return;
- depth-gradient histogram: |z(u+1, v) - z(u, v)| on the table's inliers, in mm bins.
Real Cornell files hold the Euclidean range; rendered depth.tiff files hold Z along the optical
axis and are converted to the range with their camera.json (fx, fy, cx, cy). Jacquard folders
give their stereo depth's holes near the edges of their perfect depth.
Needs only Debian's python3-numpy and python3-opencv.
"""
import argparse
import glob
import json
import os

import cv2
import numpy as np

BINS_M = [(0.8, 1.0), (1.0, 1.2), (1.2, 1.4), (1.4, 1.6)]
GRADIENT_MM = [0, 0.5, 1, 2, 5, 10, np.inf]


def rays(h, w, fx, fy, cx, cy):
    vs, us = np.mgrid[0:h, 0:w]
    r = np.stack([(us - cx) / fx, (vs - cy) / fy, np.ones((h, w))], -1)
    return r / np.linalg.norm(r, axis=-1, keepdims=True)


def table_fit(points, rng):
    valid = points[np.isfinite(points).all(1) & (np.linalg.norm(points, axis=1) > 0.05)]
    best = None
    for _ in range(300):
        a, b, c = valid[rng.choice(valid.shape[0], 3, replace=False)]
        n = np.cross(b - a, c - a)
        if np.linalg.norm(n) < 1e-9:
            continue
        n /= np.linalg.norm(n)
        inliers = np.abs((points - a) @ n) < 0.01
        if best is None or inliers.sum() > best.sum():
            best = inliers
    q = points[best]
    centre = q.mean(0)
    n = np.linalg.svd(q - centre, full_matrices=False)[2][2]
    return best, (points - centre) @ n


def edge_band(depth, px=3):
    d = depth.astype(np.float64)
    edge = np.zeros(d.shape, bool)
    for axis in (0, 1):
        jump = np.abs(np.diff(d, axis=axis)) > 0.01
        if axis == 0:
            edge[1:] |= jump; edge[:-1] |= jump
        else:
            edge[:, 1:] |= jump; edge[:, :-1] |= jump
    return cv2.dilate(edge.astype(np.uint8), np.ones((2 * px + 1, 2 * px + 1), np.uint8)) > 0


def plane_stats(ranges, ray_images):
    rng = np.random.default_rng(0)
    noise = {b: [] for b in BINS_M}
    grad = np.zeros(len(GRADIENT_MM) - 1)
    for r, ray in zip(ranges, ray_images):
        pts = (ray * r[..., None]).reshape(-1, 3)
        inliers, dist = table_fit(pts, rng)
        inliers = inliers.reshape(r.shape) & (r > 0)
        dist = dist.reshape(r.shape)
        for lo, hi in BINS_M:
            sel = inliers & (r >= lo) & (r < hi)
            if sel.sum() > 500:
                noise[(lo, hi)].append(np.std(dist[sel]))
        z = ray[..., 2] * r
        g = np.abs(np.diff(z, axis=1)) * 1000
        both = inliers[:, 1:] & inliers[:, :-1]
        grad += np.histogram(g[both], bins=GRADIENT_MM)[0]
    return {f"{lo:.1f}-{hi:.1f} m": (float(np.mean(v)) * 1000 if v else None) for (lo, hi), v in noise.items()}, \
        (grad / max(1, grad.sum())).round(3).tolist()


def hole_stats(depths, references):
    holes = edge_holes = edge_px = total = 0
    for d, ref in zip(depths, references):
        seen = ref > 0  # only where the hole-free reference has a return (not the background)
        hole = ~(d > 0) & seen
        band = edge_band(ref) & seen
        holes += hole.sum(); total += seen.sum()
        edge_holes += (hole & band).sum(); edge_px += band.sum()
    return round(holes / total, 4), round(edge_holes / max(1, edge_px), 4)


def load_rendered(folder):
    d = cv2.imread(os.path.join(folder, "depth.tiff"), cv2.IMREAD_UNCHANGED).astype(np.float64)
    cam = json.load(open(os.path.join(folder, "camera.json")))
    ray = rays(d.shape[0], d.shape[1], cam["fx"], cam["fy"], cam["cx"], cam["cy"])
    return d / ray[..., 2], ray  # Z -> range


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cornell", help="folder of real Cornell pcdXXXXd.tiff files")
    p.add_argument("--jacquard", help="folder of real Jacquard object folders")
    p.add_argument("--rendered", nargs="*", default=[], help="`nasgrasp render` output folders")
    p.add_argument("--reference", nargs="*", default=[], help="noise-free renders of the same scenes, for the edges")
    p.add_argument("--fx", type=float, default=525.0, help="focal length assumed for the Cornell files [px]")
    a = p.parse_args()
    out = {}
    if a.cornell:
        ranges = [cv2.imread(f, cv2.IMREAD_UNCHANGED).astype(np.float64)
                  for f in sorted(glob.glob(os.path.join(a.cornell, "*d.tiff")))]
        ray = rays(480, 640, a.fx, a.fx, 319.5, 239.5)
        noise, grad = plane_stats(ranges, [ray] * len(ranges))
        out["cornell"] = {"images": len(ranges), "table_noise_mm": noise, "gradient_histogram": grad,
                          "holes": hole_stats(ranges, ranges)}
    if a.jacquard:
        stereo = sorted(glob.glob(os.path.join(a.jacquard, "*", "*_stereo_depth.tiff")))
        perfect = [s.replace("stereo_depth", "perfect_depth") for s in stereo]
        ds = [cv2.imread(s, cv2.IMREAD_UNCHANGED) for s in stereo]
        refs = [cv2.imread(s, cv2.IMREAD_UNCHANGED) for s in perfect]
        out["jacquard_stereo"] = {"images": len(ds), "holes": hole_stats(ds, refs)}
    if a.rendered:
        loaded = [load_rendered(f) for f in a.rendered]
        noise, grad = plane_stats([l[0] for l in loaded], [l[1] for l in loaded])
        refs = [load_rendered(f)[0] for f in a.reference] if a.reference else [l[0] for l in loaded]
        out["rendered"] = {"images": len(loaded), "table_noise_mm": noise, "gradient_histogram": grad,
                           "holes": hole_stats([l[0] for l in loaded], refs)}
    out["gradient_bins_mm"] = [str(b) for b in GRADIENT_MM]
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
