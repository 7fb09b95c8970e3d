"""Pixel comparison of two RGB(A) PNGs: the largest difference of any
channel at any pixel, in 1/255, and the pixel count over a tolerance.

python compare.py A.png B.png [--tolerance 2] [--diff D.png]
Exit status 1 when some pixel differs by more than the tolerance.
"""
import argparse
import sys

import numpy as np
from PIL import Image


def load(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(np.int16)


def compare(a_path, b_path, tolerance):
    a, b = load(a_path), load(b_path)
    if a.shape != b.shape:
        return dict(ok=False, reason="sizes differ: %s vs %s" % (a.shape, b.shape))
    d = np.abs(a - b).max(axis=2)
    worst = int(d.max())
    over = int((d > tolerance).sum())
    lit = int((a.max(axis=2) > 0).sum())
    return dict(ok=worst <= tolerance, worst=worst, over=over, lit=lit, diff=d)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--tolerance", type=int, default=2)
    ap.add_argument("--diff")
    args = ap.parse_args()
    r = compare(args.a, args.b, args.tolerance)
    if "reason" in r:
        print("compare: %s" % r["reason"])
        return 1
    if args.diff:
        Image.fromarray(np.clip(r["diff"] * 16, 0, 255).astype(np.uint8)).save(args.diff)
    print("compare: %s vs %s: worst %d/255, %d pixels over %d/255, %d lit pixels"
          % (args.a, args.b, r["worst"], r["over"], args.tolerance, r["lit"]))
    return 0 if r["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
