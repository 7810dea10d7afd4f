#!/usr/bin/python3
"""Turns `tracked_planner_cli bench` results into a Markdown section and plots.

Usage: bench_report.py RESULTS_JSON --markdown bench/RESULTS.md --section NAME [--plots DIR]

The section between `<!-- NAME:begin -->` and `<!-- NAME:end -->` in the Markdown file is
replaced (appended if absent), so each benchmark owns its part of RESULTS.md. Medians and
percentiles of time count failed runs as infinitely slow, so a cell that fails half its
runs has no finite median.
"""
import argparse
import json
import math
import os
import re
from collections import OrderedDict

import numpy as np


def pct(values, q):
    if not values:
        return math.nan
    return float(np.percentile(np.array(values, dtype=float), q, method="lower"))


def fmt(v, digits=2):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float) and math.isinf(v):
        return "fail"
    return ("%%.%df" % digits) % v


def summarise(runs):
    cells = OrderedDict()
    for r in runs:
        cells.setdefault((r["scenario"], r["cell"]), []).append(r)
    rows = []
    for (scenario, cell), rs in cells.items():
        ok = [r for r in rs if r["status"] == "exact_solution"]
        times = [r["time_s"] if r["status"] == "exact_solution" else math.inf for r in rs]
        chain = [r["chain_valid"] for r in ok if "chain_valid" in r]
        rows.append({
            "scenario": scenario, "cell": cell, "k": rs[0]["k"], "model": rs[0]["model"],
            "workers": rs[0]["workers"], "planner": rs[0]["planner"], "runs": len(rs),
            "success": len(ok) / len(rs),
            "median_time": pct(times, 50), "p90_time": pct(times, 90),
            "propagations": pct([r["propagations"] for r in ok], 50),
            "tree_states": pct([r["tree_states"] for r in ok], 50),
            "path_s": pct([r["path_duration_s"] for r in ok], 50),
            "length_m": pct([r["path_length_m"] for r in ok], 50),
            "validated": sum(1 for r in ok if r.get("validated")) / len(ok) if ok else math.nan,
            "chain_valid": sum(chain) / len(chain) if chain else math.nan,
            "rss": max(r.get("peak_rss_mb", 0.0) for r in rs),
            "sim_s": pct([r.get("simulated_time_s", math.nan) for r in ok], 50),
        })
    return rows


def markdown(report, rows):
    out = ["Command: `%s`" % report["command"], "",
           "Machine: %s. Date: %s. Time limit %g s per plan; every run in its own process "
           "(peak RSS is that process's)." % (report["host"], report["date"], report["time_limit_s"]),
           "",
           "| scenario | configuration | success | median t (s) | p90 t (s) | propagations | "
           "tree states | path (s) | length (m) | validated | chain-valid | peak RSS (MB) |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append("| %s | %s | %d/%d | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scenario"], r["cell"], round(r["success"] * r["runs"]), r["runs"],
            fmt(r["median_time"]), fmt(r["p90_time"]), fmt(r["propagations"], 0),
            fmt(r["tree_states"], 0), fmt(r["path_s"], 1), fmt(r["length_m"], 1),
            fmt(r["validated"] * 100, 0) + "%" if not math.isnan(r["validated"]) else "-",
            fmt(r["chain_valid"] * 100, 0) + "%" if not math.isnan(r["chain_valid"]) else "-",
            fmt(r["rss"], 0)))
    # Speed-up of each heuristic configuration over no heuristic, same scenario, same run.
    out += ["", "Median time to first exact solution, no heuristic / heuristic (same planner, "
            "model and scenario; 'fail' medians count as the time limit, so the ratio is a lower "
            "bound):", "",
            "| scenario | configuration | speed-up vs no heuristic |", "|---|---|---|"]
    for r in rows:
        if r["k"] == 0:
            continue
        base = [b for b in rows if b["scenario"] == r["scenario"] and b["k"] == 0
                and b["planner"] == r["planner"] and b["model"] == r["model"]]
        if not base:
            continue
        b = base[0]["median_time"]
        h = r["median_time"]
        limit = report["time_limit_s"]
        if math.isinf(h):
            ratio = "-"
        elif math.isinf(b):
            ratio = ">= %.0fx" % (limit / h)
        else:
            ratio = "%.1fx" % (b / h)
        out.append("| %s | %s | %s |" % (r["scenario"], r["cell"], ratio))
    return "\n".join(out)


def replace_section(path, name, body):
    text = open(path).read() if os.path.exists(path) else "# Benchmark results\n"
    begin, end = "<!-- %s:begin -->" % name, "<!-- %s:end -->" % name
    block = "%s\n%s\n%s" % (begin, body, end)
    if begin in text:
        text = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda m: block, text, flags=re.S)
    else:
        text = text.rstrip() + "\n\n" + block + "\n"
    with open(path, "w") as f:
        f.write(text)


def plots(rows, report, folder):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    scenarios = list(OrderedDict.fromkeys(r["scenario"] for r in rows))
    fig, ax = plt.subplots(figsize=(8, 5), dpi=110)
    limit = report["time_limit_s"]
    for s in scenarios:
        pts = sorted((r["k"], r["median_time"]) for r in rows if r["scenario"] == s and r["k"] > 0)
        if pts:
            ax.plot([p[0] for p in pts], [min(p[1], limit) for p in pts], "o-", label=s)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.axhline(limit, color="grey", linestyle=":", label="time limit")
    ax.set_xlabel("k (controls ranked per expansion)")
    ax.set_ylabel("median time to first exact solution (s)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "time_vs_k.png"))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("results")
    parser.add_argument("--markdown", required=True)
    parser.add_argument("--section", required=True)
    parser.add_argument("--title", default="")
    parser.add_argument("--plots")
    args = parser.parse_args()
    report = json.load(open(args.results))
    rows = summarise(report["runs"])
    body = (("## %s\n\n" % args.title) if args.title else "") + markdown(report, rows)
    replace_section(args.markdown, args.section, body)
    if args.plots:
        plots(rows, report, args.plots)
    print(body)


if __name__ == "__main__":
    main()
