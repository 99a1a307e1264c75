#include "panels/runs_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPixmap>
#include <QPushButton>
#include <QSaveFile>
#include <QTableWidget>
#include <QVBoxLayout>

#include "session/recording_source.h"
#include "session/run_comparison.h"

namespace cranelab::ui {
namespace {

QIcon swatch(const QColor& colour) {
  QPixmap p(12, 12);
  p.fill(colour.isValid() ? colour : QColor(Qt::transparent));
  return QIcon(p);
}

QTableWidgetItem* item(const QString& text, const QString& tip = {}) {
  auto* i = new QTableWidgetItem(text);
  i->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  if (!tip.isEmpty()) i->setToolTip(tip);
  return i;
}

}  // namespace

RunsPanel::RunsPanel(QWidget* parent)
    : QWidget(parent),
      table_(std::make_unique<ComparisonTable>()),
      align_(new QComboBox),
      baseline_(new QComboBox),
      runs_list_(new QTableWidget(0, 4)),
      metrics_(new QTableWidget),
      note_(new QLabel),
      export_csv_(new QPushButton(tr("Export metrics CSV…"))),
      export_comparison_(new QPushButton(tr("Export comparison…"))) {
  align_->setObjectName("runsAlignment");
  baseline_->setObjectName("runsBaseline");
  align_->setToolTip(
      tr("Where the runs are lined up, from the first run's events; the metrics "
         "cover the response from there to the next move's start"));
  baseline_->setToolTip(tr("The run the differences (in brackets) are taken against"));
  runs_list_->setHorizontalHeaderLabels({tr("Run"), tr("File"), tr("Aligned at"), tr("Summary")});
  runs_list_->verticalHeader()->hide();
  runs_list_->horizontalHeader()->setStretchLastSection(true);
  runs_list_->setMaximumHeight(150);
  metrics_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  note_->setWordWrap(true);
  auto* form = new QFormLayout;
  form->addRow(tr("Align at:"), align_);
  form->addRow(tr("Baseline:"), baseline_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(export_csv_);
  buttons->addWidget(export_comparison_);
  buttons->addStretch();
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(runs_list_);
  layout->addLayout(form);
  layout->addWidget(metrics_, 1);
  layout->addWidget(note_);
  layout->addLayout(buttons);
  connect(align_, &QComboBox::currentIndexChanged, this, [this] {
    recompute();
    emit alignmentChanged();
  });
  connect(baseline_, &QComboBox::currentIndexChanged, this, [this] { recompute(); });
  connect(export_csv_, &QPushButton::clicked, this, &RunsPanel::chooseCsvExport);
  connect(export_comparison_, &QPushButton::clicked, this, &RunsPanel::chooseComparisonExport);
  clear();
}

RunsPanel::~RunsPanel() = default;

int RunsPanel::runCount() const {
  return static_cast<int>(runs_.size());
}

void RunsPanel::clear() {
  setRuns({}, {});
}

void RunsPanel::setRuns(const std::vector<const ReplayRun*>& runs, const QList<QColor>& colours) {
  // A new comparison starts at the experiment's start (where the runs of one protocol line
  // up), falling back to the first rows; a grown one keeps what was chosen.
  const int current = align_->currentIndex();
  const Alignment kept = runs_.empty() || current < 0 || current >= int(offered_.size())
                             ? Alignment::experimentStart()
                             : offered_[static_cast<std::size_t>(current)];
  const int kept_baseline = std::max(0, baseline_->currentIndex());
  runs_ = runs;
  colours_ = colours;
  offered_ = runs.empty() ? std::vector<Alignment>{} : alignmentsOf(runs.front()->events);
  {
    const QSignalBlocker quiet_align(align_), quiet_baseline(baseline_);
    align_->clear();
    int chosen = 0;  // the first rows, when `kept` is not offered
    for (std::size_t i = 0; i < offered_.size(); ++i) {
      align_->addItem(QString::fromStdString(offered_[i].describe()));
      if (offered_[i] == kept) chosen = static_cast<int>(i);
    }
    align_->setCurrentIndex(offered_.empty() ? -1 : chosen);
    baseline_->clear();
    for (std::size_t k = 0; k < runs.size(); ++k)
      baseline_->addItem(swatch(colours.value(static_cast<int>(k))),
                         QString("%1: %2").arg(k + 1).arg(QString::fromStdString(runs[k]->title)));
    baseline_->setCurrentIndex(runs.empty() ? -1 : std::min(kept_baseline, runCount() - 1));
  }
  export_csv_->setEnabled(!runs.empty());
  export_comparison_->setEnabled(!runs.empty());
  recompute();
}

QStringList RunsPanel::alignmentNames() const {
  QStringList names;
  for (int i = 0; i < align_->count(); ++i) names << align_->itemText(i);
  return names;
}

void RunsPanel::setAlignment(int index) {
  align_->setCurrentIndex(index);
}

void RunsPanel::setBaseline(int run) {
  baseline_->setCurrentIndex(run);
}

void RunsPanel::recompute() {
  const int a = align_->currentIndex();
  *table_ = compareRuns(runs_,
                        a >= 0 && a < int(offered_.size()) ? offered_[std::size_t(a)] : Alignment{},
                        std::max(0, baseline_->currentIndex()));
  fillRunsList();
  fillMetrics();
}

void RunsPanel::fillRunsList() {
  runs_list_->setRowCount(runCount());
  QStringList missing;
  for (int k = 0; k < runCount(); ++k) {
    const ReplayRun& run = *runs_[static_cast<std::size_t>(k)];
    const ComparedRun& c = table_->runs[static_cast<std::size_t>(k)];
    auto* number = item(QString::number(k + 1));
    number->setIcon(swatch(colours_.value(k)));
    runs_list_->setItem(k, 0, number);
    runs_list_->setItem(k, 1,
                        item(QString::fromStdString(run.title), QString::fromStdString(run.path)));
    const QString at = QString("%1 s").arg(c.align_t_s, 0, 'f', 3);
    runs_list_->setItem(k, 2, item(c.has_alignment ? at : at + tr(" (first row)")));
    runs_list_->setItem(k, 3, item(QString::fromStdString(run.summary)));
    if (!c.has_alignment) missing << QString::number(k + 1);
  }
  runs_list_->resizeColumnsToContents();
  QStringList notes;
  if (!missing.isEmpty())
    notes << tr("Run %1 has no %2: lined up at its first row.")
                 .arg(missing.join(", "), QString::fromStdString(table_->alignment.describe()));
  for (int k = 0; k < runCount(); ++k) {
    const RecordedFigures& f = table_->runs[static_cast<std::size_t>(k)].figures;
    if (!f.valid)
      notes << tr("Run %1 not measured: %2.").arg(k + 1).arg(QString::fromStdString(f.why));
    else if (f.held_rows)
      notes << tr("Run %1 has held (not measured) rows in the window.").arg(k + 1);
  }
  note_->setText(notes.join(" "));
  note_->setVisible(!notes.isEmpty());
}

void RunsPanel::fillMetrics() {
  const auto& metrics = comparisonMetrics();
  metrics_->clear();
  metrics_->setRowCount(static_cast<int>(metrics.size()));
  metrics_->setColumnCount(runCount());
  for (int k = 0; k < runCount(); ++k) {
    auto* header = new QTableWidgetItem(
        swatch(colours_.value(k)),
        k == table_->baseline ? tr("%1 (baseline)").arg(k + 1) : QString::number(k + 1));
    header->setToolTip(QString::fromStdString(table_->runs[std::size_t(k)].title));
    metrics_->setHorizontalHeaderItem(k, header);
  }
  QStringList rows;
  for (int m = 0; m < static_cast<int>(metrics.size()); ++m) {
    rows << QString("%1 [%2]").arg(QString::fromUtf8(metrics[std::size_t(m)].name),
                                   QString::fromUtf8(metrics[std::size_t(m)].unit));
    for (int k = 0; k < runCount(); ++k) {
      auto* cell = item(QString::fromStdString(table_->cellText(m, k)));
      cell->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      metrics_->setItem(m, k, cell);
    }
  }
  metrics_->setVerticalHeaderLabels(rows);
}

QString RunsPanel::exportMetricsCsv(const QString& path) const {
  const auto failure = [&](const QString& why) {
    return QStringLiteral("cannot write '%1': %2").arg(path, why);
  };
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return failure(file.errorString());
  const QByteArray bytes = QByteArray::fromStdString(table_->csv());
  if (file.write(bytes) != bytes.size()) {
    const QString why = file.errorString();
    file.cancelWriting();
    return failure(why);
  }
  if (!file.commit()) return failure(file.errorString());
  return {};
}

void RunsPanel::chooseCsvExport() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export metrics"),
                                                    "cranelab-metrics.csv", tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  if (const QString error = exportMetricsCsv(path); !error.isEmpty())
    QMessageBox::warning(this, tr("Export metrics"), error);
}

void RunsPanel::chooseComparisonExport() {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export comparison"), "cranelab-comparison.pdf",
                                   tr("PDF (*.pdf);;SVG (*.svg);;PNG (*.png)"));
  if (!path.isEmpty()) emit exportComparisonRequested(path);
}

}  // namespace cranelab::ui
