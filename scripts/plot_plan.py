#!/usr/bin/python3
"""Renders plan.png for `tracked_planner_cli plan`.

Input: a JSON file with `vertices` ([x, y, cost-to-go or -1 if unreachable]), `motions`
([x0, y0, z0, x1, y1, z1] per expanded tree edge), `trajectory` (validated chassis positions),
`path` (plan states), `goal`, `radius`, `status`, `validated`, `title`, `resolution`.
Output: a top view with the cost-to-go as a faint background, expanded motions in light grey,
the path in green, start and goal marked.
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--data", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    with open(args.data) as f:
        d = json.load(f)

    fig, ax = plt.subplots(figsize=(10, 6), dpi=110)
    v = np.array(d["vertices"], dtype=float).reshape(-1, 3)
    if len(v):
        # One pixel per map column; the lowest cost-to-go of the column's surfaces wins, so an
        # upper floor does not hide the reachable ground under it. Unreachable: grey.
        res = d["resolution"]
        ix = np.floor(v[:, 0] / res).astype(np.int64)
        iy = np.floor(v[:, 1] / res).astype(np.int64)
        x0, y0 = ix.min(), iy.min()
        shape = (iy.max() - y0 + 1, ix.max() - x0 + 1)
        cost = np.full(shape, np.inf)
        known = np.zeros(shape, dtype=bool)
        label = np.where(v[:, 2] >= 0, v[:, 2], np.inf)
        np.minimum.at(cost, (iy - y0, ix - x0), label)
        known[iy - y0, ix - x0] = True
        extent = (x0 * res, (ix.max() + 1) * res, y0 * res, (iy.max() + 1) * res)
        grey = np.where(known & ~np.isfinite(cost), 1.0, np.nan)
        ax.imshow(grey, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=4,
                  interpolation="nearest")
        shown = np.where(np.isfinite(cost), cost, np.nan)
        im = ax.imshow(shown, origin="lower", extent=extent, cmap="viridis_r", alpha=0.45,
                       interpolation="nearest")
        fig.colorbar(im, ax=ax, label="cost-to-go", shrink=0.8)
    m = np.array(d["motions"], dtype=float).reshape(-1, 6)
    if len(m):
        ax.add_collection(LineCollection(m[:, [0, 1, 3, 4]].reshape(-1, 2, 2),
                                         colors="#999999", linewidths=0.5, alpha=0.7))
    t = np.array(d["trajectory"], dtype=float).reshape(-1, 3)
    p = np.array(d["path"], dtype=float).reshape(-1, 3)
    if len(t):
        ax.plot(t[:, 0], t[:, 1], color="#1a9641", linewidth=2.2, label="path (re-simulated)")
    if len(p):
        ax.plot(p[:, 0], p[:, 1], "o", color="#1a9641", markersize=3)
        ax.plot(p[0, 0], p[0, 1], "s", color="#2b83ba", markersize=9, label="start")
    g = d["goal"]
    ax.add_patch(plt.Circle((g[0], g[1]), d["radius"], fill=False, color="#d7191c", linewidth=2))
    ax.plot(g[0], g[1], "*", color="#d7191c", markersize=12, label="goal")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    status = d["status"] + (", validated" if d["validated"] else ", not validated")
    ax.set_title("%s: %s, %d tree motions" % (d.get("title", ""), status, len(m)))
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out)


if __name__ == "__main__":
    main()
