#include "erg/refinement.h"

#include <string>
#include <unordered_map>

#include "erg/levels.h"

namespace ergc::erg {
namespace {

// Refinement halves the vertices of every offending region per round, so this
// many rounds are never needed on a mesh that fits in memory.
constexpr int kMaxRefinementRounds = 64;

// The regions that need refinement, each with the heights of its original
// vertices; empty when none does.
std::unordered_map<RegionIndex, std::vector<double>> regions_to_split(const RegionSet& regions,
                                                                      const VertexHeights& h) {
  std::unordered_map<RegionIndex, std::vector<double>> offending;
  for (RegionIndex r = 0; r < regions.regions.size(); ++r) {
    if (needs_refinement(regions.regions[r])) offending[r];
  }
  if (offending.empty()) return offending;
  for (VertexIndex v = 0; v < h.heights.size(); ++v) {
    if (!h.referenced[v]) continue;
    auto it = offending.find(regions.vertex_region[v]);
    if (it != offending.end()) it->second.push_back(h.heights[v]);
  }
  return offending;
}

Status flat_component_error(const PreparedMesh& input, const VertexHeights& h,
                            const RegionSet& regions, RegionIndex flat, double height) {
  std::uint32_t component = 0;
  for (VertexIndex v = 0; v < h.heights.size(); ++v) {
    if (h.referenced[v] && regions.vertex_region[v] == flat) {
      component = input.vertex_component[v];
      break;
    }
  }
  return topology_error("component " + std::to_string(component) +
                        " lies flat in the plane at height " + std::to_string(height) +
                        " orthogonal to the direction, so no level can slice it; choose "
                        "another direction");
}

}  // namespace

bool needs_refinement(const Region& region) {
  return region.genus() > 0 || region.contours.empty();
}

Expected<RefinedSlicing> slice_and_refine(const PreparedMesh& input, const VertexHeights& heights,
                                          std::vector<double> levels) {
  RefinedSlicing slicing;
  const std::size_t initial_count = levels.size();
  for (int round = 0;; ++round) {
    slicing.contours = insert_contours(input.mesh, input.edges, heights.heights, levels);
    slicing.regions = grow_regions(input.mesh, input.edges, slicing.contours);
    auto offending = regions_to_split(slicing.regions, heights);
    if (offending.empty()) break;
    if (round == kMaxRefinementRounds) {
      return internal_error("refinement did not converge after " +
                            std::to_string(kMaxRefinementRounds) + " rounds");
    }
    const std::size_t before = levels.size();
    for (auto& [r, region_heights] : offending) {
      double level = 0;
      if (!split_level(region_heights, level)) {
        // All its vertices at one height: zero volume in a level plane.
        return flat_component_error(input, heights, slicing.regions, r, region_heights[0]);
      }
      levels.push_back(level);
    }
    levels = place_levels(std::move(levels), heights.heights, heights.referenced, heights.min,
                          heights.max, nullptr);
    if (levels.size() == before) return internal_error("refinement could not split a region");
  }
  slicing.added_levels = static_cast<int>(levels.size() - initial_count);
  slicing.levels = std::move(levels);
  return slicing;
}

}  // namespace ergc::erg
