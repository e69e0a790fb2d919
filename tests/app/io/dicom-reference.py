#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""An independent reading of the shared DICOM test data with pydicom (Debian's python3-pydicom), for
tests/app/io/DicomReaderTest.cpp: the geometry (sorted by position along the slice normal) and the
rescaled values at fixed voxels of every case pydicom decodes without extra codecs (native transfer
syntaxes). Usage: dicom-reference.py SHARED_DATA_DIR OUTPUT.json"""
import json
import os
import sys

import numpy as np
import pydicom


def frame_geometry(ds):
    """(positions, row, column, pixel spacing (row, col order as DICOM), slopes, intercepts) per frame."""
    frames = int(getattr(ds, "NumberOfFrames", 1) or 1)
    if "PerFrameFunctionalGroupsSequence" in ds:
        shared = ds.SharedFunctionalGroupsSequence[0] if "SharedFunctionalGroupsSequence" in ds else None

        def get(item, seq, key):
            for src in (item, shared):
                if src is not None and seq in src and key in src[seq][0]:
                    return src[seq][0][key].value
            return None

        items = ds.PerFrameFunctionalGroupsSequence
        pos = [np.array(get(it, "PlanePositionSequence", "ImagePositionPatient"), float) for it in items]
        iop = np.array(get(items[0], "PlaneOrientationSequence", "ImageOrientationPatient"), float)
        ps = get(items[0], "PixelMeasuresSequence", "PixelSpacing")
        slopes = [float(get(it, "PixelValueTransformationSequence", "RescaleSlope") or 1) for it in items]
        inter = [float(get(it, "PixelValueTransformationSequence", "RescaleIntercept") or 0) for it in items]
        return pos, iop[:3], iop[3:], [float(v) for v in ps], slopes, inter
    iop = np.array(ds.ImageOrientationPatient, float)
    ipp = np.array(ds.ImagePositionPatient, float)
    if "GridFrameOffsetVector" in ds:
        normal = np.cross(iop[:3], iop[3:])
        off = [float(v) for v in ds.GridFrameOffsetVector]
        pos = [ipp + normal * (o - off[0]) for o in off]
        scale = float(ds.DoseGridScaling)
        return pos, iop[:3], iop[3:], [float(v) for v in ds.PixelSpacing], [scale] * frames, [0.0] * frames
    slope = float(getattr(ds, "RescaleSlope", 1) or 1)
    inter = float(getattr(ds, "RescaleIntercept", 0) or 0)
    return [ipp], iop[:3], iop[3:], [float(v) for v in ds.PixelSpacing], [slope], [inter]


def read_case(paths):
    slices = []  # (position, row, column, spacing, values)
    for p in paths:
        ds = pydicom.dcmread(p)
        pos, row, col, ps, slopes, inter = frame_geometry(ds)
        arr = ds.pixel_array.astype(np.float64)
        if arr.ndim == 2:
            arr = arr[np.newaxis]
        for k in range(arr.shape[0]):
            slices.append((pos[k], row, col, ps, arr[k] * slopes[k] + inter[k], getattr(ds, "SliceThickness", None)))
    row, col = slices[0][1], slices[0][2]
    normal = np.cross(row, col)
    slices.sort(key=lambda s: float(np.dot(s[0], normal)))
    vol = np.stack([s[4] for s in slices])  # (z, y, x)
    if len(slices) > 1:
        dz = (np.dot(slices[-1][0], normal) - np.dot(slices[0][0], normal)) / (len(slices) - 1)
    else:
        dz = float(slices[0][5])
    ps = slices[0][3]
    nz, ny, nx = vol.shape
    rng = np.random.default_rng(20261213)
    points = [(0, 0, 0), (nx - 1, ny - 1, nz - 1), (nx // 2, ny // 2, nz // 2), (nx // 3, 2 * ny // 3, nz // 4)]
    points += [(int(rng.integers(nx)), int(rng.integers(ny)), int(rng.integers(nz))) for _ in range(28)]
    return {
        "dims": [nx, ny, nz],
        "spacing": [ps[1], ps[0], float(dz)],
        "origin": [float(v) for v in slices[0][0]],
        "row": [float(v) for v in row],
        "column": [float(v) for v in col],
        "min": float(vol.min()),
        "max": float(vol.max()),
        "samples": [[i, j, k, float(vol[k, j, i])] for (i, j, k) in points],
    }


def main():
    data, out = sys.argv[1], sys.argv[2]
    cases = {
        "ct-chest-lidc0314": sorted(os.path.join(data, "ct-chest-lidc0314", f)
                                    for f in os.listdir(os.path.join(data, "ct-chest-lidc0314"))),
    }
    for name in ["CT_small", "MR_small", "693_UNCI", "693_UNCR", "eCT_Supplemental", "rtdose"]:
        cases["dicom-edge/" + name + ".dcm"] = [os.path.join(data, "dicom-edge", name + ".dcm")]
    result = {name: read_case(paths) for name, paths in cases.items()}
    with open(out, "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
