#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The benchmark results page (docs/benchmark-results.md) from a bench results folder (scripts/bench.sh):
the run (machine, commit, load, exact command), Tessera against VTK's mappers per scene and preset, the
Pareto and orbit plots, the in-cache roofline, the ablation and the targets of issue 6 (met / missed and
by how much).

Usage: results_page.py RESULTS --page FILE --command TEXT [--load TEXT] [--plots-rel PATH]"""
import argparse
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchdata as bd  # noqa: E402


def f(v, d=1):
    return "-" if not bd.finite(v) else f"{v:.{d}f}"


def table(header, rows, text_cols=1):
    out = ["| " + " | ".join(header) + " |",
           "| " + " | ".join("---" if i < text_cols else "---:" for i in range(len(header))) + " |"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


def cpu():
    model, n = "unknown", 0
    with open("/proc/cpuinfo") as fh:
        for line in fh:
            if line.startswith("model name") and model == "unknown":
                model = line.split(":", 1)[1].strip()
            n += line.startswith("processor")
    return f"{model}, {n} hardware threads"


def git(*args):
    try:
        return subprocess.run(["git", *args], capture_output=True, text=True, check=True,
                              cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def verdict(met, how):
    return ("met" if met else "**missed**") + f" ({how})"


def peers_section(rows):
    out = []
    for t in rows:
        if t["mapper"] != bd.TESSERA:
            continue
        fp, gpu = bd.find(rows, "fixed-point", t), bd.find(rows, "gpu", t)

        def cell(r):
            if not r:
                return "-"
            return f'{f(bd.num(r, "median_ms"), 0)} ({f(bd.num(r, "min_ms"), 0)}-{f(bd.num(r, "max_ms"), 0)})'

        def psnr(r):
            return f(bd.num(r, "truth_psnr")) if r else "-"

        out.append([t["scene"], t["preset"], t["projection"], cell(t), cell(fp), cell(gpu),
                    f(bd.num(fp, "ratio_median_vs_tessera"), 2) + "x" if fp else "-",
                    f(bd.num(t, "first_frame_ms"), 0) + " / " + (f(bd.num(fp, "first_frame_ms"), 0) if fp else "-"),
                    " / ".join(f(bd.num(r, "tf_edit_ms"), 0) if r and bd.finite(bd.num(r, "tf_edit_ms")) else "-"
                               for r in (t, fp, gpu)),
                    " / ".join(psnr(r) for r in (t, fp, gpu)),
                    " / ".join(f(bd.num(r, "truth_ssim"), 3) if r else "-" for r in (t, fp, gpu)),
                    " / ".join(f(bd.num(r, "peak_rss_mib"), 0) if r else "-" for r in (t, fp, gpu))])
    return table(["scene", "preset", "projection", "Tessera ms", "FP ms", "GPU ms", "FP / Tessera",
                  "first frame T / FP ms", "TF edit T / FP / GPU ms", "PSNR vs truth T / FP / GPU dB", "SSIM vs truth T / FP / GPU",
                  "peak RSS T / FP / GPU MiB"], out, 3)


def pareto_section(rows):
    out = []
    for r in rows:
        if not bd.finite(bd.num(r, "truth_rmse")):
            continue
        out.append([r["scene"], r["preset"], r["projection"], bd.label(r["mapper"]),
                    f(bd.num(r, "sample_distance"), 2), f(bd.num(r, "median_ms")),
                    f(bd.num(r, "truth_rmse") * 1e3, 2), f(bd.num(r, "truth_psnr")), f(bd.num(r, "truth_ssim"), 4),
                    f(bd.num(r, "psnr")), f(bd.num(r, "ssim"), 4)])
    return table(["scene", "preset", "projection", "renderer", "sample distance mm", "median ms",
                  "RMSE vs truth x1e-3", "PSNR vs truth dB", "SSIM vs truth", "PSNR vs reference dB",
                  "SSIM vs reference"], out, 4)


def targets(vtk_rows, engine, orbit_rows=None, machine=None):
    """The targets of issue 6. Per-view and spread targets use the long orbits when there are some; the
    others take the long orbits' scenes that the default run lacks (the 1 GiB chest) as well."""
    out = []
    view_rows = orbit_rows or vtk_rows
    vtk_rows = vtk_rows + [r for r in orbit_rows or [] if r["scene"] not in {v["scene"] for v in vtk_rows}]
    views_note = " (long orbits)" if orbit_rows else ""
    ratios = [(bd.num(fp, "ratio_median_vs_tessera"), fp, bd.find(vtk_rows, bd.TESSERA, fp))
              for fp in vtk_rows if fp["mapper"] == "fixed-point" and bd.finite(bd.num(fp, "ratio_median_vs_tessera"))]
    if ratios:
        worst = min(ratios, key=lambda x: x[0])
        n_met = sum(r >= 5 for r, _, _ in ratios)
        out.append(["at least 5x faster than fixed point on every preset, shaded and unshaded (orbit medians)",
                    f"{f(worst[0], 2)}x worst ({worst[1]['scene']} {worst[1]['preset']} {worst[1]['projection']}); "
                    f"best {f(max(r for r, _, _ in ratios), 2)}x",
                    verdict(worst[0] >= 5, f"{n_met} of {len(ratios)} rows; worst is {f(5 / worst[0], 1)}x short")])
        lower = [(t, fp) for _, fp, t in ratios if t and bd.finite(bd.num(t, "truth_rmse"))]
        n_lower = sum(bd.num(t, "truth_rmse") < bd.num(fp, "truth_rmse") for t, fp in lower)
        out.append(["... at lower error (RMSE vs ground truth, Tessera at the same sample distance as fixed point)",
                    f"lower on {n_lower} of {len(lower)} rows", verdict(bool(lower) and n_lower == len(lower), "Tessera at 1 x; the step variants are in the Pareto plots")])
    per_view = [(bd.num(r, "ratio_per_view_min"), r) for r in view_rows
                if r["mapper"] in bd.PEERS and bd.finite(bd.num(r, "ratio_per_view_min"))]
    if per_view:
        w = min(per_view, key=lambda x: x[0])
        n = sum(v > 1 for v, _ in per_view)
        out.append(["faster than each peer on every orbit view" + views_note,
                    f"worst view {f(w[0], 2)}x ({bd.label(w[1]['mapper'])}, {w[1]['scene']} {w[1]['preset']})",
                    verdict(n == len(per_view), f"{n} of {len(per_view)} scene/preset/peer rows")])
    spreads = [(bd.num(r, "max_ms") / bd.num(r, "min_ms"), r) for r in view_rows if r["mapper"] == bd.TESSERA]
    if spreads:
        w = max(spreads, key=lambda x: x[0])
        n = sum(s <= 1.5 for s, _ in spreads)
        out.append(["orbit spread (max / min frame time) <= 1.5, Tessera" + views_note,
                    f"worst {f(w[0], 2)} ({w[1]['scene']} {w[1]['preset']} {w[1]['projection']})",
                    verdict(w[0] <= 1.5, f"{n} of {len(spreads)} rows")])
    firsts = []
    for t in vtk_rows:
        fp = bd.find(vtk_rows, "fixed-point", t) if t["mapper"] == bd.TESSERA and t["shaded"] == "1" else None
        if fp:
            firsts.append((bd.num(fp, "first_frame_ms") / bd.num(t, "first_frame_ms"), t))
    if firsts:
        w = min(firsts, key=lambda x: x[0])
        n = sum(x >= 15 for x, _ in firsts)
        out.append(["first frame <= 1/15 of fixed point's shaded first frame",
                    f"worst: FP's first frame {f(w[0], 1)}x Tessera's ({w[1]['scene']} {w[1]['preset']}); best "
                    f"{f(max(x for x, _ in firsts), 1)}x", verdict(w[0] >= 15, f"{n} of {len(firsts)} shaded rows")])
    if engine:
        orbit, roof = bd.engine_rates(engine, "orbit"), bd.engine_rates(engine, "roofline")
        for (scene, preset, proj, _), (rate, shaded, _, _) in sorted(orbit.items()):
            if preset not in ("xray", "xray-unshaded"):
                continue
            top = [v[0] for k, v in roof.items() if k[1] == bd.roofline_of(preset, shaded) and k[2] == proj]
            if top:
                frac = rate / top[0]
                out.append([f"samples/s/core >= 1/2 of the in-cache roofline ({scene}, {preset}, {proj})",
                            f"{f(rate, 2)} of {f(top[0], 2)} Msamples/s/core = {f(100 * frac, 0)}%",
                            verdict(frac >= 0.5, "tessera-bench, same run")])
        # The machine's limit (../shared/tools/roofline/run.sh, same run): real-data rows at >= 1/2 of
        # its 16-wide AVX-512 rate for the same work (shaded or unshaded).
        for (scene, preset, proj, _), (rate, shaded, _, _) in sorted(orbit.items()):
            top = (machine or {}).get((shaded, "avx512"))
            if scene not in ("head", "big", "chest") or not top:
                continue
            frac = rate / top
            out.append([f"samples/s/core >= 1/2 of the machine's roofline ({scene}, {preset}, {proj})",
                        f"{f(rate, 1)} of {f(top, 1)} Msamples/s/core ({'shaded' if shaded else 'unshaded'}, "
                        f"AVX-512) = {f(100 * frac, 0)}%",
                        verdict(frac >= 0.5, "roofline/run.sh, same run")])
        worst = {}
        for r in bd.read_csv(os.path.join(engine, "memory.csv")):
            if r["setting"] == "all-on" and r["brick_size"] == "32":
                worst[r["scene"]] = max(worst.get(r["scene"], 0.0), bd.num(r, "acceleration_fraction"))
        for scene, fr in sorted(worst.items()):
            out.append([f"acceleration structures <= 12% of the volume ({scene})", f"{f(100 * fr, 1)}%",
                        verdict(fr <= 0.12, f"{f(fr / 0.12, 1)}x the limit" if fr > 0.12 else "within")])
    return table(["target (issue 6, 2 cores, same run)", "measured", "status"], out, 1)


def ablation_section(engine):
    rates = bd.engine_rates(engine, "ablation") if engine else {}
    if not rates:
        return "Not run.\n"
    presets = list(dict.fromkeys(k[1] for k in rates))
    settings = list(dict.fromkeys(k[3] for k in rates))
    scenes = list(dict.fromkeys((k[0], k[2]) for k in rates))
    text = ""
    for scene, proj in scenes:
        rows = []
        for s in settings:
            row = [s]
            for p in presets:
                v, base = rates.get((scene, p, proj, s)), rates.get((scene, p, proj, "all-on"))
                row.append(f"{f(v[2])} ({f(v[2] / base[2], 2)}x)" if v and base else "-")
            rows.append(row)
        text += f"**{scene}**, {proj} (median ms, time / all-on):\n\n" + table(["setting"] + presets, rows)
    return text


def plot_images(rows, results, rel, alt, name):
    """Markdown images of the plots that exist under RESULTS/plots, one per scene and projection of the
    rows; name(scene, projection) gives the file name."""
    out = []
    for s in dict.fromkeys(r["scene"] for r in rows):
        for p in dict.fromkeys(r["projection"] for r in rows):
            f = name(s, p)
            if os.path.exists(os.path.join(results, "plots", f)):
                out.append(f"![{alt} {s} {p}]({rel}/plots/{f})\n")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("--page", required=True)
    ap.add_argument("--command", required=True)
    ap.add_argument("--load", default="not recorded")
    ap.add_argument("--mode", default="default")
    a = ap.parse_args()
    page_dir = os.path.dirname(os.path.abspath(a.page))
    rel = os.path.relpath(os.path.abspath(a.results), page_dir)
    vtk = bd.vtk_folders(a.results)
    engines = dict(bd.engine_folders(a.results))
    engine = engines.get("1")
    md = ["<!-- Generated by tests/bench/results_page.py (scripts/bench.sh --publish): do not edit by hand. -->\n",
          "# Benchmark results: Tessera against VTK's mappers\n",
          "How the programs measure is in [benchmarks.md](benchmarks.md) (tessera-bench) and "
          "[benchmarks-vtk.md](benchmarks-vtk.md) (tessera-vtk-bench); this page is the latest run of the whole "
          f"suite. Every CSV file, summary and plot of the run is under [{rel}]({rel}/).\n",
          table(["", ""], [["command", f"`{a.command}`"], ["mode", a.mode], ["machine", cpu()],
                           ["commit", git("rev-parse", "--short", "HEAD") +
                            (" (tracked files had uncommitted changes)" if git("status", "--porcelain", "-uno") else "")],
                           ["machine load", a.load]]),
          "Compare ratios within this run only: the machine is shared and every number is wall-clock time.\n"]
    for zoom, folder in vtk:
        rows = bd.vtk_summary(folder)
        md.append(f"## Tessera, fixed point and GPU, zoom {zoom}\n")
        md.append("Orbit medians in ms (min-max), FP / Tessera ratio of the medians (above 1: Tessera faster), "
                  "first frame after SetInput, the Render after a transfer-function edit (every opacity node moved by 1% "
                  "of the range; median of 6), error of the first view against the ground truth (the "
                  "reference renderer at a quarter of the sample distance; for ml the exact field), peak RSS "
                  "of each mapper's process. Parameters were matched as "
                  "[benchmarks-vtk.md](benchmarks-vtk.md#how-the-mappers-are-matched) says.\n")
        md.append(peers_section(rows))
        md.append("### Time against error\n")
        suffix = "" if zoom == "1" else f"-zoom{zoom}"
        md += plot_images(rows, a.results, rel, "Pareto", lambda s, p: f"pareto-{s}-{p}{suffix}.png")
        md.append("<details><summary>Every renderer and setting</summary>\n\n" + pareto_section(rows) +
                  "\n</details>\n")
        if zoom == "1":
            md.append("### Frame time over the orbit\n")
            md += plot_images(rows, a.results, rel, "orbit", lambda s, p: f"orbit-{s}-{p}.png")
    long_orbits = bd.long_orbit_folder(a.results)
    orbit_rows = bd.vtk_summary(long_orbits) if long_orbits else None
    if orbit_rows:
        n_views = max(int(bd.num(r, "views")) for r in orbit_rows)
        acc = max(int(bd.num(r, "accuracy_size")) for r in orbit_rows)
        md.append("## Long orbits: Tessera and fixed point, both projections\n")
        md.append(f"tessera-vtk-bench --full: {n_views} views about y, x, z and a skewed axis (the box fits the "
                  "image), every view timed, on the CT scenes up to the 1 GiB chest (chest-big), the opaque and the "
                  f"fully translucent preset. Columns as above; the error is of the first view at {acc} x {acc}.\n")
        md.append(peers_section(orbit_rows))
        md += plot_images(orbit_rows, a.results, rel, "long orbit", lambda s, p: f"orbit-long-{s}-{p}.png")
    md.append("## In-cache roofline (tessera-bench)\n")
    if os.path.exists(os.path.join(a.results, "plots", "roofline.png")):
        md.append(f"![roofline]({rel}/plots/roofline.png)\n")
    md.append("The same kernel on a 32^3 int16 block of the head (in L2); the table is in "
              f"[engine/summary.md]({rel}/engine/summary.md#in-cache-roofline).\n")
    machine = bd.machine_roofline(a.results)
    if machine:
        md.append("The machine's own limit, measured apart from the engine in the same run "
                  "(../shared/tools/roofline/run.sh: one 32^3 int16 brick in L2, trilinear + table + compositing; "
                  f"shaded from a filled gradient grid; [machine-roofline.txt]({rel}/machine-roofline.txt)):\n")
        md.append(table(["variant", "unshaded Msamples/s/core", "shaded Msamples/s/core"],
                        [[v, f(machine.get((False, v)), 1), f(machine.get((True, v)), 1)] for v in ("scalar", "avx512")]))
    md.append("## Ablation (tessera-bench)\n")
    if os.path.exists(os.path.join(a.results, "plots", "ablation.png")):
        md.append(f"![ablation]({rel}/plots/ablation.png)\n")
    md.append(ablation_section(engine))
    md.append("## Targets\n")
    md.append(targets(bd.vtk_summary(vtk[0][1]) if vtk else [], engine, orbit_rows, bd.machine_roofline(a.results)))
    md.append("\n## Notes\n")
    md.append("- Speed: Tessera ran its packet kernels (core/render/PacketKernel.cpp: 16 rays per AVX-512 step, "
              "docs/engine.md); they are gather-bound, and every path gives the same image as the scalar kernel.\n"
              "- Error: RMSE, PSNR and SSIM of the window's 8-bit RGB over black against the reference renderer's "
              "image; SSIM with OpenCV's primitives (tests/bench/BenchSsim.h). Ground truth: the reference at a "
              "quarter of the sample distance; for ml the exact Marschner-Lobb field sampled 3 times finer.\n"
              "- Roofline: the same kernel on one thread on a 32^3 block in L2 (one brick) at 1/8 of the sample "
              "distance, per-ray set-up included; judged on the X-ray presets, where samples dominate. The real "
              "runs' samples/s/core divide by their threads, so their fraction includes how well the threads "
              "share the work. It is measured after the orbits, on few views; a fraction above 100% would say "
              "the roofline was taken under more load than the real run.\n"
              "- First frame: the mapper's first Render after SetInput in a process of its own (Tessera: bricking "
              "and octrees; fixed point: gradient and normal encoding, its slow shaded first frame).\n"
              "- Memory: acceleration structures from tessera-bench (Raycaster::memory, brick 32, all presets); "
              "peak RSS of each mapper's process from tessera-vtk-bench.\n")
    with open(a.page, "w") as fh:
        fh.write("\n".join(md))
    print(a.page)
    return 0


if __name__ == "__main__":
    sys.exit(main())
