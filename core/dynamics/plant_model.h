#pragma once
// The crane's rigid-body dynamics  M(q) q'' + C(q, q') + G(q) + F(q') = u,
// q = [x, theta, alpha, beta], u = [F_x, F_theta, 0, 0].
// A PlantModel gives M, C and G; friction F is separate (friction.h) because the
// controllers' nominal model never contains it (paper, Section 4.1).
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string_view>

#include "dynamics/crane_parameters.h"
#include "dynamics/types.h"

namespace cranelab {

enum class ModelKind { kPaper, kLagrange };

/// sin and cos of the swing angles alpha and beta. M, C and G all use them; terms()
/// evaluates them once per state (libm's sin and cos were a fifth of a simulation step).
struct SwingTrig {
  double sa, ca, sb, cb;
};

/// cos(2 alpha) and cos(2 beta), which the paper's m11 is printed with.
struct DoubleAngleCos {
  double c2a, c2b;
};

namespace detail {
/// A one-entry memo of a function of the swing angles, per thread, keyed on the angles'
/// bits (not on ==: sin(-0) is -0, and a NaN must not match itself). One state is evaluated
/// several times in a step: by the controller's nominal model at the measured state, then
/// by the plant's stick-slip check (and the free step's first stage) at the same state, so
/// the memo returns the very values the libm calls would, without making them again.
/// Inline (with swingTrig, doubleAngleCos): a simulation step asks eight times, and the
/// call and the copy of a result through memory cost as much as a hit's test.
template <typename Value, typename Compute>
[[gnu::always_inline]] inline Value memoised(const Vec4& q, const Compute& compute) {
  struct Memo {
    bool valid = false;
    std::uint64_t alpha = 0, beta = 0;
    Value value{};
  };
  thread_local Memo memo;
  const auto alpha = std::bit_cast<std::uint64_t>(q[kAlpha]);
  const auto beta = std::bit_cast<std::uint64_t>(q[kBeta]);
  if (memo.valid && memo.alpha == alpha && memo.beta == beta) return memo.value;
  const Value value = compute(q[kAlpha], q[kBeta]);
  memo = {true, alpha, beta, value};
  return value;
}
}  // namespace detail

namespace detail {
/// Below this |angle|, sin(angle) is angle and cos(angle) is 1 exactly: |sin x - x| <= |x|^3/6
/// and 1 - cos x <= x^2/2 are below half an ulp of x and of 1, so these are the correctly
/// rounded values, and glibc's sin, cos and sincos return them as they are (their first
/// test, |x| < 2^-27; tests/core/rigid_body_terms_test.cpp compares the bits). A crane at
/// rest swings below 1e-8 rad for most of a long run: no libm call for that angle then.
inline constexpr double kTinyAngle = 0x1p-27;

[[gnu::always_inline]] inline void sinCos(double x, double* s, double* c) {
  if (std::abs(x) < kTinyAngle) {  // false for a NaN, which goes to libm
    *s = x;
    *c = 1.0;
    return;
  }
  // GCC turns the pair into one sincos call; glibc's sincos gives the same bits as its sin
  // and cos (checked in tests/core/rigid_body_terms_test.cpp).
  *s = std::sin(x);
  *c = std::cos(x);
}

[[gnu::always_inline]] inline double cosOf(double x) {
  return std::abs(x) < kTinyAngle ? 1.0 : std::cos(x);
}
}  // namespace detail

inline SwingTrig swingTrig(const Vec4& q) {
  return detail::memoised<SwingTrig>(q, [](double a, double b) {
    SwingTrig t;
    detail::sinCos(a, &t.sa, &t.ca);
    detail::sinCos(b, &t.sb, &t.cb);
    return t;
  });
}

inline DoubleAngleCos doubleAngleCos(const Vec4& q) {
  return detail::memoised<DoubleAngleCos>(q, [](double a, double b) {
    return DoubleAngleCos{detail::cosOf(2.0 * a), detail::cosOf(2.0 * b)};
  });
}

/// M(q), C(q, q') and G(q) at one state.
struct RigidBodyTerms {
  Mat4 M;
  Vec4 C;
  Vec4 G;
};

/// The swing rows (alpha, beta) of M, C and G. When both actuated axes are held at rest
/// their rows of M q'' = rhs are replaced by q''_x = q''_theta = 0 (stiction.h), so q''
/// needs only these rows: what a crane standing still costs per evaluation.
struct SwingRows {
  Eigen::Matrix<double, 2, 4> M;
  Vec2 C;
  Vec2 G;
};

/// Parses "paper" / "lagrange"; returns false on anything else.
bool parseModelKind(std::string_view text, ModelKind* out);
std::string_view modelKindName(ModelKind kind);

class PlantModel {
 public:
  explicit PlantModel(const CraneParameters& params) : params_(params) {}
  virtual ~PlantModel() = default;
  PlantModel(const PlantModel&) = delete;
  PlantModel& operator=(const PlantModel&) = delete;

  /// Inertia matrix M(q). Symmetric for the Lagrange model only.
  virtual Mat4 massMatrix(const Vec4& q) const = 0;
  /// Coriolis and centripetal vector C(q, q').
  virtual Vec4 coriolis(const Vec4& q, const Vec4& qd) const = 0;
  /// Gravity vector G(q) = dV/dq.
  Vec4 gravity(const Vec4& q) const { return gravity(swingTrig(q)); }
  /// M, C and G from one evaluation of the swing angles' sin and cos: what one evaluation
  /// of the dynamics needs (forwardDynamics, reduceDynamics). Bit for bit the values of
  /// massMatrix(), coriolis() and gravity(): the same expressions on the same sin and cos
  /// (tests/core/rigid_body_terms_test.cpp), so a simulation's output does not change.
  virtual RigidBodyTerms terms(const Vec4& q, const Vec4& qd) const = 0;
  /// Rows alpha and beta of terms(), bit for bit (tests/core/rigid_body_terms_test.cpp).
  /// The default takes them from terms(); a model overrides it to skip the other rows.
  virtual SwingRows swingRows(const Vec4& q, const Vec4& qd) const;
  /// Potential energy V(q) = -m2 g L cos(alpha) cos(beta).
  double potentialEnergy(const Vec4& q) const;
  virtual ModelKind kind() const = 0;

  const CraneParameters& parameters() const { return params_; }

 protected:
  Vec4 gravity(const SwingTrig& t) const {
    const double mgl = params_.payload_mass_kg * params_.gravity_m_per_s2 * params_.cable_length_m;
    Vec4 g = Vec4::Zero();
    g[kAlpha] = mgl * t.cb * t.sa;  // Appendix 1, g1
    g[kBeta] = mgl * t.ca * t.sb;   // Appendix 1, g2
    return g;
  }

 private:
  CraneParameters params_;
};

std::unique_ptr<PlantModel> makePlantModel(ModelKind kind, const CraneParameters& params);

}  // namespace cranelab
