#pragma once
// The main window's options for widget tests: no GL (offscreen platform), no connection at
// start-up, no settings read or written.
#include "main_window.h"

namespace cranelab::ui::test {

inline MainWindowOptions offscreenWindow() {
  MainWindowOptions o;
  o.with_3d_view = false;
  o.connect_simulator = false;
  o.restore_settings = false;
  return o;
}

}  // namespace cranelab::ui::test
