<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- The MIME type of Tessera's session files (app/gui/SessionFile.cpp): JSON, named *.tessera-session.
     Installed in share/mime/packages; the desktop entry (tessera.desktop) opens it. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-tessera-session">
    <comment>Tessera session</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.tessera-session"/>
  </mime-type>
</mime-info>
