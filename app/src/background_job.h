#pragma once
// Long work (import, replay) off the GUI thread with a progress dialog. `work` runs on its own
// thread and must only touch what it owns (e.g. its own db::Database: one per thread); it
// reports progress through the callback it is given, which may be called from that thread.
// `done` runs on the GUI thread with the outcome. Exceptions never leave the worker: any that
// escapes `work` is turned into an error line.

#include <QString>
#include <functional>
#include <string>

#include "kicklab/core/result.h"

class QWidget;

namespace kicklab::app {

using JobProgress = std::function<void(int done, int total, const std::string& line)>;
using JobWork = std::function<core::Result<std::string>(const JobProgress& progress)>;

void runInBackground(QWidget* parent, const QString& title, JobWork work,
                     std::function<void(bool ok, const QString& text)> done);

}  // namespace kicklab::app
