#!/usr/bin/python3
"""Turns bench rows (JSON lines, DESIGN.md format) into a Markdown report and PNG
plots: cloth time per frame against stretch error (one curve per resolution, the
MuJoCo composite peer as its own markers), the cloth stability map (which
iterations x substeps stay stable at each resolution and constraint type set), IK
time per step against fingertip error (ours and KDL per number of fingertips), and
each scenario's real-time factor and success rate.

Usage: tools/bench_report.py ROWS.jsonl OUTDIR
Writes OUTDIR/report.md, OUTDIR/cloth.png, OUTDIR/cloth_stability.png, OUTDIR/ik.png,
OUTDIR/scenarios.png.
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
        # Which setting each point is: its iterations and, when not 1, its substeps.
        for r in rs:
            sub_steps = settings_dict(r).get("substeps", "1")
            label = f"{r['iterations']}it" + (f"x{sub_steps}s" if sub_steps != "1" else "")
            ax.annotate(label, (r["time_us"], max(r["error"], 1e-6)), textcoords="offset points",
                        xytext=(3, 3), fontsize=6, color=pts[0].get_color())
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
    ax.set_title("Cloth: speed against error (lower left is better; labels: iterations x substeps)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def settings_dict(r):
    """The key=value words of a row's settings (other words are skipped)."""
    out = {}
    for word in r.get("settings", "").split():
        if "=" in word:
            k, v = word.split("=", 1)
            out[k] = v
    return out


def stability_rows(rows):
    """cloth-stability rows as (row, settings dict), with substeps as an int."""
    out = []
    for r in rows:
        if r["suite"] != "cloth-stability":
            continue
        d = settings_dict(r)
        d["substeps"] = int(d.get("substeps", "1"))
        # Rows from before issue 17 have no method: the thesis's Gauss-Seidel. A panel
        # (and a table) is one method on one type set.
        d["method"] = d.get("method", "gs")
        d["types"] = d["types"] if d["method"] == "gs" else f"{d['types']} [{d['method']}]"
        out.append((r, d))
    return out


def stability_plot(rows, out):
    """One panel per (type set, resolution): iterations against substeps, a dot per
    setting coloured by its peak stretch if stable, a red cross if not."""
    srs = stability_rows(rows)
    if not srs:
        return False
    types = list(dict.fromkeys(d["types"] for _, d in srs))
    sizes = sorted({r["size"] for r, _ in srs})
    fig, axes = plt.subplots(len(types), len(sizes), figsize=(3.1 * len(sizes) + 1.2, 2.3 * len(types) + 0.6),
                             squeeze=False, sharex=True, sharey=True)
    subs = sorted({d["substeps"] for _, d in srs})
    iters = sorted({r["iterations"] for r, _ in srs})
    sc = None
    for i, t in enumerate(types):
        for j, n in enumerate(sizes):
            ax = axes[i][j]
            if not any(d["types"] == t and r["size"] == n for r, d in srs):
                ax.text(0.5, 0.5, "not run", ha="center", va="center", transform=ax.transAxes, fontsize=8,
                        color="0.5")
            for r, d in srs:
                if d["types"] != t or r["size"] != n:
                    continue
                x, y = subs.index(d["substeps"]), iters.index(r["iterations"])
                if d.get("stable") == "yes":
                    sc = ax.scatter([x], [y], c=[min(float(d.get("peak_stretch", 0)), 1.0)], cmap="viridis",
                                    vmin=0, vmax=1, s=70, edgecolors="k", linewidths=0.5)
                else:
                    ax.plot([x], [y], "x", color="tab:red", ms=9, mew=2)
            ax.set_xticks(range(len(subs)))
            ax.set_xticklabels([str(v) for v in subs], fontsize=7)
            ax.set_yticks(range(len(iters)))
            ax.set_yticklabels([str(v) for v in iters], fontsize=7)
            ax.set_xlim(-0.5, len(subs) - 0.5)
            ax.set_ylim(-0.5, len(iters) - 0.5)
            ax.grid(True, alpha=0.3)
            if i == 0:
                ax.set_title(f"{n}x{n}", fontsize=9)
            if j == 0:
                ax.set_ylabel(f"{t}\niterations", fontsize=8)
            if i == len(types) - 1:
                ax.set_xlabel("substeps", fontsize=8)
    if sc is not None:
        cb = fig.colorbar(sc, ax=axes, shrink=0.6)
        cb.set_label("peak stretch of a stable setting (fraction)", fontsize=8)
    fig.suptitle("Cloth stability: two-corner hang with a jerk (x = unstable)", fontsize=10)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return True


def stability_tables(rows):
    """Markdown: per type set, a grid (iterations x substeps by resolution) of the
    verdict with the end stretch and frame time, then the cheapest stable setting."""
    srs = stability_rows(rows)
    if not srs:
        return ""
    types = list(dict.fromkeys(d["types"] for _, d in srs))
    md = ["Each cell: stable (yes) or the first criterion it failed, then the max stretch at the end",
          "of the hold and the median time of a frame (wall; cpu: the thread's CPU time, less",
          "sensitive to a loaded machine). Methods: gs = the thesis's Gauss-Seidel passes;",
          "[tethers] adds anchor tethers, [tethers+limit] also a 4% strain limit, [tethers+hlimit] the same limit",
          "run first on coarse levels of each grid column and row, [tethers+hlimit+holds] with those levels at a",
          "quarter of the limit and extra passes near the held particles. Stable = finite, no stretch constraint ever",
          "past twice its rest length, kinetic energy and spread bounded (see docs/performance.md).", ""]
    def ms(us):
        return f"{us:.0f} us" if us < 1000 else f"{us / 1000:.1f} ms"

    for t in types:
        cells = {}
        for r, d in srs:
            if d["types"] == t:
                cells[(r["iterations"], d["substeps"], r["size"])] = (r, d)
        sizes = sorted({n for _, _, n in cells})
        keys = sorted({(it, sub) for it, sub, _ in cells}, key=lambda k: (k[0] * k[1], k[0]))
        stiff = next(d.get("stiffness", "") for _, d in srs if d["types"] == t)
        md += [f"**{t}** (stiffness stretch/shear/bend {stiff})", "",
               "| iterations x substeps | " + " | ".join(f"{n}x{n}" for n in sizes) + " |",
               "|---|" + "---|" * len(sizes)]
        for it, sub in keys:
            line = f"| {it} x {sub} |"
            for n in sizes:
                c = cells.get((it, sub, n))
                if c is None:
                    line += " |"
                    continue
                r, d = c
                verdict = "yes" if d.get("stable") == "yes" else f"**no** ({d.get('unstable_by', '?')})"
                cpu = f" (cpu {ms(float(d['cpu_us']))})" if "cpu_us" in d else ""
                line += f" {verdict} {r['error']:.3g}, {ms(r['time_us'])}{cpu} |"
            md.append(line)
        md.append("")
        picks = []
        for n in sizes:
            ok = [(r, d) for (it, sub, m), (r, d) in cells.items() if m == n and d.get("stable") == "yes"]
            if ok:
                r, d = min(ok, key=lambda c: float(c[1].get("Mproj_per_frame", c[0]["time_us"])))
                picks.append(f"{n}x{n}: {r['iterations']} x {d['substeps']} ({ms(r['time_us'])}, "
                             f"end stretch {r['error']:.3g})")
            else:
                picks.append(f"{n}x{n}: none stable")
        md += ["Cheapest stable (fewest projections per frame): " + "; ".join(picks) + ".", ""]
    return "\n".join(md) + "\n"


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


def scenario_rtf(r):
    return r["sim_s"] / (r["time_us"] * 1e-6) if r["time_us"] > 0 else 0


def scenario_plot(rows, out):
    rs = sorted((r for r in rows if r["suite"] == "scenarios" and r["impl"] == "sticky"),
                key=lambda r: r["case"])
    if not rs:
        return False
    video = {r["case"]: r for r in rows if r["suite"] == "scenarios" and r["impl"] == "sticky+video"}
    # A scenario that draws nothing from its seed (random=0) gives the same run on
    # every seed: it is one sample, whatever the number of seeds run.
    def runs(r):
        return 1 if settings_dict(r).get("random") == "0" else r["iterations"]
    names = [f"{r['case']} ({'1 run, deterministic' if runs(r) == 1 else str(runs(r)) + ' seeds'})" for r in rs]
    video_label = "with video"
    if video:
        v = settings_dict(next(iter(video.values())))
        video_label = f"with {v.get('video', '?')} video, shadows {v.get('shadows', '?')}"
    ys = list(range(len(rs)))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 0.3 * len(rs) + 1.5), sharey=True)
    a1.barh([y + 0.2 for y in ys], [scenario_rtf(r) for r in rs], height=0.4, color="tab:blue",
            label="headless")
    if video:
        a1.barh([y - 0.2 for y in ys], [scenario_rtf(video[r["case"]]) if r["case"] in video else 0 for r in rs],
                height=0.4, color="tab:orange", label=video_label)
    a1.axvline(1, color="k", lw=0.8)
    a1.axvline(10, color="k", lw=0.8, ls=":")
    a1.set_xscale("log")
    a1.set_yticks(ys)
    a1.set_yticklabels(names)
    a1.set_xlabel("real-time factor (simulated s per wall s)")
    a1.legend(fontsize=7)
    a2.barh(ys, [1 - r["error"] for r in rs], color="tab:green")
    a2.axvline(0.9, color="k", lw=0.8, ls=":")
    a2.set_xlim(0, 1)
    a2.set_xlabel("success rate over the seeds run")
    for y, r in zip(ys, rs):
        ok = round((1 - r["error"]) * r["iterations"])
        a2.annotate("1/1" if runs(r) == 1 and ok == r["iterations"] else
                    ("0/1" if runs(r) == 1 and ok == 0 else f"{ok}/{r['iterations']}"),
                    (0.02, y), va="center", fontsize=7, color="white")
    fig.suptitle(f"Scenarios: real-time factor and success ({len(rs)} scenarios)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return True


def scenario_table(rows):
    rs = sorted((r for r in rows if r["suite"] == "scenarios" and r["impl"] == "sticky"),
                key=lambda r: r["case"])
    if not rs:
        return ""
    video = {r["case"]: r for r in rows if r["suite"] == "scenarios" and r["impl"] == "sticky+video"}
    lines = ["| scenario | seeds | succeeded | real-time factor headless | with video |",
             "|---|---|---|---|---|"]
    for r in rs:
        n = r["iterations"]
        ok = round((1 - r["error"]) * n)
        v = f"{scenario_rtf(video[r['case']]):.1f}" if r["case"] in video else "-"
        lines.append(f"| {r['case']} | {n} | {ok}/{n} ({100 * ok / n:.0f}%) | {scenario_rtf(r):.1f} | {v} |")
    return "\n".join(lines) + "\n"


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
    have_stab = stability_plot(rows, os.path.join(out, "cloth_stability.png"))
    ik_plot(rows, os.path.join(out, "ik.png"))
    have_sc = scenario_plot(rows, os.path.join(out, "scenarios.png"))
    machines = sorted({r.get("machine", "unknown") for r in rows})
    md = ["# Benchmark report", "",
          "Generated by `tools/bench` from `sticky bench all` rows. Machines (CPU, cores, load when",
          "each suite finished):", ""]
    md += [f"- {m}" for m in machines]
    md += ["", "![cloth](cloth.png)", ""]
    if have_stab:
        md += ["![cloth stability](cloth_stability.png)", ""]
    md += ["![ik](ik.png)", ""]
    if have_sc:
        md += ["![scenarios](scenarios.png)", ""]
    for suite in ["cloth", "cloth-stability", "ik", "scenarios", "render", "touch", "live"]:
        t = table(rows, suite)
        if t:
            md += [f"## {suite}", ""]
            if suite == "cloth-stability":
                md += [stability_tables(rows), "All rows:", ""]
            if suite == "scenarios":
                md += [scenario_table(rows), "All rows:", ""]
            md += [t]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(md))
    print(f"bench_report: {len(rows)} rows -> {out}/report.md and plots")


if __name__ == "__main__":
    main()
