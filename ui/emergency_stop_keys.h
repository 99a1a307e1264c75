#pragma once
// The emergency-stop keys, as an application-wide event filter: Esc anywhere, even in a
// modal dialog (a preset file dialog must not block the e-stop), and Space unless a
// free-text field (a file name, a port path) has the focus (there Space types). The key still
// reaches its widget, except Space, which would otherwise also press the focused button.
#include <QObject>

namespace cranelab::ui {

class EmergencyStopKeys : public QObject {
  Q_OBJECT
 public:
  explicit EmergencyStopKeys(QObject* parent = nullptr);
  ~EmergencyStopKeys() override;

 signals:
  void triggered();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  unsigned long last_timestamp_ =
      0;  ///< one key press passes the filter once per widget it propagates to
};

}  // namespace cranelab::ui
