#include "trajectory/reference_generator.h"

#include <algorithm>
#include <cmath>

namespace cranelab {

bool parseTrajectoryKind(std::string_view text, TrajectoryKind* out) {
  if (text == "step")
    *out = TrajectoryKind::kStep;
  else if (text == "scurve")
    *out = TrajectoryKind::kSCurve;
  else
    return false;
  return true;
}

std::string_view trajectoryKindName(TrajectoryKind kind) {
  return kind == TrajectoryKind::kSCurve ? "scurve" : "step";
}

bool parseShaperKind(std::string_view text, ShaperKind* out) {
  if (text == "none")
    *out = ShaperKind::kNone;
  else if (text == "zv")
    *out = ShaperKind::kZv;
  else if (text == "zvd")
    *out = ShaperKind::kZvd;
  else if (text == "ei")
    *out = ShaperKind::kEi;
  else
    return false;
  return true;
}

std::string_view shaperKindName(ShaperKind kind) {
  switch (kind) {
    case ShaperKind::kZv:
      return "zv";
    case ShaperKind::kZvd:
      return "zvd";
    case ShaperKind::kEi:
      return "ei";
    case ShaperKind::kNone:
      break;
  }
  return "none";
}

ShaperModel shaperModelFor(const CraneParameters& p) {
  // The swing row about rest: inertia m2 L^2 + J2 about the pivot, gravity stiffness
  // m2 g L. J2 is part of the model's m33 = m44, so the swing the controllers see is the
  // physical pendulum's, 11 % below sqrt(g/L) with the paper's J2 = 0.02 kg m^2: a ZV
  // shaper tuned to sqrt(g/L) would leave about 16 % of the swing.
  const double L = p.cable_length_m;
  const double inertia = p.payload_mass_kg * L * L + p.payload_inertia_kgm2;
  const double stiffness = p.payload_mass_kg * p.gravity_m_per_s2 * L;
  ShaperModel m;
  m.frequency_rad_s = std::sqrt(stiffness / inertia);
  m.damping_ratio = p.viscous_alpha_Nms_per_rad / (2.0 * std::sqrt(stiffness * inertia));
  return m;
}

namespace {

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

/// The first limit that is not a finite number > 0, named with its axis and unit.
std::string_view validateLimits(const SCurveLimits& l) {
  if (!positive(l.max_velocity[0]))
    return "trajectory.limits.max_velocity[x]: expected a finite number > 0 (m/s)";
  if (!positive(l.max_velocity[1]))
    return "trajectory.limits.max_velocity[theta]: expected a finite number > 0 (rad/s)";
  if (!positive(l.max_acceleration[0]))
    return "trajectory.limits.max_acceleration[x]: expected a finite number > 0 (m/s^2)";
  if (!positive(l.max_acceleration[1]))
    return "trajectory.limits.max_acceleration[theta]: expected a finite number > 0 (rad/s^2)";
  if (!positive(l.max_jerk[0]))
    return "trajectory.limits.max_jerk[x]: expected a finite number > 0 (m/s^3)";
  if (!positive(l.max_jerk[1]))
    return "trajectory.limits.max_jerk[theta]: expected a finite number > 0 (rad/s^3)";
  return {};
}

std::string_view validateSwing(const ShaperModel& m) {
  if (!positive(m.frequency_rad_s))
    return "trajectory.swing.frequency_rad_s: expected a finite number > 0 (rad/s)";
  if (!(m.damping_ratio >= 0.0 && m.damping_ratio < 1.0))
    return "trajectory.swing.damping_ratio: expected a number in [0, 1)";
  return {};
}

}  // namespace

std::string_view validateTrajectoryConfig(const TrajectoryConfig& c) {
  // Every field is checked, used or not, so a bad file fails when it is read and not
  // when the operator later switches to the S-curve or a shaper.
  if (c.kind != TrajectoryKind::kStep && c.kind != TrajectoryKind::kSCurve)
    return "trajectory.kind: expected step or scurve";
  switch (c.shaper) {
    case ShaperKind::kNone:
    case ShaperKind::kZv:
    case ShaperKind::kZvd:
    case ShaperKind::kEi:
      break;
    default:
      return "trajectory.shaper: expected none, zv, zvd or ei";
  }
  if (const std::string_view e = validateLimits(c.limits); !e.empty()) return e;
  return validateSwing(c.swing);
}

ReferenceGenerator::ReferenceGenerator(const TrajectoryConfig& config)
    : config_(config),
      shaper_(InputShaper::design(config.shaper, config.swing)),
      plain_step_(config.kind == TrajectoryKind::kStep && shaper_.size() == 1) {}

void ReferenceGenerator::plan(double t0, const Vec2& from, const Vec2& to) {
  t0_ = t0;
  from_ = from;
  to_ = to;
  axes_ = {};
  if (config_.kind != TrajectoryKind::kSCurve) return;
  for (int i = 0; i < 2; ++i)
    axes_[i] = SCurveProfile::plan(to[i] - from[i], config_.limits.axis(i));
  if (!config_.synchronize) return;
  const double duration = std::max(axes_[0].duration(), axes_[1].duration());
  for (int i = 0; i < 2; ++i)
    axes_[i] = SCurveProfile::planWithDuration(to[i] - from[i], config_.limits.axis(i), duration);
}

Reference ReferenceGenerator::unshapedAt(double tau) const {
  if (config_.kind == TrajectoryKind::kStep) return Reference::hold(tau >= 0.0 ? to_ : from_);
  Reference r;
  for (int i = 0; i < 2; ++i) {
    const AxisSample s = axes_[i].at(tau);
    // The end is `to` itself, not from + (to - from), so a held target is exact.
    r.position[i] = tau >= axes_[i].duration() ? to_[i] : from_[i] + s.position;
    r.velocity[i] = s.velocity;
    r.acceleration[i] = s.acceleration;
  }
  return r;
}

Reference ReferenceGenerator::trajectoryAt(double t) const {
  const double tau = t - t0_;
  if (shaper_.size() == 1) return unshapedAt(tau);
  // Past the last impulse every term holds the target: return it exactly, not a sum that
  // misses it by rounding.
  if (tau >= shaper_.duration() + unshapedDuration()) return Reference::hold(to_);
  // Positions summed as displacements from `from`: until the move starts every term is
  // exactly zero, so the reference holds `from` exactly too.
  Reference r = Reference::hold(from_);
  for (int i = 0; i < shaper_.size(); ++i) {
    const Reference part = unshapedAt(tau - shaper_[i].time_s);
    r.position += shaper_[i].amplitude * (part.position - from_);
    r.velocity += shaper_[i].amplitude * part.velocity;
    r.acceleration += shaper_[i].amplitude * part.acceleration;
  }
  return r;
}

double ReferenceGenerator::unshapedDuration() const {
  return std::max(axes_[0].duration(), axes_[1].duration());
}

double ReferenceGenerator::endTime() const {
  return t0_ + unshapedDuration() + shaper_.duration();
}

}  // namespace cranelab
