#include "runtime/loop_status.h"

namespace cranelab {

const char* loopStateName(LoopState state) {
  switch (state) {
    case LoopState::kIdle:
      return "idle";
    case LoopState::kRunning:
      return "running";
    case LoopState::kStopping:
      return "stopping";
    case LoopState::kEstopped:
      return "estopped";
    case LoopState::kFault:
      return "fault";
  }
  return "unknown";
}

}  // namespace cranelab
