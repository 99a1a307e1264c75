#include "plots/min_max_decimator.h"

#include <algorithm>
#include <cmath>

namespace cranelab::ui {
namespace {
struct Column {
  int min_i = -1, max_i = -1;
  void add(const double* v, int i) {
    if (min_i < 0 || v[i] < v[min_i]) min_i = i;
    if (max_i < 0 || v[i] > v[max_i]) max_i = i;
  }
  void appendTo(const double* t, const double* v, QVector<QPointF>* out) const {
    if (min_i < 0) return;
    const int first = std::min(min_i, max_i), second = std::max(min_i, max_i);
    out->append(QPointF(t[first], v[first]));
    if (second != first) out->append(QPointF(t[second], v[second]));
  }
};
}  // namespace

QVector<QPointF> decimateMinMax(const double* t, const double* v, int n, double t_begin,
                                double t_end, int columns) {
  QVector<QPointF> out;
  if (n <= 0 || columns <= 0 || !(t_end > t_begin)) return out;
  out.reserve(2 * columns + 2);
  const int begin = static_cast<int>(std::lower_bound(t, t + n, t_begin) - t);
  const double per_column = (t_end - t_begin) / columns;
  Column column;
  int current = -1;
  for (int i = begin; i < n && t[i] <= t_end; ++i) {
    if (!std::isfinite(v[i])) continue;
    const int c = std::min(columns - 1, static_cast<int>((t[i] - t_begin) / per_column));
    if (c != current) {
      column.appendTo(t, v, &out);
      column = Column{};
      current = c;
    }
    column.add(v, i);
  }
  column.appendTo(t, v, &out);
  return out;
}

}  // namespace cranelab::ui
