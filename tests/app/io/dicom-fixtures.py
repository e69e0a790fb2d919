#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Damaged and unusual DICOM files for the loader's tests (issue 16's classes), written with pydicom from
# the shared test files at build time: dicom-fixtures.py SHARED_DATA_DIR OUT_DIR. Each file is one class
# of input the loader must refuse with a clear message or load as documented (docs/loaders.md); none
# may end the process that loads it.
import os
import sys

import pydicom
from pydicom.uid import ExplicitVRLittleEndian

shared, out = sys.argv[1], sys.argv[2]
edge = os.path.join(shared, "dicom-edge")
os.makedirs(out, exist_ok=True)


def read(name):
    return pydicom.dcmread(os.path.join(edge, name))


def save(ds, name):
    ds.save_as(os.path.join(out, name), write_like_original=False)


# GDCM 3.0 asserts (SIGABRT) on an RT Dose grid with a Grid Frame Offset Vector but no Number of Frames.
d = read("rtdose.dcm")
del d.NumberOfFrames
save(d, "abort-rtdose-no-number-of-frames.dcm")

# A header that claims a 65535 x 65535 image over 256 bytes of native pixel data.
d = read("CT_small.dcm")
d.Rows = d.Columns = 65535
d.PixelData = bytes(256)
save(d, "huge-header-tiny-pixels.dcm")

# An image without a Pixel Data element.
d = read("CT_small.dcm")
del d.PixelData
save(d, "no-pixel-data.dcm")

# Pixel Spacing 0\0.
d = read("CT_small.dcm")
d.PixelSpacing = [0, 0]
save(d, "zero-pixel-spacing.dcm")

# A JPEG 2000 codestream whose SIZ marker says signed 16-bit inside a file whose Pixel Representation
# says unsigned (the codestream is right: the values are CT numbers around -1000 HU).
d = read("693_J2KR.dcm")
d.PixelRepresentation = 0
save(d, "j2k-signed-codestream-unsigned-header.dcm")

print("wrote", len(os.listdir(out)), "fixtures to", out)

# Scene files that name the fixtures, for tessera-render's end-to-end tests (app/cli/CMakeLists.txt).
for name in ("abort-rtdose-no-number-of-frames", "j2k-signed-codestream-unsigned-header"):
    with open(os.path.join(out, name + ".json"), "w") as scene:
        scene.write('{"volume": {"path": "%s.dcm"}, "transfer": {"opacity": [[-1000, 0.0], [300, 0.0], [400, 0.6]]},'
                    ' "image": {"width": 64, "height": 64}}\n' % name)
