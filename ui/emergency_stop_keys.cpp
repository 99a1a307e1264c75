#include "emergency_stop_keys.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

namespace cranelab::ui {
namespace {
/// A free-text field (a file name, a port path) has the focus: there Space types. Number
/// fields never need a space, so in them Space is the e-stop too.
bool textEntryHasFocus() {
  QWidget* w = QApplication::focusWidget();
  if (!w) return false;
  if (qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QAbstractSpinBox*>(w->parentWidget()))
    return false;
  if (auto* combo = qobject_cast<QComboBox*>(w)) return combo->isEditable();
  return qobject_cast<QLineEdit*>(w) || qobject_cast<QTextEdit*>(w) ||
         qobject_cast<QPlainTextEdit*>(w);
}
}  // namespace

EmergencyStopKeys::EmergencyStopKeys(QObject* parent) : QObject(parent) {
  qApp->installEventFilter(this);
}

EmergencyStopKeys::~EmergencyStopKeys() {
  if (qApp) qApp->removeEventFilter(this);
}

bool EmergencyStopKeys::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::KeyPress) return QObject::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  const bool esc = key->key() == Qt::Key_Escape;
  const bool space =
      key->key() == Qt::Key_Space && key->modifiers() == Qt::NoModifier && !textEntryHasFocus();
  if (!esc && !space) return false;
  // A key press passes the filter once for its window and once per widget it propagates
  // to; act on its first delivery to a widget only: the focus widget, or the window.
  auto* widget = qobject_cast<QWidget*>(watched);
  QWidget* focus = QApplication::focusWidget();
  if (!widget || (focus ? widget != focus : !widget->isWindow())) return false;
  emit triggered();
  return space;  // Space must not also click the focused button; Esc still closes a dialog
}

}  // namespace cranelab::ui
