#pragma once
// QPainter's text needs a QGuiApplication; batch tools have none. ensureOffscreenGui() makes one
// on the offscreen platform (unless QT_QPA_PLATFORM says otherwise) the first time it is needed
// and keeps it for the process, since tearing Qt down during static destruction is not safe.
// Call from the main thread before painting. No-op when an application already exists.

namespace kicklab::render {

void ensureOffscreenGui();

/// What Qt's text rendering keeps until exit, for LeakSanitizer (not ours to free): fontconfig's
/// cache and the offscreen platform's screen (the same entries as tests/app/lsan.supp). Every
/// program that can draw returns it from its `__lsan_default_suppressions` (this library's and
/// the media loader's, media/src/load.cpp: whichever the linker keeps, the list is this one).
inline constexpr const char* kQtLeakSuppressions =
    "leak:libfontconfig\n"
    "leak:libqoffscreen.so\n"
    "leak:QPlatformScreen::QPlatformScreen\n"
    "leak:QScreen::QScreen\n"
    "leak:QWindowSystemInterface::handleScreenAdded\n"
    "leak:QtSharedPointer::ExternalRefCountData::getAndRef\n"
    "leak:QObject::QObject\n";

}  // namespace kicklab::render
