#include "tuning/stability_indicator.h"

#include <QLabel>
#include <QVBoxLayout>

namespace cranelab::ui {

StabilityIndicator::StabilityIndicator(QWidget* parent)
    : QWidget(parent), model_(makePlantModel(ModelKind::kPaper, CraneParameters{})) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  verdict_ = new QLabel;
  verdict_->setObjectName("stabilityVerdict");
  verdict_->setWordWrap(true);
  details_ = new QLabel;
  details_->setTextFormat(Qt::RichText);
  details_->setWordWrap(true);
  layout->addWidget(verdict_);
  layout->addWidget(details_);
  setAutoFillBackground(true);
  setToolTip(
      tr("Eq. 35 is necessary, not sufficient: the verdict comes from the eigenvalues of "
         "the closed loop linearised about the set-point"));
}

StabilityIndicator::~StabilityIndicator() = default;

void StabilityIndicator::setModel(ModelKind kind, const CraneParameters& params) {
  model_ = makePlantModel(kind, params);
}

QString StabilityIndicator::verdictText() const {
  return verdict_->text();
}

void StabilityIndicator::analyse(const SlidingGains& gains, ControllerType type, double x_d_m) {
  report_ = analyseStability(*model_, gains, type, x_d_m);
  QString rows;
  for (const ConditionCheck& c : report_.conditions) {
    rows +=
        QString("<tr><td>%1</td><td>%2</td><td align=right>%3</td><td>&gt;</td><td>%4</td></tr>")
            .arg(c.pass ? "✔" : "<b style='color:#b00'>✘</b>", QString::fromUtf8(c.description))
            .arg(c.lhs, 0, 'g', 4)
            .arg(c.rhs, 0, 'g', 4);
  }
  QString eig;
  for (int i = 0; i < report_.dimension; ++i) {
    const auto& e = report_.eigenvalues[i];
    if (e.imag() < -1e-12) continue;  // show each conjugate pair once
    eig += QString("%1%2%3 ")
               .arg(e.real(), 0, 'f', 3)
               .arg(std::abs(e.imag()) > 1e-12 ? " ±" : "")
               .arg(std::abs(e.imag()) > 1e-12 ? QString::number(std::abs(e.imag()), 'f', 3) + "i"
                                               : "");
  }
  details_->setText(QString("<small><table>%1</table>eigenvalues: %2</small>").arg(rows, eig));
  const bool stable = report_.hurwitz, eq35 = report_.conditions_pass;
  QString text =
      stable ? tr("STABLE: every eigenvalue in the left half-plane (max Re %1)")
             : tr("⚠ UNSTABLE: an eigenvalue has Re = %1 ≥ 0. These gains will not settle.");
  text = text.arg(report_.max_real_part, 0, 'f', 3);
  if (!eq35) text += tr("  ⚠ Eq. 35 violated.");
  verdict_->setText(text);
  QPalette pal = palette();
  pal.setColor(QPalette::Window, warning() ? QColor(255, 215, 210) : QColor(214, 240, 214));
  setPalette(pal);
  verdict_->setStyleSheet(warning() ? "font-weight: bold; color: #a00000;"
                                    : "font-weight: bold; color: #106010;");
}

}  // namespace cranelab::ui
