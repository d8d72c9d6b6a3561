#pragma once
// The app tests' half of the watchdog (tests/support/watchdog.h): what dialog is open, told to
// the watchdog as the test's state, and a modal dialog nobody answers is failed and closed.

#include <chrono>

namespace kicklab::app::test {

/// Starts a timer on the GUI thread (needs the QApplication): every 100 ms the open modal
/// dialog, if any, is given to kicklab::test::setWaitingOn ("open dialog: QFileDialog 'Export
/// report' for 3 s"); a modal dialog other than a QProgressDialog that stays open longer than
/// the bound (KICKLAB_TEST_DIALOG_BOUND_S seconds if set, a positive integer; else
/// `defaultBound`) is a test failure naming it, and is then rejected so the test goes on.
void watchDialogs(std::chrono::seconds defaultBound);

}  // namespace kicklab::app::test
