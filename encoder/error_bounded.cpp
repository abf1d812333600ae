#include "encoder/error_bounded.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <utility>

namespace ergc::encoder {
namespace {

// Far points looked at per round: the farthest, which decide where sections go.
constexpr std::size_t kFarPointsPerRound = 512;
// Rounds of section additions at one slice count. Each adds at most one
// section per stretch of an arc, so a fine slicing of one long arc needs
// many (fandisk at 1 %: 64 slices were at 1.96 % after 12 rounds, 1.19 %
// after 14; 192 slices within the target after 16).
constexpr int kMaxRounds = 24;
// A slicing's rounds stop when two rounds of sections brought the distance
// down by less than this factor.
constexpr double kPlateau = 0.95;
// Slice counts tried in a row that give no better sketch before the loop
// stops climbing: no smaller one once a sketch is within the target, no
// closer one before.
constexpr int kPatienceWithin = 2;
constexpr int kPatienceOutside = 4;

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = dot(ab, ab);
  const double t = length2 > 0 ? std::clamp(dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return norm(p - (a + ab * t));
}

double contour_distance(const Vec3& p, const Contour& contour) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = contour.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    best = std::min(best, segment_distance(p, contour.points[i], contour.points[(i + 1) % n]));
  }
  return best;
}

//! Where a contour of the graph sits in the arcs' chains.
struct ChainPlace {
  std::uint32_t contour = 0;
  std::size_t arc = 0, position = 0;
  bool interior = false;  //!< neither end of its arc: a possible intermediate section
};

//! The contours of each level with their place in the chains, so that a far
//! point finds the contour nearest it among the levels around its height.
class ContourLocator {
 public:
  explicit ContourLocator(const ReebGraph& graph) : graph_(graph), by_level_(graph.levels.size()) {
    for (std::size_t a = 0; a < graph.arcs.size(); ++a) {
      const std::vector<std::uint32_t>& chain = graph.arcs[a].contours;
      for (std::size_t i = 0; i < chain.size(); ++i) {
        const Contour& c = graph.contours[chain[i]];
        by_level_[c.level].push_back({chain[i], a, i, i > 0 && i + 1 < chain.size()});
      }
    }
  }

  //! The place of the contour nearest `p` on the two levels around its
  //! height (one at either end of the range).
  std::optional<ChainPlace> nearest(const Vec3& p) const {
    const std::vector<double>& levels = graph_.levels;
    if (levels.empty()) return std::nullopt;
    const double h = dot(p, graph_.direction);
    const std::size_t above = static_cast<std::size_t>(
        std::lower_bound(levels.begin(), levels.end(), h) - levels.begin());
    std::optional<ChainPlace> best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t l = above == 0 ? 0 : above - 1; l <= above && l < levels.size(); ++l) {
      for (const ChainPlace& place : by_level_[l]) {
        const double d = contour_distance(p, graph_.contours[place.contour]);
        if (d < best_distance) best_distance = d, best = place;
      }
    }
    return best;
  }

 private:
  const ReebGraph& graph_;
  std::vector<std::vector<ChainPlace>> by_level_;
};

//! The sections of one slicing as the loop grows them.
struct SectionState {
  //! Per arc: the kept sections (positions in the arc's chain), each with
  //! the round that added it (1 for the first round after the critical
  //! sections alone).
  std::vector<std::map<std::size_t, int>> kept;
  std::vector<std::set<std::size_t>> banned;  // per arc: decoding failed with them
  std::size_t count() const {
    std::size_t n = 0;
    for (const auto& k : kept) n += k.size();
    return n;
  }
  ArcSections sections() const {
    ArcSections out;
    for (const auto& k : kept) {
      std::vector<std::size_t>& positions = out.emplace_back();
      for (const auto& [position, round] : k) positions.push_back(position);
    }
    return out;
  }
};

//! Tags the intermediate sections of `sketch`, built from `state`, with the
//! chunk of a progressive file they go into: one chunk per round that added
//! sections still kept, in the order of the rounds (chunk 0: the critical
//! sections and the graph).
void tag_chunks(const SectionState& state, Sketch* sketch) {
  std::set<int> rounds;
  for (const auto& k : state.kept) {
    for (const auto& [position, round] : k) rounds.insert(round);
  }
  for (std::size_t a = 0; a < state.kept.size() && a < sketch->arcs.size(); ++a) {
    // build_sketch_with lists an arc's kept sections between its ends in
    // position order (the loop keeps interior positions only).
    const std::vector<std::uint32_t>& chain = sketch->arcs[a].contours;
    std::size_t i = 1;
    for (const auto& [position, round] : state.kept[a]) {
      if (i + 1 >= chain.size()) break;
      const auto chunk = std::distance(rounds.begin(), rounds.find(round)) + 1;
      sketch->contours[chain[i++]].chunk = static_cast<std::uint32_t>(chunk);
    }
  }
}

//! One section on every stretch of an arc (between two kept sections) where
//! a far point lies: the contour nearest the farthest of them.
std::vector<std::pair<std::size_t, std::size_t>> sections_for(const std::vector<FarPoint>& far,
                                                              const ContourLocator& locator,
                                                              const SectionState& state) {
  std::vector<std::pair<std::size_t, std::size_t>> added;
  std::set<std::pair<std::size_t, std::size_t>> claimed;  // (arc, kept section below)
  const std::size_t n = std::min(far.size(), kFarPointsPerRound);
  for (std::size_t k = 0; k < n; ++k) {
    const std::optional<ChainPlace> place = locator.nearest(far[k].point);
    if (!place || !place->interior) continue;
    const std::map<std::size_t, int>& kept = state.kept[place->arc];
    if (kept.count(place->position) || state.banned[place->arc].count(place->position)) continue;
    // The stretch: the kept section below it (0 = the arc's lower end).
    const auto next = kept.lower_bound(place->position);
    const std::size_t below = next == kept.begin() ? 0 : std::prev(next)->first;
    if (!claimed.insert({place->arc, below}).second) continue;
    added.emplace_back(place->arc, place->position);
  }
  return added;
}

//! A point on each of `sections` (its first), to find them again in a
//! graph with more levels.
std::vector<Vec3> points_of(const ReebGraph& graph,
                            const std::vector<std::pair<std::size_t, std::size_t>>& sections) {
  std::vector<Vec3> points;
  for (const auto& [arc, position] : sections)
    points.push_back(graph.contours[graph.arcs[arc].contours[position]].points.front());
  return points;
}

//! The intermediate places of `graph` whose contours are nearest `points`:
//! the same contours where a level was added elsewhere.
std::vector<std::pair<std::size_t, std::size_t>> places_of(const std::vector<Vec3>& points,
                                                           const ContourLocator& locator) {
  std::vector<std::pair<std::size_t, std::size_t>> places;
  for (const Vec3& p : points) {
    const std::optional<ChainPlace> place = locator.nearest(p);
    if (place && place->interior) places.emplace_back(place->arc, place->position);
  }
  return places;
}

//! New levels through far points that no intermediate section can reach:
//! those whose nearest contour bounds a node. A level at such a point's
//! height gives the node a boundary contour there, so its region, which only
//! a finer slicing shrank before, ends at the far point. At most one per
//! node (its farthest point), none within a quarter of `spacing` of a level.
std::vector<double> levels_for(const std::vector<FarPoint>& far, const ContourLocator& locator,
                               const ReebGraph& graph, double spacing) {
  std::vector<double> added;
  std::set<std::uint32_t> claimed;
  const std::size_t n = std::min(far.size(), kFarPointsPerRound);
  for (std::size_t k = 0; k < n; ++k) {
    const std::optional<ChainPlace> place = locator.nearest(far[k].point);
    if (!place || place->interior) continue;
    const Arc& arc = graph.arcs[place->arc];
    const std::uint32_t node = place->position == 0 ? arc.lower_node : arc.upper_node;
    if (!claimed.insert(node).second) continue;
    const double h = dot(far[k].point, graph.direction);
    const auto near_level = [&](double level) { return std::abs(level - h) < 0.25 * spacing; };
    if (std::any_of(graph.levels.begin(), graph.levels.end(), near_level) ||
        std::any_of(added.begin(), added.end(), near_level))
      continue;
    added.push_back(h);
  }
  return added;
}

//! The simplification tolerance (absolute) for a graph: `fraction` of the
//! target, at most half the level spacing the slicing asked for.
double simplify_tolerance(const ReebGraph& graph, double target, double fraction) {
  const double tolerance = fraction * target;
  if (graph.levels.size() < 2) return tolerance;
  return std::min(tolerance, kDefaultSimplifyFraction * requested_level_spacing(graph));
}

}  // namespace

const std::vector<int>& slice_ladder() {
  static const std::vector<int> ladder{6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256};
  return ladder;
}

Expected<BoundedSketch> encode_within(double target, double simplify_fraction,
                                      const TopologyReport& topology,
                                      const EncodeSettings& settings, const GraphAtSlices& graph_at,
                                      const SketchMeter& measure) {
  const double diagonal = topology.bounding_box.diagonal();
  std::optional<BoundedSketch> best;  // met, smallest; else closest to the target
  std::size_t trials = 0;
  int since_closer = 0;
  for (int slices : slice_ladder()) {
    auto graph = graph_at(slices, {});
    if (!graph) return graph.status();
    EncodeSettings at = settings;
    if (settings.simplify < 0) {
      at.simplify = simplify_tolerance(*graph, target, simplify_fraction) / diagonal;
    }
    const double spacing = requested_level_spacing(*graph);
    std::vector<std::pair<std::size_t, std::size_t>> last_added;
    SectionState state;
    state.kept.resize(graph->arcs.size());
    state.banned.resize(graph->arcs.size());
    std::optional<ContourLocator> locator(std::in_place, *graph);

    std::optional<BoundedSketch> here;  // the last decodable sketch at this slicing
    ReebGraph here_graph;               // the graph it was made from
    std::size_t added_levels = 0;       // through node regions, so far
    std::vector<double> distances;      // per decoded round
    bool stop_climbing = false;
    for (int round = 0; round < kMaxRounds; ++round) {
      BoundedSketch candidate;
      candidate.sketch = encode_graph(*graph, topology, state.sections(), at, &candidate.report);
      tag_chunks(state, &candidate.sketch);
      // A sketch that already costs more than the best one within the
      // target cannot beat it, nor can anything grown from it; a finer
      // slicing whose bare critical sections cost more cannot either.
      if (best && best->met) {
        auto bytes = measure(candidate.sketch, false, target);
        if (!bytes) return bytes.status();
        if (bytes->bytes >= best->trial.bytes) {
          stop_climbing = round == 0;
          break;
        }
      }
      auto trial = measure(candidate.sketch, true, target);
      if (!trial) return trial.status();
      ++trials;
      if (!trial->decoded) {
        // Undo the sections that broke decoding and never offer them again.
        if (last_added.empty()) break;
        for (const auto& [arc, position] : last_added) {
          state.kept[arc].erase(position);
          state.banned[arc].insert(position);
        }
        last_added.clear();
        continue;
      }
      candidate.trial = std::move(*trial);
      candidate.slices = slices;
      candidate.sections = state.count();
      candidate.added_levels = added_levels;
      candidate.met = candidate.trial.hausdorff <= target;
      const std::vector<FarPoint> far = std::move(candidate.trial.far);
      candidate.trial.far.clear();
      distances.push_back(candidate.trial.hausdorff);
      here = std::move(candidate);
      here_graph = *graph;
      if (here->met) break;
      // Sections stopped helping: what is left lies in the node regions,
      // which only a finer slicing shrinks.
      const std::size_t r = distances.size();
      if (r >= 3 && distances[r - 1] > kPlateau * distances[r - 3]) break;
      last_added = sections_for(far, *locator, state);
      for (const auto& [arc, position] : last_added) state.kept[arc].emplace(position, round + 1);
      const std::vector<double> new_levels = levels_for(far, *locator, *graph, spacing);
      if (!new_levels.empty()) {
        std::vector<double> levels = graph->levels;
        levels.insert(levels.end(), new_levels.begin(), new_levels.end());
        std::sort(levels.begin(), levels.end());
        // A slicing the graph cannot be built at leaves the levels as they were.
        if (auto finer = graph_at(slices, levels)) {
          std::vector<std::pair<std::size_t, std::size_t>> kept;
          std::vector<int> kept_rounds;  // the round that added each
          for (std::size_t a = 0; a < state.kept.size(); ++a) {
            for (const auto& [position, added_in] : state.kept[a]) {
              kept.emplace_back(a, position);
              kept_rounds.push_back(added_in);
            }
          }
          const std::vector<Vec3> kept_points = points_of(*graph, kept);
          const std::vector<Vec3> added_points = points_of(*graph, last_added);
          *graph = std::move(*finer);
          added_levels += new_levels.size();
          locator.emplace(*graph);
          state = SectionState{};
          state.kept.resize(graph->arcs.size());
          state.banned.resize(graph->arcs.size());
          for (std::size_t i = 0; i < kept_points.size(); ++i) {
            const std::optional<ChainPlace> place = locator->nearest(kept_points[i]);
            if (place && place->interior)
              state.kept[place->arc].emplace(place->position, kept_rounds[i]);
          }
          last_added = places_of(added_points, *locator);
          continue;
        }
      }
      if (last_added.empty()) break;
    }
    if (stop_climbing) {
      if (++since_closer >= kPatienceWithin) break;
      continue;
    }
    const int patience = best && best->met ? kPatienceWithin : kPatienceOutside;
    if (!here) {
      if (++since_closer >= patience && best) break;
      continue;
    }
    here->graph = std::move(here_graph);
    const bool better = !best ||
                        (here->met && (!best->met || here->trial.bytes < best->trial.bytes)) ||
                        (!here->met && !best->met && here->trial.hausdorff < best->trial.hausdorff);
    since_closer = better ? 0 : since_closer + 1;
    if (better) best = std::move(here);
    if (since_closer >= (best->met ? kPatienceWithin : kPatienceOutside)) break;
  }
  if (!best) return internal_error("no slicing of the mesh gave a sketch that decodes");
  best->trials = trials;
  return std::move(*best);
}

}  // namespace ergc::encoder
