// gtest main with a QCoreApplication: the serial backend's port thread uses Qt's
// event machinery, which expects an application object to exist.
#include <gtest/gtest.h>

#include <QCoreApplication>

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
