#pragma once
// The GUI's RecordingSource (ui/session/recording_source.h): a recording or a simulation CSV
// read with recording_file.h and turned into telemetry samples for the replay.
#include "session/recording_source.h"

namespace cranelab::recording {

class FileRecordingSource final : public ui::RecordingSource {
 public:
  bool open(const std::string& csv_path, ui::ReplayRun* out, std::string* error) override;
};

}  // namespace cranelab::recording
