#!/usr/bin/python3
"""Renders the terrain heuristic written by `tracked_planner_cli heuristic --png`.

Input: a raw float32 file of N rows (x, y, z, label, class); label is the cost-to-go
(inf: unreachable), class 3 is obstacle. Output: a PNG with a top view coloured by cost-to-go
(unreachable light grey, obstacles dark grey) and, for multi-level maps, a side view (x-z).
Both views are rasterised at the map resolution, so large maps render in about a second.
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

UNREACHABLE = np.array([0.80, 0.80, 0.80, 1.0])
OBSTACLE = np.array([0.35, 0.35, 0.35, 1.0])
EMPTY = np.array([1.0, 1.0, 1.0, 1.0])


def point(text):
    values = [float(v) for v in text.split(",")]
    if len(values) != 3:
        raise argparse.ArgumentTypeError("expected x,y,z")
    return values


def colours(label, cls, vmax, cmap):
    out = np.tile(UNREACHABLE, (len(label), 1))
    finite = np.isfinite(label)
    out[finite] = cmap(np.clip(label[finite] / vmax, 0.0, 1.0))
    out[cls == 3] = OBSTACLE
    return out


def raster(u, v, rgba, priority, res):
    """Image with one pixel per (u, v) cell; the point with the highest priority wins."""
    iu = np.floor((u - u.min()) / res + 0.5).astype(np.int64)
    iv = np.floor((v - v.min()) / res + 0.5).astype(np.int64)
    img = np.tile(EMPTY, (iv.max() + 1, iu.max() + 1, 1))
    order = np.argsort(priority, kind="stable")  # later writes win
    img[iv[order], iu[order]] = rgba[order]
    extent = (u.min() - res / 2, u.max() + res / 2, v.min() - res / 2, v.max() + res / 2)
    return img, extent


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--resolution", type=float, required=True)
    ap.add_argument("--goal", type=point, required=True)
    ap.add_argument("--start", type=point)
    ap.add_argument("--title", default="cost-to-go")
    ap.add_argument("--multilevel", action="store_true")
    args = ap.parse_args()

    data = np.fromfile(args.data, dtype=np.float32).reshape(-1, 5).astype(np.float64)
    if len(data) == 0:
        sys.exit("plot_heuristic: no vertices")
    x, y, z, label, cls = data.T
    finite = np.isfinite(label)
    vmax = float(label[finite].max()) if finite.any() else 1.0
    vmax = vmax if vmax > 0 else 1.0
    cmap = plt.get_cmap("viridis")
    rgba = colours(label, cls, vmax, cmap)
    res = args.resolution

    views = 2 if args.multilevel else 1
    fig, axes = plt.subplots(views, 1, figsize=(9, 7.5 if views == 1 else 11),
                             gridspec_kw={"height_ratios": [3, 1.4]} if views == 2 else None,
                             squeeze=False)
    # Top view: the highest surface of each column is what one sees from above.
    ax = axes[0][0]
    img, extent = raster(x, y, rgba, z, res)
    ax.imshow(img, origin="lower", extent=extent, interpolation="nearest")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(args.title + " (top view)")
    ax.plot(args.goal[0], args.goal[1], marker="*", color="red", markersize=14,
            markeredgecolor="black", linestyle="none", label="goal")
    if args.start:
        ax.plot(args.start[0], args.start[1], marker="o", color="orange", markersize=9,
                markeredgecolor="black", linestyle="none", label="start")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_aspect("equal")

    if views == 2:
        # Side view: for each (x, z) cell show the cheapest vertex behind it.
        side = axes[1][0]
        priority = np.where(np.isfinite(label), -label, -np.inf)
        img, extent = raster(x, z, rgba, priority, res)
        side.imshow(img, origin="lower", extent=extent, interpolation="nearest", aspect="auto")
        side.set_xlabel("x [m]")
        side.set_ylabel("z [m]")
        side.set_title("side view (x-z)")
        side.plot(args.goal[0], args.goal[2], marker="*", color="red", markersize=12,
                  markeredgecolor="black", linestyle="none")

    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0.0, vmax))
    fig.colorbar(sm, ax=[a[0] for a in axes], label="cost-to-go (grey: unreachable, dark: obstacle)",
                 shrink=0.8)
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
