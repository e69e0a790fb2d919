// SPDX-License-Identifier: MIT
#pragma once
// The dark theme for reading rooms: Qt's Fusion style with a dark palette, and a base font large
// enough to read at a distance.
class QApplication;

namespace tessera::gui {

void applyDarkTheme(QApplication& app);

}  // namespace tessera::gui
