// SPDX-License-Identifier: MIT
#pragma once
// Qt meta-type declarations for the transfer-function types that travel in signals (queued
// connections, QVariant in undo commands, QSignalSpy). The editor and its views register them when
// constructed.
#include <QMetaType>

#include <vector>

#include "app/gui/PresetLibrary.h"
#include "core/transfer/TransferFunction.h"

Q_DECLARE_METATYPE(tessera::transfer::TransferFunction)
Q_DECLARE_METATYPE(tessera::gui::Preset)
Q_DECLARE_METATYPE(std::vector<tessera::transfer::OpacityPoint>)
Q_DECLARE_METATYPE(std::vector<tessera::transfer::ColorPoint>)

namespace tessera::gui {

// Registers the types above (idempotent; the editor's views call it when constructed).
inline void registerTfMetaTypes() {
  qRegisterMetaType<tessera::transfer::TransferFunction>();
  qRegisterMetaType<tessera::gui::Preset>();
  qRegisterMetaType<std::vector<tessera::transfer::OpacityPoint>>();
  qRegisterMetaType<std::vector<tessera::transfer::ColorPoint>>();
}

}  // namespace tessera::gui
