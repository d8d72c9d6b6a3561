// The executables' command lines: `kicklab` offers what a user needs and no test or benchmark
// hook (issue 15); `kicklab-scripted` has the hooks on top of the same options.

#include <gtest/gtest.h>

#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <vector>

namespace kicklab::app {
namespace {

QString helpOf(const QString& exe) {
  QProcess p;
  auto env = QProcessEnvironment::systemEnvironment();
  env.insert("QT_QPA_PLATFORM", "offscreen");
  p.setProcessEnvironment(env);
  p.start(exe, {"--help"});
  EXPECT_TRUE(p.waitForFinished(30000));
  EXPECT_EQ(p.exitCode(), 0);
  return QString::fromUtf8(p.readAllStandardOutput());
}

TEST(CommandLine, TheAppHasNoTestOrBenchmarkHooks) {
  const QString help = helpOf(KICKLAB_APP_EXE);
  for (const char* option : {"--annotator", "--scheme", "--preset", "--event", "--media"})
    EXPECT_TRUE(help.contains(option)) << option << "\n" << help.toStdString();
  for (const char* hook : {"--test-hotkey", "--bench-jumps", "--bench-playback", "--screenshot"})
    EXPECT_FALSE(help.contains(hook)) << hook << "\n" << help.toStdString();
}

TEST(CommandLine, TheScriptedTwinAddsTheHooksToTheSameOptions) {
  const QString help = helpOf(KICKLAB_SCRIPTED_EXE);
  for (const char* option : {"--annotator", "--scheme", "--preset", "--event", "--test-hotkey",
                             "--bench-jumps", "--bench-playback", "--screenshot"})
    EXPECT_TRUE(help.contains(option)) << option << "\n" << help.toStdString();
}

struct AppRun {
  int exitCode = -1;
  QString err;
};

AppRun runApp(const QStringList& args) {
  QProcess p;
  auto env = QProcessEnvironment::systemEnvironment();
  env.insert("QT_QPA_PLATFORM", "offscreen");
  p.setProcessEnvironment(env);
  p.start(KICKLAB_APP_EXE, args);
  EXPECT_TRUE(p.waitForFinished(30000)) << args.join(' ').toStdString();
  if (p.state() != QProcess::NotRunning) {
    p.kill();
    p.waitForFinished(5000);
  }
  return {p.exitCode(), QString::fromUtf8(p.readAllStandardError())};
}

// Issue 26: the app's command line follows the CLI's rules: usage errors exit 2 with one line
// before any window opens, a database file that does not exist is refused (exit 1) and not
// created.
TEST(CommandLine, UsageErrorsExit2AndAMissingDatabaseIsNotCreated) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString a = dir.filePath("a.db"), b = dir.filePath("b.db");
  struct Case {
    QStringList args;
    int exitCode;
    QString line;
  };
  for (const Case& c : std::vector<Case>{
           {{"--bogus"}, 2, "kicklab: Unknown option 'bogus'."},
           {{a, b}, 2, "kicklab: one database at a time (given: "},
           {{"--preset", "nosuch"}, 2, "kicklab: --preset nosuch: "},
           {{"--event"}, 2, "kicklab: Missing value after '--event'."},
           {{a}, 1, "kicklab: " + a + ": no such database (create it with replay import)"}}) {
    const AppRun r = runApp(c.args);
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args.join(' ').toStdString() << "\n"
                                      << r.err.toStdString();
    EXPECT_TRUE(r.err.startsWith(c.line)) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(a));
    EXPECT_FALSE(QFileInfo::exists(b));
  }
}

}  // namespace
}  // namespace kicklab::app
