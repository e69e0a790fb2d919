// SPDX-License-Identifier: MIT
#pragma once
// Long work off the GUI thread: runs `work` on a worker (QtConcurrent) behind a window-modal progress
// dialog with Cancel, keeping the GUI responsive (a local event loop), and returns how it ended. The
// work reports progress in [0, 1] through the callback it is given, whose false return means "stop";
// a util::Error whose reason is "cancelled" (or any error after Cancel) counts as cancelled.
// The dialog appears once the work looks like taking more than 300 ms (at once when the environment
// sets TESSERA_PROGRESS_AT_ONCE, as the GUI tests do).
#include <QString>
#include <functional>

#include "core/util/Progress.h"

class QWidget;

namespace tessera::gui {

struct TaskResult {
  bool ok = false;
  bool cancelled = false;
  QString error;  // the exception's message when neither ok nor cancelled
};

TaskResult runWithProgress(QWidget* parent, const QString& label, const std::function<void(const util::Progress&)>& work);

}  // namespace tessera::gui
