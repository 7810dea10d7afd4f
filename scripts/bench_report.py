#!/usr/bin/python3
"""Turns `tracked_planner_cli bench` results into a Markdown section and plots.

Usage: bench_report.py RESULTS_JSON [RESULTS_JSON ...] --markdown bench/RESULTS.md
                       --section NAME [--title TITLE] [--plots DIR]

The section between `<!-- NAME:begin -->` and `<!-- NAME:end -->` in the Markdown file is
replaced (appended if absent), so each benchmark owns its part of RESULTS.md. Each results file
gets its own tables under the command line that produced it; the targets table at the end is
computed from all of them and names the file each figure comes from.

Statistics: a failed run (no exact solution within the time limit) counts as infinitely slow,
so a cell that fails half its runs has no finite median. The median of an even count is the
mean of the middle two; p90 is the nearest-rank 90th percentile (ceil(0.9 n)-th smallest), so
with few seeds it is the slowest run, never an interpolation below it.
"""
import argparse
import json
import math
import os
import re
import textwrap
from collections import OrderedDict

BUILTIN = ["flat-far", "step", "stairs", "ramp-to-platform", "rubble", "two-level"]


def median(values):
    v = sorted(values)
    if not v:
        return math.nan
    n = len(v)
    if n % 2:
        return float(v[n // 2])
    a, b = v[n // 2 - 1], v[n // 2]
    return math.inf if math.isinf(a) or math.isinf(b) else (a + b) / 2.0


def p90(values):
    v = sorted(values)
    if not v:
        return math.nan
    return float(v[max(0, math.ceil(0.9 * len(v)) - 1)])


def fmt(v, digits=2):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float) and math.isinf(v):
        return "fail"
    return ("%%.%df" % digits) % v


def pct_text(frac):
    return "-" if frac is None or math.isnan(frac) else "%.0f%%" % (100.0 * frac)


def exact(r):
    return r.get("status") == "exact_solution"


def summarise(runs):
    """One row per (scenario, cell) in first-seen order."""
    cells = OrderedDict()
    for r in runs:
        cells.setdefault((r["scenario"], r["cell"]), []).append(r)
    rows = []
    for (scenario, cell), rs in cells.items():
        ok = [r for r in rs if exact(r)]
        times = [r["time_s"] if exact(r) else math.inf for r in rs]
        chain = [r["chain_valid"] for r in ok if "chain_valid" in r]
        chain_died = [r for r in ok if "chain_check_error" in r]
        # -1 (or null in older files) marks a chain replay that ended non-finite.
        chain_dist = [r["chain_goal_distance_m"] for r in ok
                      if r.get("chain_goal_distance_m") is not None
                      and r["chain_goal_distance_m"] >= 0]
        rtf = [r["simulated_time_s"] / r["time_s"] for r in rs
               if r.get("time_s", 0) > 0 and "simulated_time_s" in r]
        rate = [r["propagations"] / r["time_s"] for r in rs
                if r.get("time_s", 0) > 0 and "propagations" in r]
        floor_ratio = [r["propagations"] /
                       (r["path_duration_s"] / r["propagation_step_s"] * r.get("_floor_k", max(r["k"], 1)))
                       for r in ok if r.get("path_duration_s", 0) > 0 and r.get("propagation_step_s")]
        replay_s = [r.get("surface_replayed_s", r["path_duration_s"]) / r["surface_replay_s"]
                    for r in ok
                    if r.get("surface_replay_s", 0) > 0]
        # A chain replay stops at its first unhealthy step: only the simulated part counts.
        replay_c = [r.get("chain_replayed_s", r["path_duration_s"]) / r["chain_replay_s"] for r in ok
                    if r.get("chain_replay_s", 0) > 0]
        rows.append({
            "scenario": scenario, "cell": cell, "k": rs[0]["k"], "model": rs[0]["model"],
            "workers": rs[0]["workers"], "planner": rs[0]["planner"], "runs": len(rs),
            "solved": len(ok), "success": len(ok) / len(rs),
            "errors": [r.get("message", r.get("child", "")) for r in rs if r["status"] == "error"],
            "times": times,
            "median_time": median(times), "p90_time": p90(times),
            "propagations": median([r["propagations"] for r in ok]),
            "tree_states": median([r["tree_states"] for r in ok]),
            "path_s": median([r["path_duration_s"] for r in ok]),
            "length_m": median([r["path_length_m"] for r in ok]),
            "validated": sum(1 for r in ok if r.get("validated")) / len(ok) if ok else math.nan,
            "chain_checked": len(chain), "chain_ok": sum(1 for c in chain if c),
            "chain_died": len(chain_died),
            "chain_valid": sum(chain) / len(chain) if chain else math.nan,
            "chain_goal_distance": median(chain_dist), "chain_dists": chain_dist,
            "rss": max(r.get("peak_rss_mb", 0.0) for r in rs),
            "rtf": median(rtf), "prop_rate": median(rate),
            "floor_ratio": median(floor_ratio),
            "replay_rtf_surface": median(replay_s), "replay_rtf_chain": median(replay_c),
            "propagations_by_seed": {r["seed"]: r.get("propagations") for r in rs},
            "load": median([r["load1"] for r in rs if "load1" in r]),
        })
    return rows


def config_of(row):
    return (row["planner"], row["k"], row["model"], row["workers"])


def baseline(rows, r):
    """The no-heuristic row with the same scenario, planner and model."""
    for b in rows:
        if (b["scenario"] == r["scenario"] and b["k"] == 0 and b["planner"] == r["planner"]
                and b["model"] == r["model"]):
            return b
    return None


def speedup(b, h, limit):
    """(text, value): baseline median / heuristic median; a lower bound when the baseline fails."""
    if b is None or math.isnan(h["median_time"]) or math.isinf(h["median_time"]):
        return "-", math.nan
    if math.isinf(b["median_time"]):
        v = limit / h["median_time"]
        return ">= %.1fx" % v, v
    v = b["median_time"] / h["median_time"]
    return "%.1fx" % v, v


def header(report, name):
    load_end = report.get("load_end", -1)
    out = ["**%s** (`%s`)" % (name, os.path.basename(report.get("_file", ""))), "",
           "Command: `%s`" % report["command"], "",
           "Machine: %s. Date: %s. Commit: %s. Load average (1 min) %.1f at the start, %.1f at "
           "the end; %.0f s in all. Time limit %g s per plan; every run (and every map pipeline "
           "measurement) in its own forked process, peak RSS from wait4. Chain check: %s." % (
               report["host"], report["date"], report.get("git", "?"),
               report.get("load_start", -1), load_end, report.get("elapsed_s", 0),
               report["time_limit_s"], "on" if report.get("chain_check", True) else "off"), ""]
    share = [r["cpu_s"] / r["wall_s"] for r in report["runs"]
             if r.get("wall_s", 0) > 1.0 and "cpu_s" in r and r.get("workers", 1) == 1]
    if share:
        out += ["CPU share: a 1-worker plan child got a median %.0f %% of one core over its "
                "lifetime (CPU time / wall time; 100 %% on an otherwise idle machine), so wall-clock "
                "times here are about %.1fx what they would be on an idle machine." % (
                    100 * median(share), 1 / max(median(share), 1e-3)), ""]
    if report.get("skipped"):
        out += ["Skipped: " + "; ".join("%s (%s)" % (s["scenario"], s["reason"])
                                        for s in report["skipped"]), ""]
    if any(r.get("planner") == "sst" for r in report["runs"]):
        out += ["SST: OMPL's SST does not stop at its first exact solution; it keeps improving "
                "the path until its objective (path length, no threshold set by the planner) is "
                "satisfied, i.e. until the time limit. Its times below are therefore the time "
                "limit, not the time to first solution; its success rates are comparable.", ""]
    sc = [s for s in report.get("scenarios", []) if s["name"] not in BUILTIN]
    for s in sc:
        out += ["Scenario `%s`: map `%s` at %g m, start (x, y, ground z, yaw) = (%s), goal "
                "(x, y, ground z) = (%s), goal radius %g m." % (
                    s["name"], s["map"], s["resolution"], ", ".join("%g" % v for v in s["start"]),
                    ", ".join("%g" % v for v in s["goal"]), s["goal_radius"]), ""]
    return out


def matrix_table(rows):
    out = ["| scenario | configuration | success | median t (s) | p90 t (s) | propagations | "
           "tree states | path (s) | length (m) | validated | chain-valid | sim s / wall s | "
           "peak RSS (MB) |",
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        chain = "-"
        if r["chain_checked"] or r["chain_died"]:
            chain = "%d/%d" % (r["chain_ok"], r["chain_checked"] + r["chain_died"])
            if r["chain_died"]:
                chain += " (%d died)" % r["chain_died"]
        out.append("| %s | %s | %d/%d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scenario"], r["cell"], r["solved"], r["runs"], fmt(r["median_time"]),
            fmt(r["p90_time"]), fmt(r["propagations"], 0), fmt(r["tree_states"], 0),
            fmt(r["path_s"], 1), fmt(r["length_m"], 1), pct_text(r["validated"]), chain,
            fmt(r["rtf"], 1), fmt(r["rss"], 0)))
    errors = [(r["scenario"], r["cell"], e) for r in rows for e in r["errors"]]
    if errors:
        out += ["", "Runs that ended in an error:", ""]
        seen = set()
        for s, c, e in errors:
            if (s, c, e) not in seen:
                seen.add((s, c, e))
                out.append("- %s, %s: %s" % (s, c, e))
    return out


def speedup_table(rows, limit):
    lines = []
    for r in rows:
        if r["k"] == 0:
            continue
        b = baseline(rows, r)
        if b is None:
            continue
        text, _ = speedup(b, r, limit)
        lines.append("| %s | %s | %s | %s | %s |" % (r["scenario"], r["cell"], fmt(b["median_time"]),
                                                    fmt(r["median_time"]), text))
    if not lines:
        return []
    return ["", "Median time to first exact solution, no heuristic / heuristic (same planner, "
            "model and scenario; a failing baseline counts as the time limit, so its ratio is a "
            "lower bound):", "",
            "| scenario | configuration | no heuristic (s) | heuristic (s) | speed-up |",
            "|---|---|---:|---:|---:|"] + lines


def floor_table(rows):
    lines = ["| %s | %s | %s | %s | %s |" % (
        r["scenario"], r["cell"], fmt(r["propagations"], 0),
        fmt(r["propagations"] / r["floor_ratio"] if r["floor_ratio"] else math.nan, 0)
        if not math.isnan(r["floor_ratio"]) else "-", fmt(r["floor_ratio"], 1) + "x"
        if not math.isnan(r["floor_ratio"]) else "-")
        for r in rows if r["k"] > 0 and r["solved"]]
    if not lines:
        return []
    return ["", "Propagations against the perfect-heuristic floor: a heuristic that always ranked "
            "the right control first would propagate k candidates for each propagation step of "
            "the path (one when the candidates are ranked lazily, `candidate_evaluation: lazy`), "
            "floor = path duration / propagation step (0.1 s) x k (or 1). Ratio = median over "
            "solved runs of propagations / that run's floor.", "",
            "| scenario | configuration | propagations (median) | floor (implied) | ratio |",
            "|---|---|---:|---:|---:|"] + lines


def thread_table(rows):
    lines = []
    for r in rows:
        if r["workers"] < 2:
            continue
        one = [b for b in rows if b["scenario"] == r["scenario"] and b["workers"] == 1
               and b["k"] == r["k"] and b["planner"] == r["planner"] and b["model"] == r["model"]]
        if not one:
            continue
        b = one[0]
        same = sum(1 for s, p in r["propagations_by_seed"].items()
                   if b["propagations_by_seed"].get(s) == p)
        t = b["median_time"] / r["median_time"] if math.isfinite(b["median_time"]) and \
            math.isfinite(r["median_time"]) else math.nan
        rate = r["prop_rate"] / b["prop_rate"] if b["prop_rate"] else math.nan
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %d/%d |" % (
            r["scenario"], r["cell"], fmt(b["median_time"]), fmt(r["median_time"]),
            fmt(t, 2) + "x" if not math.isnan(t) else "-", fmt(b["prop_rate"], 0),
            fmt(r["prop_rate"], 0), same, r["runs"]))
    if not lines:
        return []
    return ["", "Thread scaling: the k candidates of each expansion propagated by 1 and by N "
            "workers (one ODE world each). Speed-up = median time 1 worker / N workers; "
            "throughput = propagations per wall second (median over runs, solved or not); "
            "'same tree' counts seeds whose propagation count is identical with 1 and N workers "
            "(the search is deterministic per seed when it is).", "",
            "| scenario | configuration | 1 worker t (s) | N workers t (s) | speed-up | "
            "1 worker prop/s | N workers prop/s | same tree |",
            "|---|---|---:|---:|---:|---:|---:|---:|"] + lines


def model_table(rows):
    lines = []
    for r in rows:
        if r["model"] != "surface":
            continue
        chain = [c for c in rows if c["scenario"] == r["scenario"] and c["model"] == "chain"
                 and (c["planner"], c["k"], c["workers"]) == (r["planner"], r["k"], r["workers"])]
        plan_ratio = "-"
        if chain and chain[0]["rtf"] and not math.isnan(chain[0]["rtf"]):
            plan_ratio = fmt(r["rtf"] / chain[0]["rtf"], 1) + "x"
        replay_ratio = "-"
        if not math.isnan(r["replay_rtf_chain"]) and r["replay_rtf_chain"] > 0:
            replay_ratio = fmt(r["replay_rtf_surface"] / r["replay_rtf_chain"], 1) + "x"
        if plan_ratio == "-" and replay_ratio == "-":
            continue
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scenario"], r["cell"], fmt(r["rtf"], 1),
            fmt(chain[0]["rtf"], 1) if chain else "-", plan_ratio,
            fmt(r["replay_rtf_surface"], 1), fmt(r["replay_rtf_chain"], 1), replay_ratio,
            fmt(r["chain_goal_distance"], 2)))
    if not lines:
        return []
    return ["", "Track models, simulated seconds per wall second. 'Planning': physics time "
            "simulated while planning / planning time (includes the planner's own work), for the "
            "same configuration with each model. 'Replay': the surface plan's controls re-run "
            "open loop from the start in a fresh world with each model (physics only, the same "
            "controls; the chain replay is the chain check, and its last column the median "
            "distance from the goal where the chain replay ends, against the goal radius).", "",
            "| scenario | configuration | planning, surface | planning, chain | ratio | "
            "replay, surface | replay, chain | ratio | chain replay ends from goal (m) |",
            "|---|---|---:|---:|---:|---:|---:|---:|---:|"] + lines


def map_table(report):
    maps = [m for m in report.get("maps", []) if m.get("status") == "ok"]
    if not maps:
        return []
    by = OrderedDict()
    for m in maps:
        by.setdefault(m["scenario"], []).append(m)
    stages = ["surface", "normals", "classify", "graph", "kdtree", "dijkstra", "total"]
    out = ["", "Map pipeline (terrain graph and cost-to-go to the scenario's goal; median of %d "
           "run(s) per map, each in its own process, wall-clock ms; the planner builds the graph "
           "once per map and the cost-to-go once per goal):" % max(len(v) for v in by.values()), "",
           "| scenario | vertices | edges | reachable | " + " | ".join(stages) +
           " | peak RSS (MB) |", "|---|---:|---:|---:|" + "---:|" * len(stages) + "---:|"]
    for s, ms in by.items():
        out.append("| %s | %d | %d | %d | %s | %.0f |" % (
            s, ms[0]["vertices"], ms[0]["edges"], ms[0]["reachable_vertices"],
            " | ".join(fmt(1000 * median([m["timings_s"][st] for m in ms]), 1) for st in stages),
            max(m["peak_rss_mb"] for m in ms)))
    return out


def targets(all_rows):
    """The issue's targets from the given rows: [(target, result text, met or None)]."""
    out = []
    # 1. The best heuristic configuration: the one run on most builtin scenarios, then the
    #    highest worst-case success over them, then the lowest geometric-mean median time.
    configs = OrderedDict()
    for src, r in all_rows:
        if r["k"] > 0 and r["workers"] == 1 and r["scenario"] in BUILTIN:
            configs.setdefault((src,) + config_of(r), []).append(r)
    best = None
    for key, rs in configs.items():
        worst = min(r["success"] for r in rs)
        gm = math.exp(sum(math.log(min(r["median_time"], 1e9)) for r in rs) / len(rs)) \
            if all(not math.isnan(r["median_time"]) for r in rs) else math.inf
        cand = (-len(rs), -worst, gm)
        if best is None or cand < best[0]:
            best = (cand, key, rs)
    if best is None:
        return [("heuristic best configuration", "no heuristic cells", None)]
    _, key, rs = best
    src, planner, k, model, _w = key
    name = "%s h k=%d %s (%s)" % (planner, k, model, src)
    rows_src = [r for s, r in all_rows if s == src]
    limit = rows_src[0]["_limit"]
    parts, met = [], True
    for sc in ["step", "stairs"]:
        h = [r for r in rs if r["scenario"] == sc]
        if not h:
            parts.append("%s: not run" % sc)
            met = None if met else met
            continue
        text, v = speedup(baseline(rows_src, h[0]), h[0], limit)
        parts.append("%s: %s (%s s vs %s s)" % (sc, text, fmt(h[0]["median_time"]),
                                                fmt(baseline(rows_src, h[0])["median_time"])
                                                if baseline(rows_src, h[0]) else "-"))
        if math.isnan(v) or v < 20:
            met = False
    out.append(("best heuristic configuration >= 20x faster (median) than no heuristic on step "
                "and stairs", "best: %s; " % name + "; ".join(parts), met))
    succ = ["%s %d/%d" % (r["scenario"], r["solved"], r["runs"]) for r in rs]
    missing = [s for s in BUILTIN if s not in [r["scenario"] for r in rs]]
    met_s = all(r["success"] >= 0.95 for r in rs) and not missing
    out.append(("success >= 95 %% at 60 s on every builtin scenario (time limit here %g s)" % limit,
                "%s: %s%s" % (name, ", ".join(succ),
                              ("; not run: " + ", ".join(missing)) if missing else ""),
                met_s if not missing or not all(r["success"] >= 0.95 for r in rs) else None))
    # 2. The floor.
    parts, met = [], True
    for sc in ["flat-far", "ramp-to-platform"]:
        h = [r for r in rs if r["scenario"] == sc]
        if not h or math.isnan(h[0]["floor_ratio"]):
            parts.append("%s: no solved run" % sc)
            met = False if h else None
            continue
        parts.append("%s: %.1fx" % (sc, h[0]["floor_ratio"]))
        if h[0]["floor_ratio"] > 3:
            met = False
    out.append(("best configuration's propagations <= 3x the perfect-heuristic floor on flat-far "
                "and ramp-to-platform", "%s: %s" % (name, "; ".join(parts)), met))
    # 3. Threads.
    parts, met = [], None
    for src2, r in all_rows:
        if r["workers"] < 2 or r["k"] < 4:
            continue
        one = [b for s, b in all_rows if s == src2 and b["scenario"] == r["scenario"]
               and b["workers"] == 1 and (b["planner"], b["k"], b["model"]) ==
               (r["planner"], r["k"], r["model"])]
        if not one or not all(math.isfinite(x["median_time"]) for x in (one[0], r)):
            continue
        v = one[0]["median_time"] / r["median_time"]
        parts.append("%s k=%d: %.2fx" % (r["scenario"], r["k"], v))
        met = (v >= 1.7) if met is None else (met and v >= 1.7)
    multi = [r for _, r in all_rows if r["workers"] >= 2 and r["k"] >= 4]
    crashed = sum(len(r["errors"]) for r in multi)
    if crashed:
        parts.append("%d of %d runs with 2+ workers ended in an error (see the run's list)" % (
            crashed, sum(r["runs"] for r in multi)))
    out.append(("2 workers >= 1.7x faster than 1 for k >= 4",
                "; ".join(parts) if parts else "not measured", met))
    # 4. Models.
    ratios, chain_ok, chain_n, died, dists = [], 0, 0, 0, []
    for src2, r in all_rows:
        if r["model"] == "surface":
            if not math.isnan(r["replay_rtf_chain"]) and r["replay_rtf_chain"] > 0:
                ratios.append(r["replay_rtf_surface"] / r["replay_rtf_chain"])
            chain_ok += r["chain_ok"]
            dists += r["chain_dists"]
            chain_n += r["chain_checked"]
            died += r["chain_died"]
    plan_ratios = []
    for src2, r in all_rows:
        if r["model"] != "surface":
            continue
        c = [x for s, x in all_rows if s == src2 and x["scenario"] == r["scenario"]
             and x["model"] == "chain" and (x["planner"], x["k"], x["workers"]) ==
             (r["planner"], r["k"], r["workers"])]
        if c and c[0]["rtf"] and not math.isnan(c[0]["rtf"]) and not math.isnan(r["rtf"]):
            plan_ratios.append(r["rtf"] / c[0]["rtf"])
    text = []
    if ratios:
        text.append("replay (physics only, same controls): median %.1fx (%.1f-%.1fx over %d cells)"
                    % (median(ratios), min(ratios), max(ratios), len(ratios)))
    if plan_ratios:
        text.append("while planning: median %.1fx (%.1f-%.1fx over %d cells)" % (
            median(plan_ratios), min(plan_ratios), max(plan_ratios), len(plan_ratios)))
    both = ratios or plan_ratios
    out.append(("surface >= 30x faster per simulated second than chain",
                "; ".join(text) if text else "not measured",
                (median(ratios or plan_ratios) >= 30) if both else None))
    out.append(("surface plans valid in the chain model >= 90 %",
                ("%d/%d = %.0f %%" % (chain_ok, chain_n, 100.0 * chain_ok / chain_n) if chain_n
                 else "no chain checks") + (" (%d checks crashed, not counted)" % died if died else "")
                + ("; the chain replay ended within 5 m of the goal in %d, more than 10 m away "
                   "(the chain model blew up) in %d" % (sum(1 for d in dists if d <= 5),
                                                         sum(1 for d in dists if d > 10))
                   if dists else ""),
                (chain_ok / chain_n >= 0.9) if chain_n else None))
    return out


def wrapped(lines, width=100):
    """Prose lines wrapped at `width`; tables, headings, images and markers stay as they are."""
    out = []
    for line in lines:
        if len(line) <= width or line.startswith(("|", "#", "![", "<!--")):
            out.append(line)
        else:
            indent = "  " if line.startswith("- ") else ""
            out += textwrap.wrap(line, width, subsequent_indent=indent, break_long_words=False,
                                 break_on_hyphens=False)
    return out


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


def plots(all_rows, reports, folder):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    written = []
    # One row per (scenario, configuration): the first run that measured it.
    seen, rows = set(), []
    for _, r in all_rows:
        if r["workers"] == 1 and (r["scenario"], r["cell"]) not in seen:
            seen.add((r["scenario"], r["cell"]))
            rows.append(r)
    scenarios = list(OrderedDict.fromkeys(r["scenario"] for r in rows))
    limit = max(rep["time_limit_s"] for rep in reports)
    if not scenarios:
        return written
    ncol = min(4, len(scenarios))
    nrow = int(math.ceil(len(scenarios) / ncol))

    # Time to first solution vs k, one panel per scenario, a line per planner and model;
    # no heuristic drawn at k = 0.5 (left of k = 1); failures drawn at the time limit, hollow.
    fig, axes = plt.subplots(nrow, ncol, figsize=(4 * ncol, 3.3 * nrow), dpi=100, squeeze=False)
    for ax, s in zip(axes.flat, scenarios):
        series = OrderedDict()
        for r in rows:
            if r["scenario"] == s:
                series.setdefault((r["planner"], r["model"]), []).append(r)
        for (planner, model), rs in series.items():
            pts = sorted((max(r["k"], 0.5), r["median_time"]) for r in rs)
            xs = [p[0] for p in pts]
            ys = [min(p[1], limit) for p in pts]
            line, = ax.plot(xs, ys, "o-", label="%s %s" % (planner, model))
            fails = [(x, limit) for x, y in pts if math.isinf(y)]
            if fails:
                ax.plot([f[0] for f in fails], [f[1] for f in fails], "o", mfc="white",
                        color=line.get_color())
        ax.axhline(limit, color="grey", linestyle=":")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xlim(0.4, 20)
        ax.set_xticks([0.5, 1, 2, 4, 8, 16])
        ax.set_xticklabels(["none", "1", "2", "4", "8", "16"])
        ax.set_title(s, fontsize=10)
        ax.set_xlabel("k (none = OMPL's sampler)", fontsize=8)
        ax.set_ylabel("median time to solution (s)", fontsize=8)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(scenarios):]:
        ax.axis("off")
    fig.suptitle("Time to first exact solution vs k (hollow: median is a failure, drawn at the "
                 "time limit)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "time_vs_k.png"))
    plt.close(fig)
    written.append("time_vs_k.png")

    # Success vs time: fraction of a cell's runs solved by time t.
    fig, axes = plt.subplots(nrow, ncol, figsize=(4 * ncol, 3.3 * nrow), dpi=100, squeeze=False)
    for ax, s in zip(axes.flat, scenarios):
        for r in rows:
            if r["scenario"] != s:
                continue
            ts = sorted(t for t in r["times"] if math.isfinite(t))
            xs = [0.0] + ts + [limit]
            ys = [0.0] + [(i + 1) / r["runs"] for i in range(len(ts))] + [len(ts) / r["runs"]]
            ax.step(xs, ys, where="post", label=r["cell"],
                    linestyle="--" if r["k"] == 0 else "-")
        ax.set_xlim(0, limit)
        ax.set_ylim(-0.02, 1.02)
        ax.set_title(s, fontsize=10)
        ax.set_xlabel("time (s)", fontsize=8)
        ax.set_ylabel("fraction solved", fontsize=8)
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[len(scenarios):]:
        ax.axis("off")
    fig.suptitle("Success vs time (dashed: no heuristic)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "success_vs_time.png"))
    plt.close(fig)
    written.append("success_vs_time.png")

    # Real-time factor per model: planning (all cells of that model) and replay.
    groups = OrderedDict()
    for r in rows:
        g = groups.setdefault(r["scenario"], {"surface plan": [], "chain plan": [],
                                              "surface replay": [], "chain replay": []})
        if not math.isnan(r["rtf"]):
            g[r["model"] + " plan"].append(r["rtf"])
        if r["model"] == "surface":
            if not math.isnan(r["replay_rtf_surface"]):
                g["surface replay"].append(r["replay_rtf_surface"])
            if not math.isnan(r["replay_rtf_chain"]):
                g["chain replay"].append(r["replay_rtf_chain"])
    kinds = ["surface plan", "chain plan", "surface replay", "chain replay"]
    kinds = [k for k in kinds if any(g[k] for g in groups.values())]
    if kinds:
        fig, ax = plt.subplots(figsize=(max(6, 1.4 * len(groups)), 4), dpi=100)
        width = 0.8 / len(kinds)
        for i, kind in enumerate(kinds):
            xs = [j + i * width for j in range(len(groups))]
            ys = [median(g[kind]) if g[kind] else 0 for g in groups.values()]
            ax.bar(xs, ys, width, label=kind)
        ax.set_xticks([j + 0.4 - width / 2 for j in range(len(groups))])
        ax.set_xticklabels(list(groups), fontsize=8, rotation=20)
        ax.set_yscale("log")
        ax.set_ylabel("simulated s per wall s (median over cells)")
        ax.set_title("Real-time factor per track model", fontsize=10)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "rtf_per_model.png"))
        plt.close(fig)
        written.append("rtf_per_model.png")
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", nargs="+")
    parser.add_argument("--markdown", required=True)
    parser.add_argument("--section", required=True)
    parser.add_argument("--title", default="")
    parser.add_argument("--plots")
    args = parser.parse_args()
    body = (["## %s" % args.title, ""] if args.title else [])
    all_rows, reports = [], []
    for i, path in enumerate(args.results):
        report = json.load(open(path))
        report["_file"] = path
        reports.append(report)
        name = "Run %s" % chr(ord("A") + i)
        # Lazily ranked candidates (the planner config says so) simulate one per path step at best.
        lazy = any("candidate_evaluation: lazy" in str(text)
                   for text in report.get("configs", {}).values())
        for r in report["runs"]:
            r["_floor_k"] = 1 if lazy else max(r["k"], 1)
        rows = summarise(report["runs"])
        for r in rows:
            r["_limit"] = report["time_limit_s"]
            all_rows.append((name, r))
        body += ["### %s" % name, ""] + header(report, name) + matrix_table(rows) + \
            speedup_table(rows, report["time_limit_s"]) + floor_table(rows) + \
            thread_table(rows) + model_table(rows) + map_table(report) + [""]
    body += ["### Targets (ratios from the runs above)", "",
             "| target | measured | met |", "|---|---|---|"]
    for target, result, met in targets(all_rows):
        body.append("| %s | %s | %s |" % (target, result,
                                          "not measured" if met is None else
                                          ("met" if met else "**missed**")))
    if args.plots:
        os.makedirs(args.plots, exist_ok=True)
        written = plots(all_rows, reports, args.plots)
        rel = os.path.relpath(args.plots, os.path.dirname(os.path.abspath(args.markdown)))
        body += [""] + ["![%s](%s)" % (w, os.path.join(rel, w)) for w in written]
    text = "\n".join(wrapped(body))
    replace_section(args.markdown, args.section, text)
    print(text)


if __name__ == "__main__":
    main()
