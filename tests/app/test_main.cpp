// The app tests need one QApplication for the whole binary (offscreen unless told otherwise).
// Settings start empty in a folder of this process's own (XDG_CONFIG_HOME), so what another
// test binary or an earlier run left (a recent database, a media folder) cannot change a test.
#include <gtest/gtest.h>

#include <QApplication>
#include <QTemporaryDir>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QTemporaryDir config;
  if (!config.isValid()) return 1;
  qputenv("XDG_CONFIG_HOME", config.path().toUtf8());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("KickLabTest");
  QApplication::setApplicationName("kicklab-test");
  return RUN_ALL_TESTS();
}
