#pragma once
// The reference every controller follows, made from a move: from where the axes are
// to a target, as a step (the paper's set-point) or a jerk-limited S-curve, optionally
// input-shaped (ZV, ZVD, EI) with the pendulum's swing frequency and damping.
//
// A shaped step is a staircase: sum_i A_i step(t - t_i). Its derivatives are impulses,
// which a Reference cannot hold, so its velocity and acceleration are reported as 0
// (between the stairs they are 0). Shape an S-curve to get a smooth shaped reference.
//
// A value type of fixed size: plan() and at() never allocate, so the live loop can
// plan a new move when the target changes, inside the 1 kHz thread.
#include <array>
#include <string_view>

#include "control/reference.h"
#include "dynamics/crane_parameters.h"
#include "trajectory/input_shaper.h"
#include "trajectory/scurve_profile.h"

namespace cranelab {

enum class TrajectoryKind { kStep, kSCurve };

bool parseTrajectoryKind(std::string_view text, TrajectoryKind* out);
std::string_view trajectoryKindName(TrajectoryKind kind);
bool parseShaperKind(std::string_view text, ShaperKind* out);
std::string_view shaperKindName(ShaperKind kind);

struct SCurveLimits {
  Vec2 max_velocity{0.1, 0.2};      ///< [m/s, rad/s]
  Vec2 max_acceleration{0.2, 0.4};  ///< [m/s^2, rad/s^2]
  Vec2 max_jerk{1.0, 2.0};          ///< [m/s^3, rad/s^3]

  AxisLimits axis(int i) const { return {max_velocity[i], max_acceleration[i], max_jerk[i]}; }
};

/// The swing mode from the parameters: the linearised swing rows of both models,
/// (m2 L^2 + J2) alpha'' + B_alpha alpha' + m2 g L alpha = -m2 L x'' (and likewise beta,
/// driven by x theta''), a physical pendulum of frequency sqrt(m2 g L / (m2 L^2 + J2)),
/// which is sqrt(g/L) only when J2 = 0 (docs/control.md). Damping from B_alpha.
ShaperModel shaperModelFor(const CraneParameters& p);

struct TrajectoryConfig {
  TrajectoryKind kind = TrajectoryKind::kStep;
  SCurveLimits limits;
  ShaperKind shaper = ShaperKind::kNone;
  ShaperModel swing;
  /// S-curve only: slow the faster axis down so both arrive at the same time (the
  /// payload then travels one move, not two overlapping ones, and settles once).
  bool synchronize = true;
};

/// Empty when usable, else the field and the expected form.
std::string_view validateTrajectoryConfig(const TrajectoryConfig& c);

class ReferenceGenerator {
 public:
  /// `config` must pass validateTrajectoryConfig.
  explicit ReferenceGenerator(const TrajectoryConfig& config = {});

  /// A new move from `from` at time t0 to `to` (every axis starts at rest).
  void plan(double t0, const Vec2& from, const Vec2& to);
  /// The reference at time t (before t0: at rest at `from`; after the end: at `to`).
  /// Inline for the paper's set-point (an unshaped step), which a step evaluates five times.
  Reference at(double t) const {
    if (plain_step_) return Reference::hold(t - t0_ >= 0.0 ? to_ : from_);
    return trajectoryAt(t);
  }
  const Vec2& target() const { return to_; }
  /// When the reference has reached the target and stays there.
  double endTime() const;
  const TrajectoryConfig& config() const { return config_; }
  const InputShaper& shaper() const { return shaper_; }

 private:
  /// at() for an S-curve or a shaped reference.
  Reference trajectoryAt(double t) const;
  /// The unshaped trajectory at time tau after t0.
  Reference unshapedAt(double tau) const;
  /// How long the unshaped trajectory lasts (0 for a step).
  double unshapedDuration() const;

  TrajectoryConfig config_;
  InputShaper shaper_;
  std::array<SCurveProfile, 2> axes_{};  // S-curve per axis (unused for a step)
  bool plain_step_ = true;               ///< a step without shaping: at() is unshapedAt(t - t0)
  double t0_ = 0.0;
  Vec2 from_ = Vec2::Zero();
  Vec2 to_ = Vec2::Zero();
};

}  // namespace cranelab
