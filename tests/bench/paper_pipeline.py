#!/usr/bin/env python3
"""The paper's detection pipeline in Python with OpenCV, as the paper's PyQt5 program ran it:
BGR -> HSV (cvtColor), per-class inRange, opening and closing, findContours (RETR_EXTERNAL), then per
contour moments, contourArea, minAreaRect and boundingRect with the area / aspect / ROI filters.

Used by `deltapick-bench vision`: it times detection (not image loading) on the same rendered PNG frames
the C++ pipelines see, single-threaded, and prints one JSON line with ms/frame and the detections.

usage: paper_pipeline.py --params detector.json [--repeats N] [--threads 1] DIR [DIR ...]
"""
import argparse
import glob
import json
import math
import os
import statistics
import sys
import time

import cv2
import numpy as np


def kernel(size, shape):
    if size <= 1:
        return None
    return cv2.getStructuringElement(cv2.MORPH_RECT if shape == "rect" else cv2.MORPH_ELLIPSE, (size, size))


def long_axis_angle(width, height, angle_deg):
    deg = angle_deg if width >= height else angle_deg + 90.0
    while deg > 90.0:
        deg -= 180.0
    while deg <= -90.0:
        deg += 180.0
    return math.radians(deg)


def detect(bgr, p, open_k, close_k):
    rows, cols = bgr.shape[:2]
    rx, ry, rw, rh = p["roi"]["x"], p["roi"]["y"], p["roi"]["width"], p["roi"]["height"]
    if rw <= 0 or rh <= 0:
        rx, ry, rw, rh = 0, 0, cols, rows
    x0, y0 = max(rx, 0), max(ry, 0)  # the ROI clipped to the frame, as the C++ detectors do
    rx, ry, rw, rh = x0, y0, min(rx + rw, cols) - x0, min(ry + rh, rows) - y0
    hsv = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV)
    found = []
    for index, c in enumerate(p["classes"]):
        hmin, hmax = c["hue"]
        smin, smax = c["saturation"]
        vmin, vmax = c["value"]
        if hmin > hmax:  # the hue range wraps through red
            mask = cv2.bitwise_or(cv2.inRange(hsv, (hmin, smin, vmin), (179, smax, vmax)),
                                  cv2.inRange(hsv, (0, smin, vmin), (hmax, smax, vmax)))
        else:
            mask = cv2.inRange(hsv, (hmin, smin, vmin), (hmax, smax, vmax))
        if open_k is not None:
            mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, open_k)
        if close_k is not None:
            mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, close_k)
        contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        for contour in contours:
            x, y, w, h = cv2.boundingRect(contour)
            if x < rx or y < ry or x + w > rx + rw or y + h > ry + rh:
                continue
            area = cv2.contourArea(contour)
            if area < p["minArea"] or area > p["maxArea"]:
                continue
            m = cv2.moments(contour)
            if m["m00"] == 0:
                continue
            (_, _), (bw, bh), angle = cv2.minAreaRect(contour)
            longer, shorter = max(bw, bh), min(bw, bh)
            aspect = longer / shorter if shorter > 0 else math.inf
            if aspect < p["minAspect"] or aspect > p["maxAspect"]:
                continue
            found.append([index, m["m10"] / m["m00"], m["m01"] / m["m00"], area, long_axis_angle(bw, bh, angle)])
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--params", required=True)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("dirs", nargs="+")
    args = parser.parse_args()
    cv2.setNumThreads(args.threads)
    with open(args.params, encoding="utf-8") as f:
        p = json.load(f)
    open_k = kernel(p["openSize"], p["kernelShape"])
    close_k = kernel(p["closeSize"], p["kernelShape"])
    sets = {}
    for d in args.dirs:
        frames = [cv2.imread(path, cv2.IMREAD_COLOR) for path in sorted(glob.glob(os.path.join(d, "*.png")))]
        if not frames or any(f is None for f in frames):
            print(json.dumps({"error": "cannot read the frames in " + d}))
            return 1
        detections = [detect(f, p, open_k, close_k) for f in frames]  # also warms up
        runs = []
        for _ in range(max(1, args.repeats)):
            t0 = time.perf_counter()
            for f in frames:
                detect(f, p, open_k, close_k)
            runs.append(1e3 * (time.perf_counter() - t0) / len(frames))
        sets[os.path.basename(os.path.normpath(d))] = {
            "frames": len(frames),
            "ms_per_frame": statistics.median(runs),
            "runs_ms": runs,
            "detections": detections,
        }
    print(json.dumps({"opencv": cv2.__version__, "numpy": np.__version__, "python": sys.version.split()[0],
                      "threads": cv2.getNumThreads(), "sets": sets}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
