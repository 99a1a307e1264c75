#include "report/report_page.h"
#include "report/study_tables.h"
#include "report/svg_writer.h"

namespace cranelab::report {
namespace {
const char* const kStyle = R"(<style>
body { font-family: "DejaVu Sans", Verdana, sans-serif; color: #222; line-height: 1.4;
       max-width: 1120px; margin: 2em auto; padding: 0 1em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 88%; }
th, td { border: 1px solid #ccc; padding: 4px 6px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
td.holds { color: #17661a; font-weight: bold; }
td.fails { color: #b00020; font-weight: bold; }
td.reported { color: #8a5a00; font-weight: bold; }
code { font-family: "DejaVu Sans Mono", monospace; font-size: 88%; background: #f5f5f5; }
figure { margin: 1.5em 0; }
figcaption { font-size: 88%; max-width: 800px; }
svg { max-width: 100%; height: auto; }
</style>
)";

std::string e(const std::string& s) {
  return escapeMarkup(s);
}
std::string code(const std::string& s) {
  return "<code>" + e(s) + "</code>";
}

/// The table; row k gets id row_ids[k] and its last cell the class last_cell_classes[k]
/// (when given).
std::string htmlTable(const Table& t, const std::string& id,
                      const std::vector<std::string>& row_ids,
                      const std::vector<std::string>& last_cell_classes) {
  std::string out = "<table id=\"" + id + "\">\n<thead><tr>";
  for (const std::string& h : t.header) out += "<th>" + e(h) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    out += k < row_ids.size() ? "<tr id=\"" + e(row_ids[k]) + "\">" : "<tr>";
    const auto& row = t.rows[k];
    for (std::size_t c = 0; c < row.size(); ++c) {
      const bool last = c + 1 == row.size() && k < last_cell_classes.size();
      const bool command = t.header[c] == "command";
      out += (last ? "<td class=\"" + last_cell_classes[k] + "\">" : std::string("<td>")) +
             (command ? code(row[c]) : e(row[c])) + "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</tbody>\n</table>\n";
}

std::string claimsSection(const ReportPage& p) {
  std::vector<std::string> ids, classes;
  for (const ClaimVerdict& c : p.claims) {
    ids.push_back("claim-" + c.id);
    classes.push_back(c.holds ? "holds" : c.asserted ? "fails" : "reported");
  }
  return "<h2 id=\"claims\">The claims of Section 4.1</h2>\n"
         "<p>Each claim is decided on the runs below with the thresholds of "
         "<code>tests/core/reproduction_test.cpp</code>. That test asserts on every build that "
         "each claim holds whose verdict does not say \"not asserted\" (those are the paper's, "
         "reported as measured); <code>cranelab report</code> exits with status 1 if an "
         "asserted claim does not hold.</p>\n" +
         htmlTable(claimsTable(p.claims), "claims-table", ids, classes);
}

std::string runsSection(const ReportPage& p) {
  std::vector<std::string> ids;
  for (const StudyRun& r : p.runs) ids.push_back("run-" + r.scenario.id);
  return "<h2 id=\"runs\">The runs</h2>\n"
         "<p>SSE: steady-state error, the mean |e| over the last second; rise: 10–90 % of the "
         "move; settle: the time after which |α| (|β|) stays below 0.5°. Each command computes "
         "its run and writes it to ID.csv, its metrics to ID.json.</p>\n" +
         htmlTable(runsTable(p.runs), "runs-table", ids, {});
}

std::string figureElement(const StudyFigure& f, const std::string& svg) {
  const std::string unit = f.csv_unit.empty() ? "" : " (in " + f.csv_unit + "; shown in degrees)";
  return "<figure id=\"fig-" + e(f.id) + "\">\n" + svg + "<figcaption>" + e(f.caption) +
         ". Files " + code(f.id + ".svg") + ", " + code(f.id + ".png") +
         ". Reproduce: " + code(studyCommand(f.ismc->scenario)) + " and " +
         code(studyCommand(f.smc->scenario)) + ", then plot the column " + code(f.csv_column) +
         unit + " of both CSVs against " + code("t") + ".</figcaption>\n</figure>\n";
}

std::string figuresSection(const ReportPage& p) {
  std::string out = "<h2 id=\"figures\">Figures: SMC against ISMC</h2>\n";
  for (std::size_t k = 0; k < p.figures.size(); ++k) {
    const StudyFigure& f = p.figures[k];
    if (k == 0 || p.figures[k - 1].variant_id != f.variant_id)
      out += std::string(k == 0 ? "" : "</section>\n") + "<section id=\"variant-" +
             e(f.variant_id) + "\">\n<h3>" + e(f.variant) + "</h3>\n";
    out += figureElement(f, k < p.figure_svgs.size() ? p.figure_svgs[k] : "");
  }
  return out + (p.figures.empty() ? "" : "</section>\n");
}

std::string header(const ReportPage& p) {
  return "<h1>The paper's Section 4.1, reproduced</h1>\n<p>CraneLab <span id=\"version\">" +
         e(p.version) + "</span>, generated <time>" + e(p.generated_at) + "</time> by " +
         code(p.command) +
         ".</p>\n<p>The study of \"Robust integral sliding mode control of tower cranes\", "
         "Section 4.1: x 0 → 0.3 m and θ 0 → 135° at once, 30 s, RK4 (ode4) at 1 ms, the "
         "paper's model as plant and as the controllers' nominal model, friction in the plant "
         "only, ideal drives, the shipped gains. SMC and ISMC (eq. 18 as printed: the integral "
         "is never held), each with the boundary layers ε = 2 and 0.5, under the paper's "
         "eq. (1) friction as printed (coulomb) and with the static hold of a resting axis "
         "(stick-slip, CraneLab's default). docs/reproduction.md discusses the results.</p>\n";
}

/// JSON inside <script>: "</" would end the element.
std::string scriptSafe(std::string json) {
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 2))
    json.replace(at, 2, "<\\/");
  return json;
}
}  // namespace

std::string reportHtml(const ReportPage& p) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<title>CraneLab report: Section 4.1 reproduced</title>\n" +
         std::string(kStyle) + "</head>\n<body>\n" + header(p) + claimsSection(p) + runsSection(p) +
         figuresSection(p) + "<h2 id=\"reproduce\">Making this report again</h2>\n<p>" +
         code("cranelab report --out DIR") +
         " writes this page with every figure as SVG and PNG into DIR; " +
         code("cranelab report --tables docs/reproduction.md") +
         " rewrites the document's tables from the same runs.</p>\n"
         "<script type=\"application/json\" id=\"report-data\">\n" +
         scriptSafe(reportDataJson(p)) + "</script>\n</body>\n</html>\n";
}

}  // namespace cranelab::report
