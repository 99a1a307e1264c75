#pragma once
// Where the loop is connected: the built-in simulator or a serial port (listed, with
// refresh; a path such as the emulator's /dev/pts/N can be typed in). A status light,
// the link's frame counters and the loop's timing statistics.
#include <QWidget>

#include "runtime/hardware_interface.h"
#include "runtime/loop_status.h"

class QComboBox;
class QLabel;
class QPushButton;
class QRadioButton;

namespace cranelab::ui {

class ConnectionPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ConnectionPanel(QWidget* parent = nullptr);
  void showStatus(bool connected, const QString& backend, const LoopStatus& status,
                  const LinkCounters& counters);
  bool serialSelected() const;
  QString serialPath() const;
  void setSerialPath(const QString& path);
  void setSerialSelected(bool serial);

 public slots:
  void refreshPorts();

 signals:
  void connectSimulatorRequested();
  void connectSerialRequested(const QString& path);
  void disconnectRequested();

 private:
  QRadioButton* simulator_;
  QRadioButton* serial_;
  QComboBox* port_;
  QPushButton* connect_;
  QPushButton* disconnect_;
  QLabel* light_;
  QLabel* backend_;
  QLabel* counters_;
  QLabel* timing_;
};

}  // namespace cranelab::ui
