<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- AppStream metadata (share/metainfo): what software centres show for Tessera. -->
<component type="desktop-application">
  <id>org.tessera.Tessera</id>
  <metadata_license>MIT</metadata_license>
  <project_license>MIT</project_license>
  <name>Tessera</name>
  <summary>Direct volume rendering of CT and MR scans</summary>
  <description>
    <p>
      Tessera renders CT and MR volumes by direct volume rendering with its own bricked CPU raycaster,
      which gives the same image with every acceleration on or off. It opens DICOM folders and files,
      NRRD, NIfTI and MetaImage volumes.
    </p>
    <ul>
      <li>A 3D view beside axial, coronal and sagittal slice views in patient space</li>
      <li>A transfer-function editor over the histogram, with presets for bone, skin, soft tissue and more</li>
      <li>Cropping, parallel and perspective cameras, and standard views</li>
      <li>Sessions that are saved atomically and autosaved</li>
      <li>Export to PNG, 16-bit TIFF or EXR, with the scene embedded in the file</li>
    </ul>
    <p>
      The package also holds tessera-render, which renders scene files without a window, the benchmark
      program tessera-bench, and Tessera's VTK module for other VTK programs.
    </p>
  </description>
  <launchable type="desktop-id">tessera.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
    <category>DataVisualization</category>
  </categories>
  <keywords>
    <keyword>CT</keyword>
    <keyword>MRI</keyword>
    <keyword>DICOM</keyword>
    <keyword>volume rendering</keyword>
  </keywords>
  <provides>
    <binary>tessera</binary>
    <binary>tessera-render</binary>
    <binary>tessera-bench</binary>
    <mediatype>application/x-tessera-session</mediatype>
  </provides>
  <developer_name>The Tessera developers</developer_name>
  <content_rating type="oars-1.1"/>
</component>
