# SPDX-License-Identifier: MIT
"""Reading a bench results folder (scripts/bench.sh): the CSV files of tessera-bench (engine/) and of
tessera-vtk-bench (vtk/, and vtk-zoomZ/ for other zooms), and the numbers plots.py and results_page.py
derive from them. Plain csv + statistics: no pandas."""
import csv
import math
import os
import statistics

TESSERA = "tessera"
PEERS = ("fixed-point", "gpu")
LABELS = {"tessera": "Tessera", "fixed-point": "VTK fixed point", "gpu": "VTK GPU (llvmpipe)",
          "tessera-noaccel": "Tessera, accelerations off"}


def label(mapper):
    if mapper in LABELS:
        return LABELS[mapper]
    if mapper.startswith("tessera-step"):
        return "Tessera, step x" + mapper[len("tessera-step"):]
    return mapper


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(row, key):
    try:
        v = float(row.get(key, ""))
    except ValueError:
        return math.nan
    return v


def finite(v):
    return v is not None and not math.isnan(v) and not math.isinf(v)


def zoom_folders(results, prefix):
    """(zoom label, folder) of every output folder named PREFIX (zoom 1) or PREFIX-zoomZ, zoom 1 first."""
    out = []
    for name in sorted(os.listdir(results)):
        path = os.path.join(results, name)
        if os.path.isdir(path) and (name == prefix or name.startswith(prefix + "-zoom")):
            zoom = "1" if name == prefix else name[len(prefix + "-zoom"):]
            out.append((zoom, path))
    out.sort(key=lambda z: (z[0] != "1", z[0]))
    return out


def vtk_folders(results):
    """The tessera-vtk-bench outputs: vtk/ and vtk-zoomZ/."""
    return zoom_folders(results, "vtk")


def long_orbit_folder(results):
    """The long orbits of scripts/bench.sh --full (tessera-vtk-bench --full in vtk-orbit/), or None."""
    path = os.path.join(results, "vtk-orbit")
    return path if os.path.exists(os.path.join(path, "summary.csv")) else None


def engine_folders(results):
    """The tessera-bench outputs: engine/ and engine-zoomZ/."""
    return zoom_folders(results, "engine")


def vtk_summary(folder):
    return [r for r in read_csv(os.path.join(folder, "summary.csv")) if r["status"] == "ok"]


def vtk_orbits(folder):
    """{(scene, preset, projection, mapper): [(view, ms, segment), ...]} of the orbit frames (segment: the
    axis of the orbit segment the view belongs to, y, x, z or skew)."""
    out = {}
    for r in read_csv(os.path.join(folder, "frames.csv")):
        if r["frame"] != "orbit":
            continue
        key = (r["scene"], r["preset"], r["projection"], r["mapper"])
        out.setdefault(key, []).append((int(float(r["view"])), num(r, "render_ms"), r.get("segment", "")))
    for v in out.values():
        v.sort()
    return out


def find(rows, mapper, like):
    for r in rows:
        if r["mapper"] == mapper and all(r[k] == like[k] for k in ("scene", "preset", "projection")):
            return r
    return None


def engine_rates(folder, experiment):
    """{(scene, preset, projection, setting): (Msamples/s/core, shaded, median ms, max/min)} over a run."""
    acc = {}
    for r in read_csv(os.path.join(folder, "frames.csv")):
        if r["experiment"] != experiment:
            continue
        key = (r["scene"], r["preset"], r["projection"], r["setting"])
        a = acc.setdefault(key, {"samples": 0.0, "s": 0.0, "threads": num(r, "threads"), "ms": [],
                                 "shaded": r["shaded"] == "1"})
        a["samples"] += num(r, "samples")
        a["s"] += num(r, "frame_ms") / 1000.0
        a["ms"].append(num(r, "frame_ms"))
    out = {}
    for k, a in acc.items():
        rate = a["samples"] / a["s"] / a["threads"] / 1e6 if a["s"] > 0 else math.nan
        out[k] = (rate, a["shaded"], statistics.median(a["ms"]), max(a["ms"]) / min(a["ms"]))
    return out


def machine_roofline(results):
    """The machine's in-cache limit printed by ../shared/tools/roofline/run.sh in the same run
    (machine-roofline.txt): {(shaded, variant): Msamples/s/core}, variant "scalar" or "avx512"."""
    out = {}
    path = os.path.join(results, "machine-roofline.txt")
    if not os.path.exists(path):
        return out
    for line in open(path):
        # e.g. "shade=1 avx512 x16: 72.8 Msamples/s/core (chk 201.743)"
        parts = line.split()
        if len(parts) >= 4 and parts[0].startswith("shade=") and parts[-3] == "Msamples/s/core":
            variant = "avx512" if parts[1].startswith("avx512") else parts[1].rstrip(":")
            out[(parts[0] == "shade=1", variant)] = float(parts[-4])
    return out


def roofline_of(preset, shaded):
    if preset == "mip":
        return "mip"
    return "xray" if shaded else "xray-unshaded"
