#pragma once
// QPainter's text needs a QGuiApplication; batch tools have none. ensureOffscreenGui() makes one
// on the offscreen platform (unless QT_QPA_PLATFORM says otherwise) the first time it is needed
// and keeps it for the process, since tearing Qt down during static destruction is not safe.
// Call from the main thread before painting. No-op when an application already exists.

namespace kicklab::render {

void ensureOffscreenGui();

}  // namespace kicklab::render
