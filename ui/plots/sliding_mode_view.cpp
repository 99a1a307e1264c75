#include "plots/sliding_mode_view.h"

#include <QGridLayout>
#include <QLabel>
#include <QShowEvent>
#include <QStringList>
#include <QVBoxLayout>

#include "control/controller_registry.h"
#include "plots/phase_portrait_plot.h"
#include "plots/sliding_surface_plot.h"

namespace cranelab::ui {
namespace {

/// The names of the controllers that have a sliding variable, e.g. "SMC, ISMC".
QString slidingControllers() {
  QStringList names;
  for (ControllerId id = 0; id < static_cast<ControllerId>(controllerRegistry().size()); ++id)
    if (hasSlidingVariable(id)) names << QString::fromUtf8(controllerInfo(id).name).toUpper();
  return names.join(", ");
}

QString lineExplanation() {
  return QString::fromUtf8(
      "Dashed line: the sliding surface s = 0 in the plane of one axis with the swing terms "
      "(α q̇_u + λ3 q_u) and the integral (ISMC's λ2 ∫e) at zero: ė = −λ1·e. "
      "e = q_a − q_d, ė = q̇_a − q̇_d; x in mm, θ in degrees.");
}

}  // namespace

SlidingModeView::SlidingModeView(QWidget* parent) : QWidget(parent) {
  for (ControllerId id = 0; id < static_cast<ControllerId>(controllerRegistry().size()); ++id)
    parameters_.push_back(slidingSurfaceParameters(defaultControllerSettings(id)));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  caption_ = new QLabel;
  caption_->setTextFormat(Qt::PlainText);
  layout->addWidget(caption_);
  no_surface_ = new QLabel;
  no_surface_->setTextFormat(Qt::PlainText);
  no_surface_->setAlignment(Qt::AlignCenter);
  no_surface_->setWordWrap(true);
  layout->addWidget(no_surface_, 1);
  plots_ = buildPlots();
  layout->addWidget(plots_, 1);
  updateShown();
}

QWidget* SlidingModeView::buildPlots() {
  auto* plots = new QWidget;
  auto* grid = new QGridLayout(plots);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(4);
  surfaces_ = new SlidingSurfacePlot;
  surfaces_->setSource(&trace_, &shown_);
  surfaces_->setToolTip(
      tr("The sliding variables over the last %1 s; shaded: the boundary layer |s| < ε, where "
         "the switching term K·sat(s, ε) is linear. A thin layer (ε → 0) makes s chatter "
         "about zero.")
          .arg(trace_.windowSeconds()));
  grid->addWidget(surfaces_, 0, 0);
  for (int axis = 0; axis < 2; ++axis) {
    portraits_[axis] = new PhasePortraitPlot(axis);
    portraits_[axis]->setSource(&trace_, &shown_);
    portraits_[axis]->setToolTip(lineExplanation());
    grid->addWidget(portraits_[axis], 0, 1 + axis);
  }
  auto* explanation = new QLabel(lineExplanation());
  explanation->setTextFormat(Qt::PlainText);
  explanation->setWordWrap(true);
  explanation->setStyleSheet("color: #444;");
  grid->addWidget(explanation, 1, 0, 1, 3);
  grid->setRowStretch(0, 1);
  grid->setColumnStretch(0, 5);
  grid->setColumnStretch(1, 3);
  grid->setColumnStretch(2, 3);
  return plots;
}

void SlidingModeView::appendSamples(const std::vector<TelemetrySample>& samples) {
  if (!isVisible() || samples.empty()) return;  // cheap when hidden: not even a copy
  trace_.append(samples);
  updateShown();
  dirty_ = true;
}

void SlidingModeView::showWindow(std::span<const TelemetrySample> samples) {
  if (!isVisible()) return;  // becameVisible() asks for the window again
  trace_.assign(samples);
  updateShown();
  dirty_ = true;
}

void SlidingModeView::clear() {
  trace_.clear();
  updateShown();
  dirty_ = true;
}

void SlidingModeView::setControllerSettings(const ControllerSettings& settings) {
  if (settings.controller < 0 || settings.controller >= static_cast<int>(parameters_.size()))
    return;
  parameters_[static_cast<std::size_t>(settings.controller)] = slidingSurfaceParameters(settings);
  updateShown();
  dirty_ = true;
}

void SlidingModeView::setCurrentController(ControllerId id) {
  if (id < 0 || id >= static_cast<int>(parameters_.size())) return;
  current_ = id;
  updateShown();
  dirty_ = true;
}

void SlidingModeView::updateShown() {
  const ControllerId sampled = trace_.controller();
  const ControllerId id =
      sampled >= 0 && sampled < static_cast<int>(parameters_.size()) ? sampled : current_;
  const SlidingSurfaceParameters& next = parameters_[static_cast<std::size_t>(id)];
  const bool changed = next.controller != shown_.controller ||
                       next.has_surface != shown_.has_surface || next.epsilon != shown_.epsilon ||
                       next.lambda1 != shown_.lambda1;
  if (!changed && !caption_->text().isEmpty()) return;
  shown_ = next;
  caption_->setText(captionText());
  no_surface_->setText(
      tr("%1 has no sliding variable: this view is for the controllers that have one (%2).")
          .arg(QString::fromUtf8(controllerInfo(shown_.controller).name).toUpper(),
               slidingControllers()));
  no_surface_->setVisible(!shown_.has_surface);
  plots_->setVisible(shown_.has_surface);
}

QString SlidingModeView::captionText() const {
  const QString name = QString::fromUtf8(controllerInfo(shown_.controller).name).toUpper();
  if (!shown_.has_surface) return tr("%1: no sliding variable").arg(name);
  return tr("%1: ε = %2 m/s | rad/s%3, λ1 = %4 1/s (x), %5 1/s (θ); the last %6 s")
      .arg(name)
      .arg(shown_.epsilon, 0, 'g', 4)
      .arg(shown_.epsilon > 0.0 ? QString() : tr(" (sgn: no layer)"))
      .arg(shown_.lambda1[0], 0, 'g', 4)
      .arg(shown_.lambda1[1], 0, 'g', 4)
      .arg(trace_.windowSeconds());
}

void SlidingModeView::refresh() {
  if (!isVisible() || !dirty_) return;
  dirty_ = false;
  surfaces_->update();
  for (PhasePortraitPlot* portrait : portraits_) portrait->update();
}

void SlidingModeView::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  if (e->spontaneous()) return;  // a window restored from the task bar: nothing was missed
  // Nothing was kept while hidden: a live trail starts now, a replay's is asked for again.
  trace_.clear();
  updateShown();
  dirty_ = true;
  emit becameVisible();
}

}  // namespace cranelab::ui
