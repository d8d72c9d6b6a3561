// The executables' command lines: `kicklab` offers what a user needs and no test or benchmark
// hook (issue 15); `kicklab-scripted` has the hooks on top of the same options.

#include <gtest/gtest.h>

#include <QProcess>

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

}  // namespace
}  // namespace kicklab::app
