#include "container/implied_arcs.h"

#include <cstdlib>
#include <limits>
#include <utility>

namespace ergc::container::arc_coding {

std::vector<ContourPlace> contour_places(const Sketch& s,
                                         const std::vector<std::vector<std::int32_t>>& xy) {
  std::vector<ContourPlace> places(s.contours.size());
  for (std::size_t c = 0; c < places.size(); ++c) {
    std::int64_t sx = 0, sy = 0;
    for (std::size_t i = 0; i < xy[c].size(); i += 2) {
      sx += xy[c][i];
      sy += xy[c][i + 1];
    }
    const auto n = static_cast<std::int64_t>(std::max<std::size_t>(xy[c].size() / 2, 1));
    places[c] = {s.contours[c].level, sx / n, sy / n};
  }
  return places;
}

//! The arcs the nodes of `s` imply with the given choices; false when the
//! nodes do not fit the scheme or a choice fails.
bool implied_arcs(const Sketch& s, const std::vector<ContourPlace>& places,
                  ImpliedArcChoices& choices, std::vector<SketchArc>* arcs) {
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> lower_of(s.contours.size(), kNone);  // node it starts up from
  std::vector<std::uint32_t> upper_of(s.contours.size(), kNone);  // node it ends at
  std::vector<std::vector<bool>> upward(s.nodes.size());
  for (std::size_t n = 0; n < s.nodes.size(); ++n) {
    const SketchNode& node = s.nodes[n];
    if (node.contours.empty()) return false;
    std::uint32_t lo = kNone, hi = 0;
    for (std::uint32_t c : node.contours) {
      lo = std::min(lo, places[c].level);
      hi = std::max(hi, places[c].level);
    }
    const bool minimum_like =
        node.type == NodeType::kMinimum || node.extremum == ExtremumKind::kMinimum;
    const bool maximum_like =
        node.type == NodeType::kMaximum || node.extremum == ExtremumKind::kMaximum;
    if (lo == hi && minimum_like == maximum_like) return false;
    for (std::uint32_t c : node.contours) {
      const std::uint32_t level = places[c].level;
      if (lo != hi && level != lo && level != hi) return false;
      const bool up = lo == hi ? minimum_like : level == hi;
      std::uint32_t& owner = up ? lower_of[c] : upper_of[c];
      if (owner != kNone) return false;
      owner = static_cast<std::uint32_t>(n);
      upward[n].push_back(up);
    }
  }
  std::vector<std::uint32_t> open_ends;  // lower-side contours no node starts from
  for (std::size_t c = 0; c < s.contours.size(); ++c) {
    if (upper_of[c] != kNone && lower_of[c] == kNone)
      open_ends.push_back(static_cast<std::uint32_t>(c));
  }
  if (open_ends.size() > kMaxImpliedArcEnds) return false;
  std::vector<bool> matched(s.contours.size(), false);
  arcs->clear();
  std::vector<std::uint32_t> candidates;
  for (std::size_t n = 0; n < s.nodes.size(); ++n) {
    for (std::size_t i = 0; i < s.nodes[n].contours.size(); ++i) {
      if (!upward[n][i]) continue;
      const std::uint32_t c = s.nodes[n].contours[i];
      SketchArc arc;
      arc.lower_node = static_cast<std::uint32_t>(n);
      arc.contours = {c};
      if (upper_of[c] != kNone) {
        arc.upper_node = upper_of[c];
        arcs->push_back(std::move(arc));
        continue;
      }
      std::vector<std::uint32_t> middle;
      if (!choices.intermediates(arcs->size(), &middle)) return false;
      arc.contours.insert(arc.contours.end(), middle.begin(), middle.end());
      const ContourPlace& from = places[arc.contours.back()];
      std::vector<std::pair<std::int64_t, std::uint32_t>> keyed;
      for (std::uint32_t e : open_ends) {
        if (matched[e] || places[e].level <= from.level) continue;
        keyed.push_back({std::abs(places[e].x - from.x) + std::abs(places[e].y - from.y), e});
      }
      std::sort(keyed.begin(), keyed.end());
      candidates.clear();
      for (const auto& [key, e] : keyed) candidates.push_back(e);
      std::size_t position = 0;
      if (!choices.rank(arcs->size(), candidates, &position) || position >= candidates.size()) {
        return false;
      }
      const std::uint32_t end = candidates[position];
      matched[end] = true;
      arc.contours.push_back(end);
      arc.upper_node = upper_of[end];
      arcs->push_back(std::move(arc));
    }
  }
  return true;
}

bool same_arcs(const std::vector<SketchArc>& a, const std::vector<SketchArc>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].lower_node != b[k].lower_node || a[k].upper_node != b[k].upper_node ||
        a[k].contours != b[k].contours) {
      return false;
    }
  }
  return true;
}

}  // namespace ergc::container::arc_coding
