#include "plots/shortcut_priority.h"

#include <QAction>
#include <QApplication>
#include <QKeyEvent>
#include <QMenu>
#include <QWidget>

namespace cranelab::ui {

ShortcutPriority::ShortcutPriority(QAction* action) : QObject(action), action_(action) {
  qApp->installEventFilter(this);
}

ShortcutPriority::~ShortcutPriority() {
  qApp->removeEventFilter(this);
}

bool ShortcutPriority::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::ShortcutOverride || !action_->isEnabled()) return false;
  const auto* key = static_cast<QKeyEvent*>(event);
  const QKeySequence pressed(key->keyCombination());
  if (!action_->shortcuts().contains(pressed)) return false;
  const QWidget* focus = QApplication::focusWidget();
  if (!focus) return false;
  for (const QObject* o : action_->associatedObjects()) {
    const auto* w = qobject_cast<const QWidget*>(o);
    // A menu is a window of its own: the window it belongs to is its menu bar's.
    while (qobject_cast<const QMenu*>(w) && w->parentWidget()) w = w->parentWidget();
    if (w && w->window() == focus->window()) {
      event->ignore();  // not overridden: the shortcut map gets the key
      return true;
    }
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace cranelab::ui
