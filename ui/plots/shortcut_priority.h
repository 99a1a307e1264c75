#pragma once
// Lets an action's shortcut win over a focused text or number field. Such a field claims
// some keys for itself (Ctrl+A: select all) with a QEvent::ShortcutOverride, which Qt
// sends to the focus widget before it looks at any shortcut, whatever the shortcut's
// context: so an application-wide context alone does not help. This filter refuses that
// claim for the action's own key sequence, and only while the focus is in a window the
// action belongs to, so other windows and dialogs keep their Ctrl+A.
#include <QObject>

class QAction;

namespace cranelab::ui {

class ShortcutPriority final : public QObject {
 public:
  /// Installs itself on the application; removed when `action` (its parent) is deleted.
  explicit ShortcutPriority(QAction* action);
  ~ShortcutPriority() override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QAction* action_;
};

}  // namespace cranelab::ui
