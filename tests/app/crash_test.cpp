// Killing the real kicklab process right after a hotkey leaves the label in the database
// (issue 8). kicklab-scripted's --test-hotkey hook presses the key once everything is loaded and
// prints the event it labeled; the test then sends SIGKILL at once.
#include <gtest/gtest.h>

#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>

#include "demo_fixture.h"
#include "kicklab/db/database.h"

namespace kicklab::app::test {
namespace {

TEST(Crash, SigkillRightAfterAHotkeyKeepsTheLabel) {
  const std::string db = freshDemoCopy("crash");
  QTemporaryDir config;
  QProcess app;
  auto env = QProcessEnvironment::systemEnvironment();
  env.insert("QT_QPA_PLATFORM", "offscreen");
  env.insert("XDG_CONFIG_HOME", config.path());
  app.setProcessEnvironment(env);
  app.start(KICKLAB_SCRIPTED_EXE, {QString::fromStdString(db), "--annotator", "killtest",
                                   "--test-hotkey", "W", "--event", "1"});
  ASSERT_TRUE(app.waitForStarted(10000));
  QByteArray out;
  while (!out.contains('\n') && app.waitForReadyRead(30000)) out += app.readAllStandardOutput();
  app.kill();  // SIGKILL
  app.waitForFinished(10000);
  const QString line = QString::fromUtf8(out).trimmed();
  ASSERT_TRUE(line.startsWith("hotkey W stored event "))
      << line.toStdString() << " / " << app.readAllStandardError().toStdString();
  const std::int64_t eventId = line.section(' ', 4, 4).toLongLong();
  auto reopened = db::Database::open(db);
  ASSERT_TRUE(reopened.ok()) << reopened.error();
  auto a = reopened->annotation(eventId, "killtest");
  ASSERT_TRUE(a.ok() && a->has_value());
  EXPECT_EQ((*a)->labels, std::vector<std::string>{"nokick"});
  EXPECT_TRUE(reopened->integrityCheck().ok());
}

}  // namespace
}  // namespace kicklab::app::test
