// SPDX-License-Identifier: MIT
#pragma once
// tessera::gui::TfPointEdit - the editing state both transfer-function views share (opacity points,
// colour stops): the sorted point list, the selection, and the gesture in progress with the list as it
// was when the gesture began, which becomes the "before" of the one undo step the gesture produces.
//
// Points stay sorted by x: a moved point is clamped between its neighbours (equal positions allowed, so
// a step is two points at one x), an added point goes after every point at the same x.
#include <QPointF>
#include <QString>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace tessera::gui {

template <typename P>
class TfPointEdit {
 public:
  std::vector<P> points;
  int selected = -1;

  // The gesture in progress: the point it moves (-1: none) and what it is called in the undo history.
  int dragging = -1;
  std::vector<P> before;
  QString what;
  bool changed = false;
  QPointF grabOffset;  // press position minus handle centre, so a grabbed handle does not jump

  double minX(int i) const {
    return i > 0 ? points[std::size_t(i) - 1].x : -std::numeric_limits<double>::infinity();
  }
  double maxX(int i) const {
    return i + 1 < int(points.size()) ? points[std::size_t(i) + 1].x
                                      : std::numeric_limits<double>::infinity();
  }
  double clampX(int i, double x) const { return std::clamp(x, minX(i), maxX(i)); }

  int insert(const P& p) {
    const auto at =
        std::upper_bound(points.begin(), points.end(), p.x, [](double x, const P& q) { return x < q.x; });
    const int index = int(at - points.begin());  // before insert() may reallocate
    points.insert(at, p);
    return index;
  }
  void remove(int i) {
    points.erase(points.begin() + i);
    if (selected >= int(points.size())) selected = int(points.size()) - 1;
  }

  void begin(int index, const std::vector<P>& snapshot, const QString& name) {
    dragging = index;
    before = snapshot;
    what = name;
    changed = points != snapshot;
  }
  // Ends the gesture; true when it changed the points (then it is one undo step).
  bool finish() {
    const bool result = dragging >= 0 && points != before;
    dragging = -1;
    return result;
  }

  // The point whose handle lies nearest to `pos` within `radius`, or -1. Of handles that coincide
  // (a step: two points at one position) the selected one wins, so the point just moved stays the
  // one that is grabbed; otherwise the later one.
  int hit(QPointF pos, double radius, const std::function<QPointF(int)>& centreOf) const {
    int best = -1;
    double bestD = radius * radius;
    for (int i = 0; i < int(points.size()); ++i) {
      const QPointF d = centreOf(i) - pos;
      const double dd = d.x() * d.x() + d.y() * d.y();
      const bool tie = best >= 0 && std::abs(dd - bestD) < 0.25;
      if (tie ? best != selected : dd <= bestD) best = i, bestD = std::min(dd, bestD);
    }
    return best;
  }
};

}  // namespace tessera::gui
