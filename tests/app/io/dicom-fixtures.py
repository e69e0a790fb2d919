#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Damaged and unusual DICOM files for the loader's tests (issue 16's classes), written with pydicom from
# the shared test files at build time: dicom-fixtures.py SHARED_DATA_DIR OUT_DIR. Each file is one class
# of input the loader must refuse with a clear message or load as documented (docs/loaders.md); none
# may end the process that loads it.
import os
import sys

import pydicom
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.sequence import Sequence
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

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



# A Philips-style file set: DICOMDIR -> S1/DIRFILE -> S1/S2/DIRFILE -> three CT slices, every File ID
# relative to the file-set root; the innermost directory file also lists a fourth slice that is absent.
def directory_file(path, file_ids):
    ds = Dataset()
    ds.FileSetID = "TESSERA"
    ds.OffsetOfTheFirstDirectoryRecordOfTheRootDirectoryEntity = 0
    ds.OffsetOfTheLastDirectoryRecordOfTheRootDirectoryEntity = 0
    ds.FileSetConsistencyFlag = 0
    records = []
    for record_type, file_id in file_ids:
        r = Dataset()
        r.OffsetOfTheNextDirectoryRecord = 0
        r.RecordInUseFlag = 0xFFFF
        r.OffsetOfReferencedLowerLevelDirectoryEntity = 0
        r.DirectoryRecordType = record_type
        r.ReferencedFileID = file_id
        records.append(r)
    ds.DirectoryRecordSequence = Sequence(records)
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = "1.2.840.10008.1.3.10"
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds.file_meta = meta
    ds.is_little_endian = True
    ds.is_implicit_VR = False
    os.makedirs(os.path.dirname(path), exist_ok=True)
    ds.save_as(path, write_like_original=False)


fileset = os.path.join(out, "philips-fileset")
series_uid = generate_uid()
for k in range(3):
    d = read("CT_small.dcm")
    d.SeriesInstanceUID = series_uid
    d.SOPInstanceUID = generate_uid()
    d.file_meta.MediaStorageSOPInstanceUID = d.SOPInstanceUID
    x, y, z = (float(v) for v in d.ImagePositionPatient)
    d.ImagePositionPatient = [x, y, z + 2.5 * k]
    d.InstanceNumber = k + 1
    os.makedirs(os.path.join(fileset, "S1", "S2"), exist_ok=True)
    save(d, os.path.join("philips-fileset", "S1", "S2", "I%d" % (k + 1)))
directory_file(os.path.join(fileset, "DICOMDIR"), [("PRIVATE", ["S1", "DIRFILE"])])
directory_file(os.path.join(fileset, "S1", "DIRFILE"), [("PRIVATE", ["S1", "S2", "DIRFILE"])])
directory_file(os.path.join(fileset, "S1", "S2", "DIRFILE"),
               [("IMAGE", ["S1", "S2", "I%d" % (k + 1)]) for k in range(4)])

# A folder of three patients (a series each, two without a description, one patient with two studies),
# and an RT Plan beside them (not a volume): what the series chooser must keep apart.
patients = os.path.join(out, "three-patients")
for p, (name, pid, birth, studies) in enumerate([
        ("DOE^JANE", "P-0001", "19610203", [("20240105", "101500", "CT ABDOMEN", "3.0 B30f")]),
        ("ROE^RICHARD", "P-0002", "19700912", [("20240105", "113000", "", "1.0 B70f"),
                                               ("20240618", "090000", "CT FOLLOW-UP", "1.0 B70f")]),
        ("POE^EDGAR", "P-0003", "19490119", [("20240106", "080000", "", "")])]):
    for st, (date, time, description, kernel) in enumerate(studies):
        study_uid, series_uid = generate_uid(), generate_uid()
        for k in range(3):
            d = read("CT_small.dcm")
            d.PatientName, d.PatientID, d.PatientBirthDate = name, pid, birth
            d.StudyInstanceUID, d.SeriesInstanceUID = study_uid, series_uid
            d.StudyDate = d.SeriesDate = date
            d.StudyTime, d.SeriesTime = time, time
            d.SeriesNumber = st + 2
            if description:
                d.SeriesDescription = description
            elif "SeriesDescription" in d:
                del d.SeriesDescription
            if kernel:
                d.ConvolutionKernel = kernel
            d.SOPInstanceUID = generate_uid()
            d.file_meta.MediaStorageSOPInstanceUID = d.SOPInstanceUID
            x, y, z = (float(v) for v in d.ImagePositionPatient)
            d.ImagePositionPatient = [x, y, z + 2.0 * k]
            folder = os.path.join(patients, "p%d" % p, "s%d" % st)
            os.makedirs(folder, exist_ok=True)
            save(d, os.path.join("three-patients", "p%d" % p, "s%d" % st, "im%d.dcm" % k))
plan = read("rtplan.dcm")
save(plan, os.path.join("three-patients", "rtplan.dcm"))

# Scene files that name the fixtures, for tessera-render's end-to-end tests (app/cli/CMakeLists.txt).
for name in ("abort-rtdose-no-number-of-frames", "j2k-signed-codestream-unsigned-header"):
    with open(os.path.join(out, name + ".json"), "w") as scene:
        scene.write('{"volume": {"path": "%s.dcm"}, "transfer": {"opacity": [[-1000, 0.0], [300, 0.0], [400, 0.6]]},'
                    ' "image": {"width": 64, "height": 64}}\n' % name)
print("wrote the DICOM fixtures to", out)
