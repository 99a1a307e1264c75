#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "output/report_json.h"
#include "report/report_page.h"

namespace cranelab::report {
namespace {
QString text(const std::string& s) {
  return QString::fromStdString(s);
}

QJsonObject runJson(const StudyRun& r) {
  return {{"id", text(r.scenario.id)},
          {"title", text(r.scenario.title)},
          {"command", text(studyCommand(r.scenario))},
          {"outcome", output::outcomeToJson(r.outcome)},
          {"metrics", output::metricsToJson(r.metrics)},
          {"final_error_m", r.final_error[0]},
          {"final_error_rad", r.final_error[1]}};
}

QJsonObject claimJson(const ClaimVerdict& c) {
  return {{"id", text(c.id)},
          {"claim", text(c.claim)},
          {"criterion", text(c.criterion)},
          {"measured", text(c.measured)},
          {"holds", c.holds},
          {"asserted", c.asserted}};
}

QJsonObject figureJson(const StudyFigure& f) {
  return {{"id", text(f.id)},
          {"svg", text(f.id + ".svg")},
          {"png", text(f.id + ".png")},
          {"csv_column", text(f.csv_column)},
          {"runs", QJsonArray{text(f.ismc->scenario.id), text(f.smc->scenario.id)}}};
}
}  // namespace

std::string reportDataJson(const ReportPage& page) {
  QJsonArray runs, claims, figures;
  for (const StudyRun& r : page.runs) runs.append(runJson(r));
  for (const ClaimVerdict& c : page.claims) claims.append(claimJson(c));
  for (const StudyFigure& f : page.figures) figures.append(figureJson(f));
  const QJsonObject o{{"version", text(page.version)},
                      {"generated_at", text(page.generated_at)},
                      {"command", text(page.command)},
                      {"runs", runs},
                      {"claims", claims},
                      {"figures", figures}};
  return QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString();
}

}  // namespace cranelab::report
