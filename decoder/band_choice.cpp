#include "decoder/band_choice.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>
#include <utility>

#include "decoder/patch_crossing.h"
#include "decoder/tiling.h"
#include "decoder/untangle.h"

namespace ergc::decoder {
namespace {

// Up to how many pairs of ring points a band's geometry is kept for its
// retilings (three doubles each).
constexpr std::size_t kMaxGeometryPairs = std::size_t{1} << 20;

}  // namespace

BandChoice::BandChoice(const SurfaceUnderConstruction& surface, const Vec3& up,
                       std::span<const Vec3> contour_crossings, DecodeStats& stats)
    : surface_(surface), up_(up), contour_crossings_(contour_crossings), stats_(stats) {}

bool BandChoice::tile_untangled(const std::vector<VertexIndex>& a,
                                const std::vector<VertexIndex>& b,
                                std::span<const Triangle> also_around, std::vector<Triangle>& out) {
  const std::vector<Vec3>& positions = surface_.positions();
  std::vector<Triangle> band;
  tile_band(positions, a, b, band);
  std::vector<Triangle> around = surface_.triangles_near(bounding_box(positions, band));
  around.insert(around.end(), also_around.begin(), also_around.end());
  bool clean = !patch_crosses(positions, band, around);
  if (!clean) {
    const bool self_crossing = patch_crosses(positions, band, {});
    // The other tilings are all tested against the same triangles.
    SurfaceAround prepared(positions, around);
    if (auto other = untangled_band(a, b, around, prepared, self_crossing)) {
      band = std::move(other->band);
      ++stats_.retiled_bands;
      stats_.closed_fingers += other->closed_fingers ? 1 : 0;
      clean = other->clean;
    }
  }
  out.insert(out.end(), band.begin(), band.end());
  return clean;
}

std::optional<BandChoice::Retiled> BandChoice::untangled_band(const std::vector<VertexIndex>& a,
                                                              const std::vector<VertexIndex>& b,
                                                              const std::vector<Triangle>& around,
                                                              SurfaceAround& prepared,
                                                              bool self_clean_will_do) {
  const std::vector<Vec3>& positions = surface_.positions();
  std::optional<Retiled> chosen;
  // Keeps `band` if it is clean (then the answer: true) or the first that
  // does not cross itself, when that will do.
  const auto consider = [&](std::vector<Triangle>& band, bool closed_fingers) {
    const bool clean = !prepared.crossed_by(band);
    if (clean || (self_clean_will_do && !chosen && !patch_crosses(positions, band, {})))
      chosen = Retiled{std::move(band), clean, closed_fingers};
    return clean;
  };
  const std::size_t m = a.size();
  // The rings' lengths and areas, found at the first tiling that reads
  // them, unless there are too many pairs to keep.
  std::optional<BandGeometry> geometry;
  for (const BandCriterion criterion :
       {BandCriterion::kArea, BandCriterion::kParameter, BandCriterion::kLength}) {
    // The alignment starts at a's first vertex, or a quarter, a half or
    // three quarters of the way round.
    for (std::size_t quarter = 0; quarter < 4; ++quarter) {
      if (criterion == BandCriterion::kArea && quarter == 0) continue;  // the default
      if (retile_budget_ == 0) return chosen;
      --retile_budget_;
      std::vector<VertexIndex> rotated = a;
      std::rotate(rotated.begin(), rotated.begin() + static_cast<std::ptrdiff_t>(quarter * m / 4),
                  rotated.end());
      if (!geometry && criterion != BandCriterion::kParameter && m * b.size() <= kMaxGeometryPairs)
        geometry.emplace(positions, a, b);
      std::vector<Triangle> band;
      tile_band(positions, rotated, b, band, criterion, geometry ? &*geometry : nullptr);
      if (consider(band, false)) return chosen;
    }
  }
  // Last, the default tiling with the rings' thin fingers closed.
  if (retile_budget_ == 0) return chosen;
  if (auto zipped = zipped_band(a, b, around)) {
    --retile_budget_;
    consider(*zipped, true);
  }
  return chosen;
}

double BandChoice::reach_of_crossings(const std::vector<Triangle>& band) const {
  double reach = 0;
  for (const Vec3& p : crossing_points(surface_.positions(), band)) {
    double nearest = HUGE_VAL;
    for (const Vec3& q : contour_crossings_) nearest = std::min(nearest, norm(p - q));
    reach = std::max(reach, nearest);
  }
  return reach;
}

std::optional<std::vector<Triangle>> BandChoice::zipped_band(
    const std::vector<VertexIndex>& a, const std::vector<VertexIndex>& b,
    std::span<const Triangle> beside) const {
  const std::vector<Vec3>& positions = surface_.positions();
  const double width = 2 * std::abs(median_height(a) - median_height(b));
  const std::optional<ZippedRing> za = zip_fingers(positions, a, width);
  const std::vector<VertexIndex> b_back(b.rbegin(), b.rend());
  const std::optional<ZippedRing> zb = zip_fingers(positions, b_back, width);
  if (!za && !zb) return std::nullopt;
  std::vector<Triangle> band;
  if (za) band = za->ladder;
  if (zb) band.insert(band.end(), zb->ladder.begin(), zb->ladder.end());
  // The ladders' rungs are new edges; the rings' own are shared anyway.
  std::unordered_set<std::uint64_t> own, near;
  for (const std::vector<VertexIndex>* ring : {&a, &b})
    for (std::size_t i = 0; i < ring->size(); ++i)
      own.insert(edge_key((*ring)[i], (*ring)[(i + 1) % ring->size()]));
  for (const Triangle& t : beside)
    for (int i = 0; i < 3; ++i) near.insert(edge_key(t[i], t[(i + 1) % 3]));
  for (const Triangle& t : band) {
    for (int i = 0; i < 3; ++i) {
      const std::uint64_t key = edge_key(t[i], t[(i + 1) % 3]);
      if (!own.count(key) && (surface_.has_edge(t[i], t[(i + 1) % 3]) || near.count(key)))
        return std::nullopt;
    }
  }
  std::vector<VertexIndex> upper = zb ? zb->ring : b_back;
  std::reverse(upper.begin(), upper.end());
  tile_band(positions, za ? za->ring : a, upper, band);
  return band;
}

double BandChoice::median_height(const std::vector<VertexIndex>& ring) const {
  std::vector<double> h;
  h.reserve(ring.size());
  for (const VertexIndex v : ring) h.push_back(dot(surface_.positions()[v], up_));
  std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(h.size() / 2), h.end());
  return h[h.size() / 2];
}

}  // namespace ergc::decoder
