#include "compare/mesh_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

namespace ergc::mesh_compare {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle3 = K::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle3>::const_iterator>;
using Traits = CGAL::AABB_traits<K, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;
using Nearest = Tree::Point_and_primitive_id;

using Vector = K::Vector_3;

Point to_point(const Vec3& p) { return {p.x, p.y, p.z}; }

// Of a non-degenerate triangle.
Vector unit_normal(const Triangle3& t) {
  const Vector n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
  return n / std::sqrt(n.squared_length());
}

// The angle between two unit vectors, in degrees.
double angle_deg(const Vector& u, const Vector& v) {
  return std::acos(std::clamp(u * v, -1.0, 1.0)) * (180.0 / 3.14159265358979323846);
}

// The non-degenerate triangles of `m`; `reversed` (per triangle of `m`, or
// empty) is narrowed to them in `kept_reversed`.
std::vector<Triangle3> triangles_of(const Mesh& m, const std::vector<std::uint8_t>& reversed = {},
                                    std::vector<std::uint8_t>* kept_reversed = nullptr) {
  std::vector<Triangle3> out;
  out.reserve(m.triangles.size());
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const Triangle& t = m.triangles[i];
    Triangle3 tri(to_point(m.positions[t[0]]), to_point(m.positions[t[1]]),
                  to_point(m.positions[t[2]]));
    if (tri.is_degenerate()) continue;
    out.push_back(tri);
    if (kept_reversed && !reversed.empty()) kept_reversed->push_back(reversed[i]);
  }
  return out;
}

// Every referenced vertex (every `vertex_stride`-th of them), then `count`
// points uniform by area. `area_normals`, when given, receives the unit
// normal of the triangle of each area sample, turned where `reversed` (per
// triangle of `tris`, or empty) says (the vertices come first and have
// none: they are not counted in the normal deviation).
std::vector<Point> samples_of(const Mesh& m, const std::vector<Triangle3>& tris, std::size_t count,
                              std::size_t vertex_stride = 1,
                              std::vector<Vector>* area_normals = nullptr,
                              const std::vector<std::uint8_t>& reversed = {}) {
  std::vector<Point> out;
  std::vector<char> used(m.positions.size(), 0);
  for (const Triangle& t : m.triangles) {
    for (VertexIndex v : t) used[v] = 1;
  }
  std::size_t seen = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    if (used[v] && seen++ % vertex_stride == 0) out.push_back(to_point(m.positions[v]));
  }
  std::vector<double> cumulative;
  cumulative.reserve(tris.size());
  double total = 0;
  for (const Triangle3& t : tris) cumulative.push_back(total += std::sqrt(t.squared_area()));
  std::mt19937_64 random(20240613);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t k = 0; k < count && total > 0; ++k) {
    const double pick = unit(random) * total;
    const std::size_t i = std::min<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
        tris.size() - 1);
    double r1 = unit(random), r2 = unit(random);
    if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
    const Triangle3& t = tris[i];
    out.push_back(t[0] + (t[1] - t[0]) * r1 + (t[2] - t[0]) * r2);
    if (area_normals != nullptr) {
      area_normals->push_back(!reversed.empty() && reversed[i] ? -unit_normal(t) : unit_normal(t));
    }
  }
  return out;
}

// The squared distance from `p` to `box`, 0 inside it.
inline double squared_distance_to_box(const Point& p, const CGAL::Bbox_3& box) {
  const auto gap = [](double v, double lo, double hi) {
    return v < lo ? lo - v : (v > hi ? v - hi : 0.0);
  };
  const double x = gap(p.x(), box.xmin(), box.xmax());
  const double y = gap(p.y(), box.ymin(), box.ymax());
  const double z = gap(p.z(), box.zmin(), box.zmax());
  return x * x + y * y + z * z;
}

// The point of triangle `t` nearest to `p`, by the Voronoi regions of its
// corners and edges (Ericson, "Real-Time Collision Detection", 5.1.5).
Point closest_on_triangle(const Triangle3& t, const Point& p) {
  const Point &a = t[0], &b = t[1], &c = t[2];
  const Vector ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab * ap, d2 = ac * ap;
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector bp = p - b;
  const double d3 = ab * bp, d4 = ac * bp;
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vector cp = p - c;
  const double d5 = ab * cp, d6 = ac * cp;
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    // A needle whose area rounds to nothing: the nearest point of its sides.
    const auto on_segment = [&p](const Point& s, const Point& e) {
      const Vector d = e - s;
      const double length2 = d * d;
      const double t = length2 > 0 ? std::clamp(((p - s) * d) / length2, 0.0, 1.0) : 0.0;
      return s + d * t;
    };
    const std::array<Point, 3> sides{on_segment(a, b), on_segment(b, c), on_segment(c, a)};
    return *std::min_element(sides.begin(), sides.end(), [&p](const Point& x, const Point& y) {
      return CGAL::squared_distance(p, x) < CGAL::squared_distance(p, y);
    });
  }
  return a + ab * (vb / sum) + ac * (vc / sum);
}

// The nearest point of a tree's triangles to a query, as traversal traits
// for CGAL's AABB_tree::traversal_with_priority. CGAL's own search
// (closest_point_and_primitive) visits a node's children left first and
// tests each box against the sphere with a filtered predicate; this one
// visits the nearer box first, so the sphere shrinks sooner, and tests
// boxes by their squared distance in doubles. Boxes are pruned a relative
// 1e-12 late, well beyond that test's rounding, so no triangle nearer than
// the answer is skipped: the distances are those of CGAL's search but for
// the last bits of the closest point (and at an exact tie the point found
// may be the other one). With Ericson's closest point rather than CGAL's
// projection, `ergc compare` of horse.ply against its sketch takes 0.95 s
// instead of 1.2 s on one core.
class NearestFirst {
 public:
  using Priority = double;
  using Node = CGAL::AABB_node<Traits>;

  NearestFirst(const Point& query, const Nearest& start)
      : best_(start), best_squared_(CGAL::squared_distance(query, start.first)) {}

  bool go_further() const { return true; }
  void intersection(const Point& query, const Primitive& primitive) {
    const Point p = closest_on_triangle(primitive.datum(), query);
    const double squared = CGAL::squared_distance(query, p);
    if (squared < best_squared_) {
      best_ = {p, primitive.id()};
      best_squared_ = squared;
    }
  }
  bool do_intersect(const Point& query, const Node& node) const {
    return do_intersect_with_priority(query, node).first;
  }
  std::pair<bool, Priority> do_intersect_with_priority(const Point& query, const Node& node) const {
    const double squared = squared_distance_to_box(query, node.bbox());
    return {squared <= best_squared_ * (1 + 1e-12), -squared};
  }
  const Nearest& nearest() const { return best_; }
  double squared_distance() const { return best_squared_; }

 private:
  Nearest best_;
  double best_squared_;
};

// A surface's triangles (in a frame) and their tree. Not movable once
// built: the tree points into the triangles.
struct Surface {
  std::vector<Triangle3> triangles;
  std::vector<std::uint8_t> reversed;  // per triangle: its normal points the other way (or empty)
  Tree tree;
};

// One side of a distance: a surface, which sides sampled differently may
// share, its samples with the normals of the area samples, and the
// samples' order along a Hilbert curve (the order they are queried in).
struct Side {
  std::shared_ptr<const Surface> surface;
  std::vector<Point> samples;
  std::vector<Vector> normals;
  std::vector<std::size_t> order;
};

// One batch of distance queries: the samples of `from` against the tree
// of `to`. With `normals`, the angle between each area sample's normal and
// the nearest triangle's is found too.
struct QuerySet {
  const Side* from;
  const Side* to;
  bool normals = false;
  //! When positive, a point within this distance of the answer to the
  //! point before it is given that distance, an upper bound of its own,
  //! instead of being searched for: for a caller that needs exact values
  //! only above it.
  double exact_above = 0;
  //! Only the largest distance is wanted: a point within the largest
  //! distance found so far in its chunk of the answer to the point before it
  //! cannot raise it, and is given that bound instead of being searched for.
  bool largest_only = false;
};

// What distances() finds for one query set, per point in index order.
struct Answers {
  std::vector<double> distance;
  std::vector<double> angle_deg;  // per area sample, when the set has normals
};

// The indices of `points` along a Hilbert curve through them (CGAL's
// median-policy sort, which is deterministic).
std::vector<std::size_t> hilbert_order(const std::vector<Point>& points) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  using Traits =
      CGAL::Spatial_sort_traits_adapter_3<K, CGAL::Pointer_property_map<Point>::const_type>;
  CGAL::hilbert_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(points)));
  return order;
}

// The distance of every sample of each set to its tree, answered by
// `threads` workers taking fixed chunks of the samples' Hilbert order in
// turn. Each search starts from the answer to the sample before it in its
// chunk, a nearby point of the surface, so its sphere starts small: about
// three times faster than independent queries on a 100k-triangle mesh,
// with the same distances (the nearest point does not depend on where the
// search starts). Chunks start afresh, so the result is the same for any
// number of threads. The calling thread reports progress meanwhile.
std::vector<Answers> distances(const std::vector<QuerySet>& sets, unsigned threads,
                               const std::function<void(double)>& on_progress) {
  constexpr std::size_t kChunk = 1024;
  struct Chunk {
    std::size_t set, begin, end;
  };
  std::vector<Answers> out;
  std::vector<Chunk> chunks;
  std::size_t total = 0;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const std::size_t n = sets[s].from->samples.size();
    Answers& answers = out.emplace_back();
    answers.distance.assign(n, 0.0);
    if (sets[s].normals) answers.angle_deg.assign(sets[s].from->normals.size(), 0.0);
    for (std::size_t i = 0; i < n; i += kChunk) chunks.push_back({s, i, std::min(n, i + kChunk)});
    total += n;
  }
  std::atomic<std::size_t> next{0}, answered{0};
  std::mutex mutex;
  std::condition_variable all_done;
  std::size_t workers_left = threads;
  const auto work = [&] {
    for (std::size_t c = next++; c < chunks.size(); c = next++) {
      const Chunk& chunk = chunks[c];
      const QuerySet& set = sets[chunk.set];
      const std::vector<Point>& points = set.from->samples;
      const std::vector<std::size_t>& order = set.from->order;
      const Tree& tree = set.to->surface->tree;
      const std::vector<Vector>* normals = set.normals ? &set.from->normals : nullptr;
      const std::size_t first_area_sample = normals ? points.size() - normals->size() : 0;
      Answers& answers = out[chunk.set];
      double skip_within_squared = set.exact_above * set.exact_above;
      // Any point of the surface starts the first search: the nearer box
      // first, it soon finds a close one (CGAL's kd-tree of hints is not built).
      Nearest nearest = tree.any_reference_point_and_id();
      for (std::size_t i = chunk.begin; i < chunk.end; ++i) {
        const std::size_t k = order[i];
        const Point& p = points[k];
        const double bound = CGAL::squared_distance(p, nearest.first);
        if (bound <= skip_within_squared) {
          answers.distance[k] = std::sqrt(bound);
          continue;
        }
        NearestFirst search(p, nearest);
        tree.traversal_with_priority(p, search);
        nearest = search.nearest();
        answers.distance[k] = std::sqrt(search.squared_distance());
        if (set.largest_only) {
          skip_within_squared = std::max(skip_within_squared, search.squared_distance());
        }
        if (normals && k >= first_area_sample) {
          const std::size_t t =
              static_cast<std::size_t>(nearest.second - set.to->surface->triangles.begin());
          const Vector n = unit_normal(*nearest.second);
          answers.angle_deg[k - first_area_sample] = angle_deg(
              (*normals)[k - first_area_sample],
              set.to->surface->reversed.empty() || !set.to->surface->reversed[t] ? n : -n);
        }
      }
      answered += chunk.end - chunk.begin;
    }
    std::lock_guard lock(mutex);
    if (--workers_left == 0) all_done.notify_one();
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
  {
    std::unique_lock lock(mutex);
    while (!all_done.wait_for(lock, std::chrono::milliseconds(100),
                              [&] { return workers_left == 0; })) {
      if (on_progress && total > 0) on_progress(static_cast<double>(answered) / total);
    }
  }
  for (std::thread& t : pool) t.join();
  return out;
}

// Largest and summed value, the sum taken per fixed chunk of 4,096 values
// in index order and the chunks added in order (as ergc 0.4 did, so that
// compare's mean keeps its last digits).
std::array<double, 2> largest_and_sum(const std::vector<double>& d) {
  constexpr std::size_t kSumChunk = 4096;
  double largest = 0, total = 0;
  for (std::size_t begin = 0; begin < d.size(); begin += kSumChunk) {
    double sum = 0;
    for (std::size_t i = begin; i < std::min(d.size(), begin + kSumChunk); ++i) {
      largest = std::max(largest, d[i]);
      sum += d[i];
    }
    total += sum;
  }
  return {largest, total};
}

unsigned worker_count() { return std::clamp(std::thread::hardware_concurrency(), 1u, 16u); }

// Where the distances are computed: centred near a box and scaled by a
// power of two that brings its largest side near 1. The scale is exact and
// the shift loses only what the coordinates cannot tell apart, and in this
// frame every constructed point and squared distance stays a normal double,
// however small or far from the origin the shapes are (at tiny scales CGAL's
// sampling and distance filters otherwise made infinities and NaNs, which
// GMP's exact fallback answers with SIGFPE). The centre is the box's,
// rounded to a multiple of the scale: a box grown a little (a decoded
// surface bulging out of the original's) keeps the same frame, so
// ReferenceDistance can reuse the original's samples and tree for it.
struct Frame {
  Vec3 center;
  int exponent = 0;  // coordinates are multiplied by 2^-exponent

  //! Without `shift`, only the exact scaling: for exact predicates, which a
  //! rounded shift could turn from touching to crossing.
  explicit Frame(const BoundingBox& box, bool shift = true) {
    if (box.empty()) return;
    const Vec3 side = box.max - box.min;
    const double largest = std::max({side.x, side.y, side.z});
    if (largest > 0) exponent = std::ilogb(largest);
    if (shift) {
      const Vec3 middle = box.min * 0.5 + box.max * 0.5;
      // (A coordinate too large for its box's scale, beyond what mesh
      // readers accept, keeps the exact middle.)
      const auto rounded = [&](double c) {
        const double r = std::ldexp(std::nearbyint(std::ldexp(c, -exponent)), exponent);
        return std::isfinite(r) ? r : c;
      };
      center = {rounded(middle.x), rounded(middle.y), rounded(middle.z)};
    }
  }
  //! The frame of two meshes with boxes `a` and `b`: that of the box of both.
  static Frame of_both(BoundingBox a, const BoundingBox& b) {
    a.cover(b);
    return Frame(a);
  }
  bool operator==(const Frame& o) const { return center == o.center && exponent == o.exponent; }
  Mesh apply(const Mesh& mesh) const {
    Mesh out = mesh;
    for (Vec3& p : out.positions) {
      const Vec3 d = p - center;
      p = {std::ldexp(d.x, -exponent), std::ldexp(d.y, -exponent), std::ldexp(d.z, -exponent)};
    }
    return out;
  }
  double length_back(double length) const { return std::ldexp(length, exponent); }
  Vec3 point_back(const Vec3& p) const {
    return center +
           Vec3{std::ldexp(p.x, exponent), std::ldexp(p.y, exponent), std::ldexp(p.z, exponent)};
  }
};

void build_tree(Tree& tree, const std::vector<Triangle3>& tris) {
  tree.insert(tris.begin(), tris.end());
  tree.build();
}

//! Every k-th vertex so that about `max_samples` of `vertices` are sampled
//! (0: every one).
std::size_t vertex_stride(std::size_t vertices, std::size_t max_samples) {
  return max_samples == 0 ? 1
                          : std::max<std::size_t>(1, (vertices + max_samples - 1) / max_samples);
}

// Fills `side` with the samples of `framed`, whose triangles and tree
// `surface` holds: every `vertex_stride`-th vertex, `area_samples` by
// area, with their normals when asked.
void sample(Side& side, std::shared_ptr<const Surface> surface, const Mesh& framed,
            std::size_t area_samples, std::size_t vertex_stride, bool normals) {
  side.surface = std::move(surface);
  const Surface& s = *side.surface;
  side.samples = samples_of(framed, s.triangles, area_samples, vertex_stride,
                            normals ? &side.normals : nullptr, s.reversed);
  side.order = hilbert_order(side.samples);
}

// Fills `side` from `framed`: its triangles, their tree, and its samples
// (as sample() takes them, normals turned where `reversed` says: per
// triangle of `framed`, or empty). False when it has no triangle of
// non-zero area.
bool prepare(Side& side, const Mesh& framed, std::size_t area_samples,
             std::size_t vertex_stride = 1, bool normals = true,
             const std::vector<std::uint8_t>& reversed = {}) {
  auto surface = std::make_shared<Surface>();
  surface->triangles = triangles_of(framed, reversed, &surface->reversed);
  if (surface->triangles.empty()) return false;
  build_tree(surface->tree, surface->triangles);
  sample(side, std::move(surface), framed, area_samples, vertex_stride, normals);
  return true;
}

// What mesh_distance reports for two prepared sides, in their frame.
DistanceReport report_of(const Side& a, const Side& b,
                         const std::function<void(double)>& on_progress) {
  const std::vector<Answers> sides = distances(
      {{&a, &b, !a.normals.empty()}, {&b, &a, !b.normals.empty()}}, worker_count(), on_progress);
  const std::array<double, 2> ab = largest_and_sum(sides[0].distance);
  const std::array<double, 2> ba = largest_and_sum(sides[1].distance);
  DistanceReport r;
  r.a_to_b = ab[0];
  r.b_to_a = ba[0];
  r.hausdorff = std::max(ab[0], ba[0]);
  r.samples = a.samples.size() + b.samples.size();
  r.mean = (ab[1] + ba[1]) / static_cast<double>(r.samples);
  if (!a.normals.empty() && !b.normals.empty()) {
    r.normal_deviation_deg =
        0.5 * (largest_and_sum(sides[0].angle_deg)[1] / static_cast<double>(a.normals.size()) +
               largest_and_sum(sides[1].angle_deg)[1] / static_cast<double>(b.normals.size()));
  }
  return r;
}

DistanceReport length_back(DistanceReport r, const Frame& frame) {
  for (double* length : {&r.hausdorff, &r.a_to_b, &r.b_to_a, &r.mean}) {
    *length = frame.length_back(*length);
  }
  return r;
}

// prepare() of both meshes, with every vertex: false when either has no
// triangle of non-zero area. The sides are independent, so they are
// prepared side by side (the larger mesh's tree is most of the time spent
// before the queries).
bool prepare_both(Side& sa, const Mesh& a, Side& sb, const Mesh& b, std::size_t area_samples,
                  bool normals, const ReversedNormals& reversed = {}) {
  bool has_a = false, has_b = false;
  if (worker_count() > 1) {
    std::thread other([&] { has_b = prepare(sb, b, area_samples, 1, normals, reversed.b); });
    has_a = prepare(sa, a, area_samples, 1, normals, reversed.a);
    other.join();
  } else {
    has_a = prepare(sa, a, area_samples, 1, normals, reversed.a);
    has_b = prepare(sb, b, area_samples, 1, normals, reversed.b);
  }
  return has_a && has_b;
}

Expected<DistanceReport> distance_in_frame(const Mesh& a, const Mesh& b,
                                           std::size_t samples_per_mesh,
                                           const std::function<void(double)>& on_progress,
                                           const ReversedNormals& reversed) {
  Side sa, sb;
  if (!prepare_both(sa, a, sb, b, samples_per_mesh, true, reversed)) {
    return usage_error("compare: both meshes need a triangle of non-zero area");
  }
  return report_of(sa, sb, on_progress);
}

}  // namespace

struct ReferenceMeter::State {
  Frame frame;
  Side side;  // without normals
  std::size_t area_samples = 0;
  std::size_t max_vertex_samples = 0;
  explicit State(const BoundingBox& box) : frame(box) {}
};

ReferenceMeter::ReferenceMeter(std::unique_ptr<State> state) : state_(std::move(state)) {}
ReferenceMeter::ReferenceMeter(ReferenceMeter&&) noexcept = default;
ReferenceMeter& ReferenceMeter::operator=(ReferenceMeter&&) noexcept = default;
ReferenceMeter::~ReferenceMeter() = default;

Expected<ReferenceMeter> ReferenceMeter::build(const Mesh& reference, std::size_t area_samples,
                                               std::size_t max_vertex_samples) {
  auto state = std::make_unique<State>(reference.bounding_box());
  const Mesh framed = state->frame.apply(reference);
  if (!prepare(state->side, framed, area_samples,
               vertex_stride(framed.positions.size(), max_vertex_samples), false)) {
    return usage_error("compare: the reference needs a triangle of non-zero area");
  }
  state->area_samples = area_samples;
  state->max_vertex_samples = max_vertex_samples;
  return ReferenceMeter(std::move(state));
}

Expected<Measurement> ReferenceMeter::measure(const Mesh& mesh, double threshold,
                                              std::size_t max_far) const {
  const State& s = *state_;
  const Mesh framed = s.frame.apply(mesh);
  Side other;
  if (!prepare(other, framed, s.area_samples,
               vertex_stride(framed.positions.size(), s.max_vertex_samples), false)) {
    return usage_error("compare: the mesh needs a triangle of non-zero area");
  }
  const std::vector<Point>& own = other.samples;
  // Only distances above the threshold are wanted exactly: most samples
  // lie closer than that to the answer to the sample before them, and are
  // not searched for (horse: a measurement 250 -> 50 ms).
  const double scaled_threshold = std::ldexp(threshold, -s.frame.exponent);
  const std::vector<Answers> sides = distances(
      {{&s.side, &other, false, scaled_threshold}, {&other, &s.side, false, scaled_threshold}},
      worker_count(), {});
  const std::vector<double>& to_mesh = sides[0].distance;
  const std::vector<double>& to_reference = sides[1].distance;

  Measurement m;
  const auto collect = [&](const std::vector<Point>& points, const std::vector<double>& d,
                           bool on_reference, double* largest) {
    for (std::size_t i = 0; i < d.size(); ++i) {
      *largest = std::max(*largest, d[i]);
      if (d[i] > scaled_threshold) {
        const Point& p = points[i];
        m.far.push_back({Vec3{p.x(), p.y(), p.z()}, d[i], on_reference});
      }
    }
  };
  collect(s.side.samples, to_mesh, true, &m.reference_to_mesh);
  collect(own, to_reference, false, &m.mesh_to_reference);
  m.reference_to_mesh = s.frame.length_back(m.reference_to_mesh);
  m.mesh_to_reference = s.frame.length_back(m.mesh_to_reference);
  const auto farther = [](const FarSample& a, const FarSample& b) {
    return a.distance > b.distance;
  };
  if (m.far.size() > max_far) {
    std::partial_sort(m.far.begin(), m.far.begin() + static_cast<std::ptrdiff_t>(max_far),
                      m.far.end(), farther);
    m.far.resize(max_far);
  } else {
    std::sort(m.far.begin(), m.far.end(), farther);
  }
  for (FarSample& f : m.far) {
    f.distance = s.frame.length_back(f.distance);
    f.point = s.frame.point_back(f.point);
  }
  return m;
}

Expected<double> hausdorff_distance(const Mesh& a, const Mesh& b, std::size_t samples_per_mesh) {
  const Frame frame = Frame::of_both(a.bounding_box(), b.bounding_box());
  Side sa, sb;
  if (!prepare_both(sa, frame.apply(a), sb, frame.apply(b), samples_per_mesh, false)) {
    return usage_error("compare: both meshes need a triangle of non-zero area");
  }
  // A lower bound first, from every kSeedStride-th sample along each
  // Hilbert order: no sample within it of the answer to the sample before
  // it can be the farthest, and many are (fertility's decimation check:
  // 240M instructions of queries instead of 600M).
  constexpr std::size_t kSeedStride = 64;
  double seed_squared = 0;
  for (const auto& [from, to] : {std::pair{&sa, &sb}, std::pair{&sb, &sa}}) {
    const Tree& tree = to->surface->tree;
    Nearest nearest = tree.any_reference_point_and_id();
    for (std::size_t i = 0; i < from->order.size(); i += kSeedStride) {
      const Point& p = from->samples[from->order[i]];
      NearestFirst search(p, nearest);
      tree.traversal_with_priority(p, search);
      nearest = search.nearest();
      seed_squared = std::max(seed_squared, search.squared_distance());
    }
  }
  const double seed = std::sqrt(seed_squared);
  const std::vector<Answers> sides =
      distances({{&sa, &sb, false, seed, true}, {&sb, &sa, false, seed, true}}, worker_count(), {});
  return frame.length_back(
      std::max(largest_and_sum(sides[0].distance)[0], largest_and_sum(sides[1].distance)[0]));
}

Expected<DistanceReport> mesh_distance(const Mesh& a, const Mesh& b, std::size_t samples_per_mesh,
                                       const std::function<void(double)>& on_progress,
                                       const ReversedNormals& reversed) {
  const Frame frame = Frame::of_both(a.bounding_box(), b.bounding_box());
  Expected<DistanceReport> r =
      distance_in_frame(frame.apply(a), frame.apply(b), samples_per_mesh, on_progress, reversed);
  if (!r) return r;
  return length_back(*r, frame);
}

struct ReferenceDistance::State {
  const Mesh& reference;
  BoundingBox box;
  Frame frame;
  std::size_t samples_per_mesh;
  Side side;
  State(const Mesh& mesh, std::size_t samples)
      : reference(mesh), box(mesh.bounding_box()), frame(box), samples_per_mesh(samples) {}
};

ReferenceDistance::ReferenceDistance(std::unique_ptr<State> state) : state_(std::move(state)) {}
ReferenceDistance::ReferenceDistance(ReferenceDistance&&) noexcept = default;
ReferenceDistance& ReferenceDistance::operator=(ReferenceDistance&&) noexcept = default;
ReferenceDistance::~ReferenceDistance() = default;

Expected<ReferenceDistance> ReferenceDistance::build(const Mesh& reference,
                                                     std::size_t samples_per_mesh) {
  auto state = std::make_unique<State>(reference, samples_per_mesh);
  if (!prepare(state->side, state->frame.apply(reference), samples_per_mesh)) {
    return usage_error("compare: both meshes need a triangle of non-zero area");
  }
  return ReferenceDistance(std::move(state));
}

Expected<ReferenceMeter> ReferenceMeter::build(const ReferenceDistance& exact,
                                               std::size_t area_samples,
                                               std::size_t max_vertex_samples) {
  const ReferenceDistance::State& e = *exact.state_;
  auto state = std::make_unique<State>(e.box);
  const Mesh framed = state->frame.apply(e.reference);
  sample(state->side, e.side.surface, framed, area_samples,
         vertex_stride(framed.positions.size(), max_vertex_samples), false);
  state->area_samples = area_samples;
  state->max_vertex_samples = max_vertex_samples;
  return ReferenceMeter(std::move(state));
}

Expected<DistanceReport> ReferenceDistance::measure(const Mesh& mesh) const {
  const State& s = *state_;
  // mesh_distance's frame is that of both boxes; when it is not the
  // reference's own, the reference's side differs.
  if (!(Frame::of_both(s.box, mesh.bounding_box()) == s.frame)) {
    return mesh_distance(s.reference, mesh, s.samples_per_mesh);
  }
  Side other;
  if (!prepare(other, s.frame.apply(mesh), s.samples_per_mesh)) {
    return usage_error("compare: both meshes need a triangle of non-zero area");
  }
  return length_back(report_of(s.side, other, {}), s.frame);
}

namespace {

//! `mesh` as a CGAL surface mesh, in `frame`; empty when it is not a polygon mesh.
std::optional<CGAL::Surface_mesh<Point>> surface_mesh_of(const Mesh& mesh, const Frame& frame) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  const Mesh framed = frame.apply(mesh);
  std::vector<Point> points;
  points.reserve(framed.positions.size());
  for (const Vec3& p : framed.positions) points.push_back(to_point(p));
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) faces.push_back({t[0], t[1], t[2]});
  if (!PMP::is_polygon_soup_a_polygon_mesh(faces)) return std::nullopt;
  CGAL::Surface_mesh<Point> sm;
  PMP::polygon_soup_to_polygon_mesh(points, faces, sm);
  return sm;
}

}  // namespace

Expected<double> bounded_hausdorff(const Mesh& a, const Mesh& b, double error_bound) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  const Frame frame = Frame::of_both(a.bounding_box(), b.bounding_box());
  const auto sa = surface_mesh_of(a, frame), sb = surface_mesh_of(b, frame);
  if (!sa || !sb || sa->is_empty() || sb->is_empty()) {
    return usage_error("compare: the bounded Hausdorff distance needs two polygon meshes");
  }
  const double scaled_bound = std::ldexp(error_bound, -frame.exponent);
  const double d =
      PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(*sa, *sb, scaled_bound);
  return frame.length_back(d);
}

std::optional<bool> self_intersects(const Mesh& mesh) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  try {
    const auto sm = surface_mesh_of(mesh, Frame(mesh.bounding_box(), false));
    if (!sm) return std::nullopt;
    return PMP::does_self_intersect<CGAL::Parallel_if_available_tag>(*sm);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace ergc::mesh_compare
