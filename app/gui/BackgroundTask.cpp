// SPDX-License-Identifier: MIT
// runWithProgress: QtConcurrent worker, QProgressDialog polled every 50 ms, local event loop.
#include "app/gui/BackgroundTask.h"

#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QTimer>
#include <QtConcurrent>
#include <atomic>
#include <memory>

#include "core/util/Error.h"

namespace tessera::gui {

TaskResult runWithProgress(QWidget* parent, const QString& label, const std::function<void(const util::Progress&)>& work) {
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  auto fraction = std::make_shared<std::atomic<int>>(0);
  QProgressDialog dialog(label, QObject::tr("Cancel"), 0, 1000, parent);
  dialog.setWindowModality(Qt::WindowModal);
  // Short work shows no dialog (Qt shows it once the estimate passes 300 ms); tests that press Cancel
  // need it at once, whatever the machine's speed.
  dialog.setMinimumDuration(qEnvironmentVariableIsSet("TESSERA_PROGRESS_AT_ONCE") ? 0 : 300);
  dialog.setAutoReset(false);
  dialog.setAutoClose(false);
  QFutureWatcher<TaskResult> watcher;
  QEventLoop loop;
  QObject::connect(&watcher, &QFutureWatcher<TaskResult>::finished, &loop, &QEventLoop::quit);
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    if (dialog.wasCanceled()) cancel->store(true);  // the button, Escape, or cancel() called
    dialog.setValue(fraction->load());
  });
  poll.start(50);
  watcher.setFuture(QtConcurrent::run([work, cancel, fraction]() {
    TaskResult r;
    try {
      work([cancel, fraction](double f) {
        fraction->store(int(std::clamp(f, 0.0, 1.0) * 1000.0));
        return !cancel->load();
      });
      r.ok = true;
    } catch (const util::Error& e) {
      if (cancel->load() || e.reason() == "cancelled")
        r.cancelled = true;
      else
        r.error = QString::fromStdString(e.what());
    } catch (const std::bad_alloc&) {
      r.error = QObject::tr("not enough memory");
    } catch (const std::exception& e) {
      r.error = QString::fromStdString(e.what());
    }
    return r;
  }));
  loop.exec();
  poll.stop();
  // A Cancel pressed before the result arrived wins, even when the work finished before it saw it.
  TaskResult r = watcher.result();
  if (r.ok && dialog.wasCanceled()) {
    r.ok = false;
    r.cancelled = true;
  }
  return r;
}

}  // namespace tessera::gui
