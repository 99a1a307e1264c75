#pragma once
// An optional provider of true velocities that replaces the state estimator
// ("ideal sensing", e.g. the simulator's ground truth). Called from the loop
// thread once per step, after read(): it must not block or allocate.
#include "dynamics/types.h"

namespace cranelab {

class VelocitySource {
 public:
  virtual ~VelocitySource() = default;
  /// Velocities [x', theta', alpha', beta'] matching the positions just read.
  virtual Vec4 velocities() const = 0;
};

}  // namespace cranelab
