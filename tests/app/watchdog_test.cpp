// Issue 23: no test can hang. The probes of watchdog_probe_test.cpp, run as a child process with
// short bounds, show what a hang or an unanswered dialog costs: seconds, and a line that names
// the test and the dialog.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QProcess>
#include <QProcessEnvironment>
#include <QThread>

namespace kicklab::app::test {
namespace {

struct ProbeRun {
  int exitCode = -1;
  qint64 ms = 0;
  std::string out, err;
};

ProbeRun probe(const QString& test, int testBound, int dialogBound) {
  QProcess p;
  auto env = QProcessEnvironment::systemEnvironment();
  env.insert("KICKLAB_WATCHDOG_PROBE", "1");
  env.insert("KICKLAB_TEST_BOUND_S", QString::number(testBound));
  env.insert("KICKLAB_TEST_DIALOG_BOUND_S", QString::number(dialogBound));
  env.insert("QT_QPA_PLATFORM", "offscreen");
  p.setProcessEnvironment(env);
  QElapsedTimer clock;
  clock.start();
  p.start(KICKLAB_WATCHDOG_PROBE_EXE, {"--gtest_filter=Probe." + test});
  ProbeRun r;
  if (!p.waitForFinished(60000)) {
    p.kill();
    p.waitForFinished();
    ADD_FAILURE() << "the probe was still running after 60 s";
  }
  r.ms = clock.elapsed();
  r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput().toStdString();
  r.err = p.readAllStandardError().toStdString();
  return r;
}

bool sleepChildAlive() {
  QProcess pgrep;
  pgrep.start("pgrep", {"-x", "-f", "sleep 611"});
  pgrep.waitForFinished();
  return pgrep.exitCode() == 0;
}

TEST(Watchdog, AHungTestIsNamedWithItsDialogAndEndsTheBinaryAndItsChildren) {
  const ProbeRun r = probe("HangsWithADialogOpen", 2, 600);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_LT(r.ms, 30000);
  EXPECT_NE(r.err.find("watchdog: Probe.HangsWithADialogOpen still running after "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(" s (bound 2 s; KICKLAB_TEST_BOUND_S); open dialog: QMessageBox 'Probe': "
                       "waiting for an answer for "),
            std::string::npos)
      << r.err;
  QThread::msleep(500);
  EXPECT_FALSE(sleepChildAlive()) << "the hung test's child process outlived it";
}

TEST(Watchdog, AnUnansweredDialogFailsTheTestAndIsClosed) {
  const ProbeRun r = probe("LeavesADialogUnanswered", 60, 1);
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_LT(r.ms, 30000);
  EXPECT_NE(r.out.find("dialog watch: QMessageBox 'Probe': nobody answers this open for "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("[  FAILED  ] Probe.LeavesADialogUnanswered"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace kicklab::app::test
