#include "api/decode_decimation.h"

#include <cmath>
#include <utility>

#include "compare/mesh_distance.h"
#include "decoder/decimation.h"

namespace ergc::api {
namespace {

// Samples per surface of the check that a decimated surface is within its
// bound: enough that a 100k-triangle surface has one on most triangles.
constexpr std::size_t kDecimationCheckSamples = 50000;

// The decimation budget of `settings` for `sketch`, absolute.
Expected<decoder::DecimationBudget> decimation_budget(const Sketch& sketch,
                                                      const DecodeSettings& settings) {
  decoder::DecimationBudget budget;
  budget.max_triangles = settings.max_triangles;
  if (budget.max_triangles > 0) return budget;
  if (!settings.max_error && !settings.decimate) return budget;  // none
  double relative = settings.max_error.value_or(default_decimation_error(sketch));
  if (!std::isfinite(relative) || relative < 0) {
    return usage_error("the decimation error must be a finite number >= 0");
  }
  budget.max_distance = relative * sketch.original.bounding_box.diagonal();
  return budget;
}

}  // namespace

Expected<DecimatedSurface> decimate_decoded(Mesh blended, const Sketch& sketch,
                                            const std::string& name,
                                            const DecodeSettings& settings) {
  auto budget = decimation_budget(sketch, settings);
  if (!budget) return budget.status();
  if ((budget->max_triangles > 0 || budget->max_distance > 0) && settings.on_stage) {
    settings.on_stage("decimating");
  }
  const decoder::DistanceMeter meter = [&blended](const Mesh& candidate) -> Expected<double> {
    return mesh_compare::hausdorff_distance(blended, candidate, kDecimationCheckSamples);
  };
  decoder::DecimationReport report;
  auto mesh = decoder::decimate_surface(blended, *budget, meter, &report);
  if (!mesh) return mesh.status().with_context(name);
  const double diagonal = sketch.original.bounding_box.diagonal();
  return DecimatedSurface{std::move(*mesh), report.triangles_before,
                          diagonal > 0 ? report.distance / diagonal : 0};
}

}  // namespace ergc::api
