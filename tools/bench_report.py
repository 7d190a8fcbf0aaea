#!/usr/bin/python3
"""Turns bench rows (JSON lines, DESIGN.md format) into a Markdown report and PNG
plots: cloth time per frame against stretch error (one curve per resolution, the
MuJoCo composite peer as its own markers), IK time per step against fingertip error
(ours and KDL per number of fingertips), and each scenario's real-time factor and
success rate.

Usage: tools/bench_report.py ROWS.jsonl OUTDIR
Writes OUTDIR/report.md, OUTDIR/cloth.png, OUTDIR/ik.png, OUTDIR/scenarios.png.
Uses Debian's python3-matplotlib (run with /usr/bin/python3)."""
import collections
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    rows = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError as e:
                sys.exit(f"{path}:{n}: not a JSON row: {e}")
    return rows


def cloth_plot(rows, out):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    by_size = collections.defaultdict(list)
    for r in rows:
        if r["suite"] == "cloth" and r["impl"] == "sticky":
            by_size[r["size"]].append(r)
    for size, rs in sorted(by_size.items()):
        # Every setting as a point; the line joins the Pareto front (no other setting
        # of this size is both faster and more accurate): the settings worth picking.
        pts = ax.plot([r["time_us"] for r in rs], [max(r["error"], 1e-6) for r in rs], "o", ms=4,
                      label=f"sticky {size}x{size}")
        front, best = [], float("inf")
        for r in sorted(rs, key=lambda r: r["time_us"]):
            if r["error"] < best:
                front.append(r)
                best = r["error"]
        ax.plot([r["time_us"] for r in front], [max(r["error"], 1e-6) for r in front], "-",
                color=pts[0].get_color(), lw=1)
    peer = [r for r in rows if r["suite"] == "cloth" and r["impl"] != "sticky"]
    for r in peer:
        ax.plot(r["time_us"], max(r["error"], 1e-6), "k*", ms=11)
        ax.annotate(f"{r['impl']} {r['size']}x{r['size']}", (r["time_us"], r["error"]),
                    textcoords="offset points", xytext=(-60, 8), fontsize=8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("time per 1/60 s frame (us, median)")
    ax.set_ylabel("max stretch of a hanging curtain (fraction)")
    ax.set_title("Cloth: speed against error (lower left is better)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def ik_plot(rows, out):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    groups = collections.defaultdict(list)
    for r in rows:
        if r["suite"] == "ik" and r["case"] == "track":
            groups[(r["impl"], r["size"])].append(r)
    for (impl, size), rs in sorted(groups.items()):
        rs.sort(key=lambda r: r["time_us"])
        style = "o-" if impl == "sticky" else "s--"
        ax.plot([r["time_us"] for r in rs], [max(r["error"], 1e-12) for r in rs], style, ms=4,
                label=f"{impl}, {size} tip{'s' if size > 1 else ''}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("time per 50 Hz control step (us, median)")
    ax.set_ylabel("worst fingertip error (m, mean over the path)")
    ax.set_title("IK: speed against error (lower left is better)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def scenario_plot(rows, out):
    rs = [r for r in rows if r["suite"] == "scenarios"]
    if not rs:
        return False
    rs.sort(key=lambda r: r["case"])
    names = [r["case"] for r in rs]
    rtf = [r["sim_s"] / (r["time_us"] * 1e-6) if r["time_us"] > 0 else 0 for r in rs]
    ok = [1 - r["error"] for r in rs]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 0.3 * len(rs) + 1.5), sharey=True)
    a1.barh(names, rtf, color="tab:blue")
    a1.axvline(1, color="k", lw=0.8)
    a1.set_xscale("log")
    a1.set_xlabel("real-time factor (simulated s per wall s, headless)")
    a2.barh(names, ok, color="tab:green")
    a2.set_xlim(0, 1)
    a2.set_xlabel("success rate over the seeds run")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return True


def table(rows, suite):
    rs = [r for r in rows if r["suite"] == suite]
    if not rs:
        return ""
    lines = ["| case | impl | size | iter | time (us) | sim (s) | error | unit | settings |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rs:
        lines.append(f"| {r['case']} | {r['impl']} | {r['size']} | {r['iterations']} | {r['time_us']:.1f} | "
                     f"{r['sim_s']:.4g} | {r['error']:.4g} | {r['error_unit']} | {r['settings']} |")
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = load(sys.argv[1])
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)
    cloth_plot(rows, os.path.join(out, "cloth.png"))
    ik_plot(rows, os.path.join(out, "ik.png"))
    have_sc = scenario_plot(rows, os.path.join(out, "scenarios.png"))
    machines = sorted({r.get("machine", "unknown") for r in rows})
    md = ["# Benchmark report", "",
          "Generated by `tools/bench` from `sticky bench all` rows. Machines (CPU, cores, load when",
          "each suite finished):", ""]
    md += [f"- {m}" for m in machines]
    md += ["", "![cloth](cloth.png)", "", "![ik](ik.png)", ""]
    if have_sc:
        md += ["![scenarios](scenarios.png)", ""]
    for suite in ["cloth", "ik", "scenarios", "render", "touch"]:
        t = table(rows, suite)
        if t:
            md += [f"## {suite}", "", t]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(md))
    print(f"bench_report: {len(rows)} rows -> {out}/report.md and plots")


if __name__ == "__main__":
    main()
