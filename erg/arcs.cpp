#include "erg/arcs.h"

namespace ergc::erg {

ArcChains trace_arcs(const RegionSet& regions, const std::vector<Node>& nodes,
                     const std::vector<std::uint32_t>& region_node,
                     const std::vector<RegionIndex>& node_region, std::vector<Contour>& contours) {
  ArcChains chains;
  chains.region_arc.assign(regions.regions.size(), kNoIndex);
  for (std::uint32_t n = 0; n < nodes.size(); ++n) {
    for (std::uint32_t start : nodes[n].contours) {
      if (regions.contour_below[start] != node_region[n]) continue;
      const auto arc_id = static_cast<std::uint32_t>(chains.arcs.size());
      Arc arc;
      arc.lower_node = n;
      for (std::uint32_t c = start;;) {
        arc.contours.push_back(c);
        contours[c].arc = arc_id;
        const RegionIndex up = regions.contour_above[c];
        if (region_node[up] != kNoIndex) {
          arc.upper_node = region_node[up];
          break;
        }
        chains.region_arc[up] = arc_id;
        // A regular region has one loop below (c) and one above: go on there.
        const Region& regular = regions.regions[up];
        c = regions.contour_above[regular.contours[0]] == up ? regular.contours[1]
                                                             : regular.contours[0];
      }
      chains.arcs.push_back(std::move(arc));
    }
  }
  return chains;
}

}  // namespace ergc::erg
