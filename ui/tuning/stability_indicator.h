#pragma once
// The stability of the controller set-up as it is set, recomputed on every change (well
// under a millisecond): the verdict from the eigenvalues of the whole closed loop inside
// the boundary layer (plant + controller, K/eps included), whether the sampled loop can
// hold that layer (1 ms, velocity estimator, drive limit), the eq. 35 conditions with both
// sides, the eigenvalues, and a line saying what the analysis does not cover. A failure
// turns the box red with a plain warning; what happens to the set then is the tuning
// panel's business (applied with a warning on the simulator, held back on the crane).
#include <memory>

#include <QStringList>
#include <QWidget>

#include "control/stability.h"

class QLabel;

namespace cranelab::ui {

class StabilityIndicator : public QWidget {
  Q_OBJECT
 public:
  explicit StabilityIndicator(QWidget* parent = nullptr);
  ~StabilityIndicator() override;
  /// The nominal model the analysis uses (default: paper model, built-in parameters).
  void setModel(ModelKind kind, const CraneParameters& params);
  /// How the loop samples and senses (default: 1 kHz, the runtime's estimator, the
  /// encoders of the serial protocol, which the simulator also models).
  void setSampledLoop(const SampledLoopSpec& spec) { spec_ = spec; }
  void analyse(const ControllerConfig& controller, const Vec2& setpoint);
  /// Eq. 35 and the surface dynamics (the paper's analysis).
  const StabilityReport& report() const { return loop_.surface; }
  const LoopReport& loopReport() const { return loop_; }
  /// True when the closed loop is unstable, eq. 35 fails, or the layer cannot be held.
  bool warning() const { return loop_.warning(); }
  QString verdictText() const;
  QString layerText() const;
  QString coverageText() const;

 private:
  /// Why the sampled loop cannot hold the layer, one line each, and the eps that would.
  struct LayerFindings {
    QStringList reasons;
    double needed_epsilon = 0.0;
  };
  LayerFindings layerFindings() const;
  QString periodText() const;
  QString verdictLine() const;
  QString layerHtml() const;
  QString detailsHtml() const;

  std::unique_ptr<PlantModel> model_;
  ModelKind model_kind_ = ModelKind::kPaper;
  SampledLoopSpec spec_;
  LoopReport loop_;
  Vec2 setpoint_ = Vec2::Zero();
  QLabel* verdict_;
  QLabel* layer_;
  QLabel* details_;
  QLabel* coverage_;
};

}  // namespace cranelab::ui
