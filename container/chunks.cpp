#include "container/chunks.h"

#include <algorithm>
#include <numeric>

namespace ergc::container {

std::size_t chunk_count(const Sketch& sketch) {
  std::uint32_t last = 0;
  for (const SketchContour& c : sketch.contours) last = std::max(last, c.chunk);
  return std::size_t{last} + 1;
}

Status check_chunks(const Sketch& s) {
  const std::size_t chunks = chunk_count(s);
  std::vector<bool> used(chunks, false);
  used[0] = true;
  for (const SketchContour& c : s.contours) used[c.chunk] = true;
  if (std::find(used.begin(), used.end(), false) != used.end()) {
    return internal_error("sketch has an empty chunk");
  }
  // A later chunk's contour must be an arc's intermediate section and only that.
  std::vector<int> node_uses(s.contours.size(), 0), interior_uses(s.contours.size(), 0);
  for (const SketchNode& n : s.nodes) {
    for (std::uint32_t c : n.contours) ++node_uses[c];
  }
  for (const SketchArc& a : s.arcs) {
    bool refined = false;
    for (std::size_t i = 1; i + 1 < a.contours.size(); ++i) {
      ++interior_uses[a.contours[i]];
      refined = refined || s.contours[a.contours[i]].chunk > 0;
    }
    // A reader places a later chunk's section on its arc by its level.
    for (std::size_t i = 1; refined && i < a.contours.size(); ++i) {
      if (!(s.contours[a.contours[i - 1]].level < s.contours[a.contours[i]].level)) {
        return internal_error("an arc with sections of a later chunk is not in level order");
      }
    }
  }
  for (std::size_t c = 0; c < s.contours.size(); ++c) {
    if (s.contours[c].chunk > 0 && (node_uses[c] != 0 || interior_uses[c] != 1)) {
      return internal_error("a contour of a later chunk is not one arc's intermediate section");
    }
  }
  const std::size_t errors = s.error.max_error > 0 ? chunks - 1 : 0;
  if (s.prefix_errors.size() != errors) {
    return internal_error("sketch has " + std::to_string(s.prefix_errors.size()) +
                          " prefix errors for " + std::to_string(chunks) + " chunks");
  }
  for (const PrefixError& e : s.prefix_errors) {
    if (!(e.hausdorff_rel >= 0 && e.hausdorff_rel < 1e4 && e.mean_rel >= 0 &&
          e.mean_rel <= e.hausdorff_rel)) {
      return internal_error("sketch prefix error out of range");
    }
  }
  return Status::ok();
}

ChunkedSketch order_by_chunk(const Sketch& s) {
  const std::size_t chunks = chunk_count(s);
  // The arc each intermediate section belongs to.
  constexpr std::uint32_t kNoArc = ~std::uint32_t{0};
  std::vector<std::uint32_t> arc_of(s.contours.size(), kNoArc);
  for (std::size_t a = 0; a < s.arcs.size(); ++a) {
    const std::vector<std::uint32_t>& list = s.arcs[a].contours;
    for (std::size_t i = 1; i + 1 < list.size(); ++i) {
      arc_of[list[i]] = static_cast<std::uint32_t>(a);
    }
  }
  std::vector<std::uint32_t> order(s.contours.size());
  std::iota(order.begin(), order.end(), 0u);
  // Stable: chunk 0 keeps the sketch's order.
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const SketchContour &ca = s.contours[a], &cb = s.contours[b];
    if (ca.chunk != cb.chunk || ca.chunk == 0) return ca.chunk < cb.chunk;
    if (arc_of[a] != arc_of[b]) return arc_of[a] < arc_of[b];
    return ca.level < cb.level;
  });
  ChunkedSketch out;
  out.sketch = s;
  std::vector<std::uint32_t> new_index(s.contours.size());
  out.chunk_starts.assign(chunks + 1, s.contours.size());
  for (std::size_t k = order.size(); k-- > 0;) {
    out.chunk_starts[s.contours[order[k]].chunk] = k;
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    new_index[order[k]] = static_cast<std::uint32_t>(k);
    out.sketch.contours[k] = s.contours[order[k]];
    if (s.contours[order[k]].chunk > 0) out.refined_arcs.push_back(arc_of[order[k]]);
  }
  for (SketchNode& n : out.sketch.nodes) {
    for (std::uint32_t& c : n.contours) c = new_index[c];
  }
  for (SketchArc& a : out.sketch.arcs) {
    for (std::uint32_t& c : a.contours) c = new_index[c];
  }
  return out;
}

Sketch base_chunk(const Sketch& ordered, std::size_t contours) {
  Sketch base = ordered;
  base.contours.resize(contours);
  for (SketchArc& a : base.arcs) {
    std::erase_if(a.contours, [contours](std::uint32_t c) { return c >= contours; });
  }
  return base;
}

bool insert_section(Sketch* s, std::uint32_t arc, std::uint32_t c) {
  std::vector<std::uint32_t>& list = s->arcs[arc].contours;
  const std::uint32_t level = s->contours[c].level;
  const auto level_of = [s](std::uint32_t k) { return s->contours[k].level; };
  if (list.size() < 2 || !(level_of(list.front()) < level && level < level_of(list.back()))) {
    return false;
  }
  // Placed by level, on an arc whose sections ascend (as check_chunks asks).
  for (std::size_t i = 1; i < list.size(); ++i) {
    if (!(level_of(list[i - 1]) < level_of(list[i]))) return false;
  }
  // The arc's sections are in ascending level order.
  const auto at =
      std::lower_bound(list.begin(), list.end(), level,
                       [&](std::uint32_t k, std::uint32_t l) { return level_of(k) < l; });
  if (level_of(*at) == level) return false;
  list.insert(at, c);
  return true;
}

}  // namespace ergc::container
