#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""PNG plots of a bench results folder (scripts/bench.sh): per scene a Pareto plot of frame time against
error (Tessera's sample distances as a curve, each VTK mapper as a point), per scene the frame time over
the orbit per renderer, and from tessera-bench the ablation and the in-cache roofline.

Usage: plots.py RESULTS [--out DIR]   (default DIR: RESULTS/plots). Needs Debian's python3-matplotlib."""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchdata as bd  # noqa: E402

STYLE = {"fixed-point": dict(marker="s", color="tab:red"), "gpu": dict(marker="^", color="tab:green"),
         "tessera-noaccel": dict(marker="x", color="tab:gray")}


def grid(n):
    cols = min(n, 2)
    return (n + cols - 1) // cols, cols


def scenes_presets(rows):
    scenes, presets = [], {}
    for r in rows:
        if r["scene"] not in scenes:
            scenes.append(r["scene"])
        presets.setdefault(r["scene"], [])
        if r["preset"] not in presets[r["scene"]]:
            presets[r["scene"]].append(r["preset"])
    return scenes, presets


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def label_panel(ax, title, xlabel, ylabel, legend_size):
    """Title, axis labels, a log-friendly grid and the legend of one panel."""
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=legend_size)


def save_grid(fig, axes, used, title, path):
    """Blanks the grid's unused panels, titles the figure and writes it as PNG."""
    for ax in list(axes.flat)[used:]:
        ax.axis("off")
    fig.suptitle(title)
    save(fig, path)


def pareto(rows, scene, presets, projection, path, zoom):
    nr, nc = grid(len(presets))
    fig, axes = plt.subplots(nr, nc, figsize=(6 * nc, 4.2 * nr), squeeze=False)
    for ax, preset in zip(axes.flat, presets):
        mine = [r for r in rows if r["scene"] == scene and r["preset"] == preset and r["projection"] == projection
                and bd.finite(bd.num(r, "truth_rmse"))]
        curve = sorted((bd.num(r, "sample_distance"), bd.num(r, "median_ms"), bd.num(r, "truth_rmse"))
                       for r in mine if r["mapper"] == bd.TESSERA or r["mapper"].startswith("tessera-step"))
        if curve:
            ax.plot([c[1] for c in curve], [c[2] for c in curve], "o-", color="tab:blue",
                    label="Tessera (sample distance)")
            for d, ms, e in curve:
                ax.annotate(f"{d:g} mm", (ms, e), textcoords="offset points", xytext=(5, 4), fontsize=8)
        for r in mine:
            if r["mapper"] in STYLE:
                ax.plot(bd.num(r, "median_ms"), bd.num(r, "truth_rmse"), linestyle="none", markersize=8,
                        label=bd.label(r["mapper"]), **STYLE[r["mapper"]])
        ax.set_xscale("log")
        ax.set_yscale("log")
        label_panel(ax, f"{scene}, {preset}, {projection}, zoom {zoom}",
                    "median frame time over the orbit (ms, log)", "RMSE vs ground truth (RGB in [0, 1], log)", 8)
    save_grid(fig, axes, len(presets), f"Time against error: {scene} (lower left is better)", path)


def orbit_plot(orbits, scene, presets, projection, path):
    nr, nc = grid(len(presets))
    fig, axes = plt.subplots(nr, nc, figsize=(6 * nc, 3.8 * nr), squeeze=False)
    for ax, preset in zip(axes.flat, presets):
        starts = []
        for (s, p, proj, mapper), frames in orbits.items():
            if s != scene or p != preset or proj != projection:
                continue
            style = {"linestyle": "--"} if mapper.startswith("tessera-") else {}
            ax.plot([f[0] for f in frames], [f[1] for f in frames], label=bd.label(mapper), **style)
            starts = [(f[0], f[2]) for i, f in enumerate(frames) if i == 0 or f[2] != frames[i - 1][2]]
        if len(starts) > 1:  # several orbit segments: mark where each starts
            for view, segment in starts:
                ax.axvline(view, color="0.6", linewidth=0.8, linestyle=":")
                ax.annotate(f"about {segment}", (view, 0.0), xycoords=("data", "axes fraction"),
                            xytext=(3, 3), textcoords="offset points", fontsize=7, color="0.4")
        ax.set_yscale("log")
        label_panel(ax, f"{scene}, {preset}, {projection}", "view of the orbit", "frame time (ms, log)", 7)
    save_grid(fig, axes, len(presets), f"Frame time over the orbit: {scene}", path)


def ablation_plot(engine, path):
    rates = bd.engine_rates(engine, "ablation")
    if not rates:
        return False
    scene, projection = sorted({(k[0], k[2]) for k in rates})[0]
    ms = {(k[1], k[3]): v[2] for k, v in rates.items() if k[0] == scene and k[2] == projection}
    presets = [p for p in ("bone", "soft-tissue", "xray", "xray-unshaded", "mip") if (p, "all-on") in ms]
    settings = list(dict.fromkeys(k[3] for k in rates if k[0] == scene and k[2] == projection))
    fig, ax = plt.subplots(figsize=(11, 4.5))
    width = 0.8 / max(len(presets), 1)
    for i, p in enumerate(presets):
        rel = [ms.get((p, s), math.nan) / ms[(p, "all-on")] for s in settings]
        ax.bar([x + i * width for x in range(len(settings))], rel, width, label=p)
    ax.axhline(1.0, color="black", linewidth=0.8)
    ax.set_xticks([x + 0.4 - width / 2 for x in range(len(settings))], settings, rotation=30, ha="right")
    ax.set_ylabel("median frame time / all-on")
    ax.set_title(f"Ablation (tessera-bench, {scene}, {projection}): time relative to every acceleration on")
    ax.legend(fontsize=8)
    ax.grid(True, axis="y", alpha=0.3)
    save(fig, path)
    return True


def roofline_plot(engine, path):
    orbit, roof = bd.engine_rates(engine, "orbit"), bd.engine_rates(engine, "roofline")
    if not orbit or not roof:
        return False
    names, values, tops = [], [], []
    for (scene, preset, proj, _), (rate, shaded, _, _) in sorted(orbit.items()):
        top = [v[0] for k, v in roof.items() if k[1] == bd.roofline_of(preset, shaded) and k[2] == proj]
        names.append(f"{scene}\n{preset}")
        values.append(rate)
        tops.append(top[0] if top else math.nan)
    fig, ax = plt.subplots(figsize=(max(6, 0.8 * len(names)), 4.5))
    ax.bar(range(len(names)), values, 0.6, label="real run (orbit)")
    ax.plot(range(len(names)), tops, "k_", markersize=30, mew=2, label="in-cache roofline (same kernel, 32^3)")
    ax.plot(range(len(names)), [t / 2 for t in tops], "r_", markersize=30, mew=1.5, label="target: half of it")
    ax.set_xticks(range(len(names)), names, fontsize=8)
    ax.set_ylabel("Msamples / s / core")
    ax.set_title("Samples per second per core against the in-cache roofline (tessera-bench)")
    ax.legend(fontsize=8)
    ax.grid(True, axis="y", alpha=0.3)
    save(fig, path)
    return True


def folder_plots(folder, out, zoom, orbit_name, paretos=True):
    """The plots of one tessera-vtk-bench folder, per scene and projection: the Pareto plot (when paretos)
    and, when orbit_name is given (orbit, orbit-long), the frame time over the orbit. Returns the files."""
    rows, orbits = bd.vtk_summary(folder), bd.vtk_orbits(folder)
    scenes, presets = scenes_presets(rows)
    suffix = "" if zoom == "1" else f"-zoom{zoom}"
    written = []
    for scene in scenes:
        for proj in sorted({r["projection"] for r in rows}):
            if paretos:
                written.append(os.path.join(out, f"pareto-{scene}-{proj}{suffix}.png"))
                pareto(rows, scene, presets[scene], proj, written[-1], zoom)
            if orbit_name:
                written.append(os.path.join(out, f"{orbit_name}-{scene}-{proj}.png"))
                orbit_plot(orbits, scene, presets[scene], proj, written[-1])
    return written


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("--out")
    a = ap.parse_args()
    out = a.out or os.path.join(a.results, "plots")
    os.makedirs(out, exist_ok=True)
    written = []
    for zoom, folder in bd.vtk_folders(a.results):
        written += folder_plots(folder, out, zoom, "orbit" if zoom == "1" else None)
    long_orbits = bd.long_orbit_folder(a.results)
    if long_orbits:
        written += folder_plots(long_orbits, out, "1", "orbit-long", paretos=False)
    for zoom, folder in bd.engine_folders(a.results):
        if zoom != "1":
            continue
        for name, fn in (("ablation.png", ablation_plot), ("roofline.png", roofline_plot)):
            if fn(folder, os.path.join(out, name)):
                written.append(os.path.join(out, name))
    if not written:
        print("plots.py: nothing to plot in " + a.results, file=sys.stderr)
        return 1
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
