#include "decoder/topology_check.h"

#include <vector>

#include "core/topology.h"

namespace ergc::decoder {
namespace {

std::string describe(long genus, std::size_t components, const std::vector<long>& per) {
  std::string s = "genus " + std::to_string(genus) + " in " + std::to_string(components) +
                  (components == 1 ? " component" : " components");
  if (components > 1) {
    s += " (";
    for (std::size_t i = 0; i < per.size(); ++i) {
      if (i > 0) s += ',';
      s += std::to_string(per[i]);
    }
    s += ")";
  }
  return s;
}

}  // namespace

TopologyCheck check_topology(const Mesh& mesh, const OriginalStats& original) {
  TopologyCheck check;
  check.report = measure_topology(mesh);
  const TopologyReport& r = check.report;
  const std::vector<long> got = sorted_genus(r);
  const std::vector<long> want = sorted_genus(original);
  check.ok = r.closed && r.manifold && r.orientable && r.consistently_oriented && got == want;
  if (!check.ok) {
    std::string what = "decoded surface has " +
                       describe(r.genus.value_or(-1), r.components.size(), got) +
                       ", the original " + describe(original.genus(), original.components(), want);
    if (!r.closed || !r.manifold || !r.consistently_oriented)
      what += "; it is " +
              (r.defects().empty() ? std::string("not consistently oriented") : r.defects());
    check.message = what;
  }
  return check;
}

}  // namespace ergc::decoder
