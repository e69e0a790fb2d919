# SPDX-License-Identifier: MIT
# Desktop integration and the Debian package (packaging/README.md). The programs, the presets and the VTK
# module install themselves (app/, tests/bench, plugins/); this adds the desktop entry, the icon, the MIME
# type of session files and the AppStream metadata, and configures CPack: `cpack -G DEB` in the build
# folder writes tessera_<version>_<arch>.deb (scripts/package-check.sh builds and checks it).
install(FILES tessera.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES tessera-session.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES org.tessera.Tessera.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
set(_hicolor ${CMAKE_INSTALL_DATADIR}/icons/hicolor)
install(FILES icons/tessera.svg DESTINATION ${_hicolor}/scalable/apps)
# Session files show the application's icon in file managers.
install(FILES icons/tessera.svg DESTINATION ${_hicolor}/scalable/mimetypes
        RENAME application-x-tessera-session.svg)

# The fixed-size PNGs for menus and panels that do not draw SVG, rendered from the SVG when rsvg-convert
# (Debian: librsvg2-bin) is there; without it the package holds the scalable icon only.
find_program(TESSERA_RSVG_CONVERT rsvg-convert)
if(TESSERA_RSVG_CONVERT)
  set(_pngs)
  foreach(size 16 24 32 48 64 128 256)
    set(_png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/tessera.png)
    add_custom_command(OUTPUT ${_png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}
      COMMAND ${TESSERA_RSVG_CONVERT} -w ${size} -h ${size} -o ${_png} ${CMAKE_CURRENT_SOURCE_DIR}/icons/tessera.svg
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/icons/tessera.svg
      COMMENT "Rendering the ${size}x${size} icon"
      VERBATIM)
    list(APPEND _pngs ${_png})
    install(FILES ${_png} DESTINATION ${_hicolor}/${size}x${size}/apps)
  endforeach()
  add_custom_target(tessera-icons ALL DEPENDS ${_pngs})
else()
  message(STATUS "rsvg-convert not found: the package gets the scalable icon only (install librsvg2-bin)")
endif()

# ---- CPack: one .deb with everything above -------------------------------------------------------------
set(TESSERA_PACKAGE_MAINTAINER "The Tessera developers" CACHE STRING
    "The Maintainer field of the Debian package (name <e-mail>)")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME tessera)
set(CPACK_PACKAGE_VENDOR "Tessera")
set(CPACK_PACKAGE_CONTACT "${TESSERA_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
       "Tessera renders CT and MR volumes by direct volume rendering with its own bricked CPU\n"
       "raycaster. This package holds the Qt application (tessera), the headless renderer\n"
       "(tessera-render), the benchmark program (tessera-bench), the transfer-function presets,\n"
       "and the VTK module Tessera::RenderingTessera (library, headers, CMake package TesseraVTK,\n"
       "Python module tessera_vtk) for other VTK programs.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# Release binaries: the debug information stays in the build folder.
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends: computed by dpkg-shlibdeps from the binaries (Qt, VTK, GDCM, OpenImageIO, ...); it finds our
# own library through the programs' RUNPATH in the staged tree and leaves it out.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# And what no binary links but the programs read: the typeface of text burned into exports.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
# Only what no binary links: building against the VTK module, and its Python module.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libvtk9-dev, python3-vtk9")
include(CPack)
