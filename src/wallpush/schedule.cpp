// wallpush/schedule.cpp: evaluation of piecewise-linear schedules.
#include "wallpush/schedule.hpp"

#include <algorithm>

namespace wallpush {

double Schedule::operator()(double t) const {
  const auto& p = points_;
  if (t < p.front().first) return p.front().second;
  // First point with time > t; the segment is [it-1, it].
  auto it = std::upper_bound(p.begin(), p.end(), t, [](double x, const auto& q) { return x < q.first; });
  if (it == p.end()) return p.back().second;
  const auto& b = *it;
  const auto& a = *(it - 1);
  if (b.first == a.first) return b.second;
  return a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first);
}

bool Schedule::constant() const {
  return std::all_of(points_.begin(), points_.end(), [&](const auto& q) { return q.second == points_.front().second; });
}

double Schedule::last_change_time() const {
  for (size_t i = points_.size(); i-- > 1;)
    if (points_[i].second != points_[i - 1].second) return points_[i].first;
  return 0.0;
}

std::pair<double, double> Schedule::last_change() const {
  for (size_t i = points_.size(); i-- > 1;)
    if (points_[i].second != points_[i - 1].second) return {points_[i - 1].second, points_[i].second};
  return {points_.front().second, points_.front().second};
}

double Schedule::max() const {
  return std::max_element(points_.begin(), points_.end(), [](auto& a, auto& b) { return a.second < b.second; })->second;
}

double Schedule::min() const {
  return std::min_element(points_.begin(), points_.end(), [](auto& a, auto& b) { return a.second < b.second; })->second;
}

}  // namespace wallpush
