#include "plots/line_pieces.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cranelab::ui {

std::vector<QVector<QPointF>> splitAtGaps(const QVector<QPointF>& points, int max_pieces) {
  std::vector<QVector<QPointF>> runs;
  const auto n = points.size();
  qsizetype begin = 0;
  for (qsizetype i = 0; i <= n; ++i) {
    if (i < n && !std::isnan(points[i].y())) continue;
    if (i > begin) runs.push_back(points.mid(begin, i - begin));
    begin = i + 1;
  }
  if (runs.size() == 1 && runs.front().size() == n) return runs;  // no gap: shares the points
  if (max_pieces < 1) max_pieces = 1;
  if (static_cast<int>(runs.size()) <= max_pieces) return runs;
  std::vector<int> order(runs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return runs[a].size() > runs[b].size(); });
  order.resize(max_pieces);
  std::sort(order.begin(), order.end());
  std::vector<QVector<QPointF>> kept;
  kept.reserve(order.size());
  for (int k : order) kept.push_back(std::move(runs[k]));
  return kept;
}

}  // namespace cranelab::ui
