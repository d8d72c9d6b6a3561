// The app tests need one QApplication for the whole binary (offscreen unless told otherwise).
#include <gtest/gtest.h>

#include <QApplication>
#include <QStandardPaths>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);  // QSettings go to a test location
  QApplication app(argc, argv);
  QApplication::setOrganizationName("KickLabTest");
  QApplication::setApplicationName("kicklab-test");
  return RUN_ALL_TESTS();
}
