#pragma once
// The GUI's preset files: the command line's gains JSON (with "controller" and "epsilon"),
// read and written through app/config, for the tuning panel (which knows no files).
#include "tuning/tuning_panel.h"

namespace cranelab::gui {

/// Load and save of preset files; errors come back as messages naming the file.
ui::PresetIo filePresetIo();

}  // namespace cranelab::gui
