#include "erg/classification.h"

#include <cassert>

#include "erg/containment.h"

namespace ergc::erg {

std::optional<NodeClass> classify_region(
    std::size_t loops_below, std::size_t loops_above,
    const std::function<bool()>& one_loop_contains_the_others) {
  const std::size_t loops = loops_below + loops_above;
  assert(loops > 0 && "refinement leaves no region without boundary");
  if (loops == 2 && loops_below == 1) return std::nullopt;
  if (loops_below > 0 && loops_above > 0) {
    return NodeClass{loops == 3 ? NodeType::kSaddle : NodeType::kMacro, ExtremumKind::kNone};
  }
  // All loops on one side: the region is above them (a maximum) or below.
  const bool maximum = loops_below > 0;
  const ExtremumKind extremum = maximum ? ExtremumKind::kMaximum : ExtremumKind::kMinimum;
  if (loops == 1) return NodeClass{maximum ? NodeType::kMaximum : NodeType::kMinimum, extremum};
  return NodeClass{one_loop_contains_the_others() ? NodeType::kDegenerate : NodeType::kHandleLike,
                   extremum};
}

CriticalRegions classify_regions(const RegionSet& regions, const std::vector<Contour>& contours,
                                 const PlaneFrame& frame) {
  const std::size_t region_count = regions.regions.size();
  CriticalRegions critical;
  critical.region_node.assign(region_count, kNoIndex);
  for (RegionIndex r = 0; r < region_count; ++r) {
    const Region& region = regions.regions[r];
    std::size_t loops_below = 0;
    for (std::uint32_t c : region.contours) loops_below += regions.contour_above[c] == r ? 1 : 0;
    const auto kind = classify_region(loops_below, region.contours.size() - loops_below, [&] {
      return one_loop_contains_the_others(contours, region.contours, frame);
    });
    if (!kind) continue;
    Node node;
    node.type = kind->type;
    node.extremum = kind->extremum;
    node.contours = region.contours;
    critical.region_node[r] = static_cast<std::uint32_t>(critical.nodes.size());
    critical.node_region.push_back(r);
    critical.nodes.push_back(std::move(node));
  }
  return critical;
}

}  // namespace ergc::erg
