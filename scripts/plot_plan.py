#!/usr/bin/python3
"""Renders plan.png for `tracked_planner_cli plan`.

Input: `--data FILE`, the CLI's plot data: `vertices` ([x, y, cost-to-go or -1 if
unreachable]), `motions` ([x0, y0, z0, x1, y1, z1] per expanded tree edge), `trajectory`
(validated chassis positions every `trajectory_dt` s, with `trajectory_pitch` and
`trajectory_ground`), `path` (plan states), `states` (the path as result.json writes it,
`states_ground` when there is no trajectory), `goal`, `radius`, `status`, `validated`,
`title`, `resolution`; or `--result FILE`, a result.json (path and goal only).
Output: a top view with the cost-to-go as a faint background, expanded motions in light grey,
the path in green, start and goal marked; below it the profile along the path: chassis and
terrain height, and on a second axis the nose-up pitch and the flipper angles (measured,
commanded dashed) when the path has them. Older files without these keys plot the top view
and whatever profile their keys allow.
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
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--data", help="plot data written by tracked_planner_cli plan")
    source.add_argument("--result", help="a result.json")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    with open(args.data or args.result) as f:
        d = json.load(f)
    if args.result:
        d = from_result(d)

    fig, (ax, prof) = plt.subplots(2, 1, figsize=(10, 9), dpi=110,
                                   gridspec_kw={"height_ratios": [2.2, 1]})
    top_view(fig, ax, d)
    profile(prof, d)
    fig.tight_layout()
    fig.savefig(args.out)


def from_result(r):
    """Plot data from a result.json: the path's states, no tree, no cost-to-go."""
    states = r.get("path", [])
    xyz = [[s["x"], s["y"], s["z"]] for s in states]
    return {"vertices": [], "motions": [], "trajectory": xyz, "path": xyz, "states": states,
            "trajectory_label": "path (planned states)",
            "goal": r.get("goal") or [0, 0, 0],
            "radius": r.get("settings", {}).get("goal_radius", 0.0),
            "status": r.get("status", "?"), "validated": r.get("validated", False),
            "title": "result.json"}


def pitch_of(s):
    """Nose-up pitch (rad) of a result.json path entry: its forward axis' elevation."""
    qx, qy, qz, qw = s["qx"], s["qy"], s["qz"], s["qw"]
    fx = 1 - 2 * (qy * qy + qz * qz)
    fy = 2 * (qx * qy + qw * qz)
    fz = 2 * (qx * qz - qw * qy)
    return np.arctan2(fz, np.hypot(fx, fy))


def horizontal_distance(xyz):
    if len(xyz) == 0:
        return np.zeros(0)
    step = np.hypot(np.diff(xyz[:, 0]), np.diff(xyz[:, 1]))
    return np.concatenate([[0.0], np.cumsum(step)])


def as_float(values):
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def profile(ax, d):
    """Height along the path's horizontal distance; pitch and flipper angles on a twin axis."""
    states = d.get("states", [])
    dense = np.array(d.get("trajectory", []), dtype=float).reshape(-1, 3)
    sxyz = np.array([[s["x"], s["y"], s["z"]] for s in states], dtype=float).reshape(-1, 3)
    dt = d.get("trajectory_dt", 0.0)
    if len(dense) >= 2 and dt > 0:
        s_dense = horizontal_distance(dense)
        idx = [min(len(dense) - 1, int(round(s["t"] / dt))) for s in states]
        s_states = s_dense[idx] if idx else np.zeros(0)
        ax.plot(s_dense, dense[:, 2], color="#1a9641", linewidth=1.8, label="chassis z")
        ground = as_float(d.get("trajectory_ground", []))
        s_ground = s_dense
        pitch_s, pitch = s_dense, as_float(d.get("trajectory_pitch", []))
    else:
        s_states = horizontal_distance(sxyz)
        if len(sxyz):
            ax.plot(s_states, sxyz[:, 2], "-", color="#1a9641", linewidth=1.8, label="chassis z")
        ground = as_float(d.get("states_ground", []))
        s_ground = s_states
        pitch_s = s_states
        pitch = np.array([pitch_of(s) for s in states], dtype=float)
    if len(ground) == len(s_ground) and len(ground):
        ax.fill_between(s_ground, np.nanmin(np.append(ground, 0.0)) - 0.05, ground,
                        step="mid", color="#bbbbbb", label="terrain")
    if len(sxyz):
        ax.plot(s_states, sxyz[:, 2], "o", color="#1a9641", markersize=3)
    ax.set_xlabel("distance along the path (m, horizontal)")
    ax.set_ylabel("height (m)")
    angles = ax.twinx()
    if len(pitch) == len(pitch_s) and len(pitch):
        angles.plot(pitch_s, np.degrees(pitch), color="#2b83ba", linewidth=1.2,
                    label="pitch (nose up)")
    measured = [s.get("flippers") for s in states]
    if states and all(m is not None for m in measured):
        m = np.degrees(np.array(measured, dtype=float))
        for i, (name, colour) in enumerate(zip(["fl", "fr", "rl", "rr"],
                                               ["#d7191c", "#f46d43", "#7b3294", "#c2a5cf"])):
            angles.plot(s_states, m[:, i], "-", color=colour, linewidth=1.0,
                        label="flipper %s" % name)
    for key, colour in (("front", "#d7191c"), ("rear", "#7b3294")):
        commanded = [s.get(key) for s in states]
        if states and all(c is not None for c in commanded):
            angles.plot(s_states, np.degrees(commanded), "--", color=colour, linewidth=1.0,
                        drawstyle="steps-post", label="%s commanded" % key)
    angles.set_ylabel("angle (deg)")
    lines = ax.get_legend_handles_labels()
    more = angles.get_legend_handles_labels()
    ax.legend(lines[0] + more[0], lines[1] + more[1], loc="upper left", fontsize=7, ncol=3)
    ax.set_title("profile along the path", fontsize=9)


def top_view(fig, ax, d):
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
        ax.plot(t[:, 0], t[:, 1], color="#1a9641", linewidth=2.2, label=d.get("trajectory_label", "path (re-simulated)"))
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


if __name__ == "__main__":
    main()
