#include "lane_occupancy.hpp"

#include <algorithm>

namespace highway {
namespace {

// highway-env keeps neighbours within 1 m of the lane edges.
constexpr double kNeighbourMargin = 1.0;

// Sorts `order` by (s, index) on one lane; cheap when it is already nearly sorted.
void insertion_sort(std::vector<int>& order, const LanePoint* local) {
  auto less = [local](int a, int b) {
    return local[a].s < local[b].s || (local[a].s == local[b].s && a < b);
  };
  for (std::size_t i = 1; i < order.size(); ++i) {
    const int key = order[i];
    std::size_t j = i;
    while (j > 0 && less(key, order[j - 1])) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = key;
  }
}

}  // namespace

void LaneOccupancy::rebuild(const Road& road, std::span<const Vehicle> vehicles) {
  const std::size_t lanes = static_cast<std::size_t>(road.lane_count());
  // A new vehicle set (reset) starts from index order.
  if (vehicles.size() != count_ || order_.size() != lanes) {
    count_ = vehicles.size();
    order_.assign(lanes, {});
    members_.assign(lanes, {});
    for (auto& order : order_) {
      order.resize(count_);
      for (std::size_t i = 0; i < count_; ++i) order[i] = static_cast<int>(i);
    }
    local_.resize(lanes * count_);
    on_lane_.resize(lanes * count_);
  }
  for (std::size_t l = 0; l < lanes; ++l) {
    const StraightLane& lane = road.lane(static_cast<int>(l));
    LanePoint* local = &local_[l * count_];
    char* on_lane = &on_lane_[l * count_];
    for (std::size_t i = 0; i < count_; ++i) {
      local[i] = lane.local(vehicles[i].x, vehicles[i].y);
      on_lane[i] = lane.on_lane(local[i], kNeighbourMargin);
    }
    if (brute_force_) continue;
    insertion_sort(order_[l], local);
    std::vector<Entry>& members = members_[l];
    members.clear();
    for (int i : order_[l]) {
      if (on_lane[i]) members.push_back({local[i].s, i});
    }
  }
}

Neighbours LaneOccupancy::around(int lane, int self) const {
  return around_s(lane, local(lane, self).s, self);
}

Neighbours LaneOccupancy::around_s_by_scan(int lane, double s, int self) const {
  Neighbours result;
  double s_front = 0, s_rear = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    const std::size_t k = static_cast<std::size_t>(lane) * count_ + i;
    if (static_cast<int>(i) == self || !on_lane_[k]) continue;
    const double s_v = local_[k].s;
    if (s <= s_v && (result.front < 0 || s_v <= s_front)) {
      s_front = s_v;
      result.front = static_cast<int>(i);
    }
    if (s_v < s && (result.rear < 0 || s_v > s_rear)) {
      s_rear = s_v;
      result.rear = static_cast<int>(i);
    }
  }
  return result;
}

Neighbours LaneOccupancy::around_s(int lane, double s, int self) const {
  if (brute_force_) return around_s_by_scan(lane, s, self);
  const std::vector<Entry>& members = members_[static_cast<std::size_t>(lane)];
  const auto first_ahead = std::lower_bound(members.begin(), members.end(), s,
                                            [](const Entry& e, double v) { return e.s < v; });
  Neighbours result;
  // Front: the first s >= s of another vehicle; among equal s the largest index (last in list).
  for (auto it = first_ahead; it != members.end(); ++it) {
    if (it->index == self) continue;
    if (result.front >= 0 && it->s != members[static_cast<std::size_t>(result.front)].s) break;
    result.front = static_cast<int>(it - members.begin());
  }
  // Rear: the last s < s; among equal s the smallest index (first in list).
  for (auto it = first_ahead; it != members.begin();) {
    --it;
    if (it->index == self) continue;
    if (result.rear >= 0 && it->s != members[static_cast<std::size_t>(result.rear)].s) break;
    result.rear = static_cast<int>(it - members.begin());
  }
  if (result.front >= 0) result.front = members[static_cast<std::size_t>(result.front)].index;
  if (result.rear >= 0) result.rear = members[static_cast<std::size_t>(result.rear)].index;
  return result;
}

}  // namespace highway
