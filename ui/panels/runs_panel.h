#pragma once
// The Runs panel of a replay (docs/gui.md, "Comparing runs"): the open recordings (the
// replayed one first, then the overlays, each in its colour) with their summaries, where
// each is lined up, and a metrics table with one column per run and the differences against
// a chosen baseline run. "Align at" offers the first run's events (the first rows, the
// experiment's start, every step start); a choice re-lines the overlays (alignmentChanged).
// The metrics export as CSV; the main window exports the plots with the table.
#include <QColor>
#include <QList>
#include <QWidget>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace cranelab {
struct Alignment;
}

namespace cranelab::ui {

struct ReplayRun;
struct ComparisonTable;

class RunsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RunsPanel(QWidget* parent = nullptr);
  ~RunsPanel() override;

  /// The runs compared (run 1 = the replayed one), with the colours they are drawn in (an
  /// invalid colour: the plots' own). Keeps the alignment and the baseline where the new
  /// runs still offer them. The runs must outlive the panel's use of them (until clear()).
  void setRuns(const std::vector<const ReplayRun*>& runs, const QList<QColor>& colours);
  void clear();

  const ComparisonTable& table() const { return *table_; }
  int runCount() const;
  /// The alignments offered ("Align at"), by index; and the one chosen.
  QStringList alignmentNames() const;
  void setAlignment(int index);
  void setBaseline(int run);

  /// Writes table().csv() atomically; empty on success, else "cannot write 'PATH': REASON".
  QString exportMetricsCsv(const QString& path) const;

  QTableWidget* metricsTable() const { return metrics_; }
  QTableWidget* runsTable() const { return runs_list_; }

 signals:
  /// The alignment changed: table().shiftOf(k) is where run k is drawn now.
  void alignmentChanged();
  /// "Export comparison…": the plots with the table (PNG, SVG or PDF), path chosen.
  void exportComparisonRequested(const QString& path);

 private:
  void recompute();
  void fillRunsList();
  void fillMetrics();
  void chooseCsvExport();
  void chooseComparisonExport();

  std::vector<const ReplayRun*> runs_;
  QList<QColor> colours_;
  std::unique_ptr<ComparisonTable> table_;
  std::vector<Alignment> offered_;
  QComboBox* align_;
  QComboBox* baseline_;
  QTableWidget* runs_list_;
  QTableWidget* metrics_;
  QLabel* note_;
  QPushButton* export_csv_;
  QPushButton* export_comparison_;
};

}  // namespace cranelab::ui
