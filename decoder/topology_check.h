// The decoder's proof (DESIGN "Reconstruction"): its output measured and
// compared with what the sketch says of the original.
#pragma once

#include <string>

#include "ergc/mesh.h"
#include "ergc/topology.h"

namespace ergc::decoder {

//! The decoder's proof: its output measured and compared with the original.
struct TopologyCheck {
  TopologyReport report;
  bool ok = false;  //!< closed, manifold, consistently oriented, same genus per component
  std::string
      message;  //!< when not ok: both values, e.g. "genus 3 in 1 component, original 4 in 1"
};

//! Measures `mesh` and compares it with `original`: components and genus per
//! component as multisets (component order differs between meshes).
TopologyCheck check_topology(const Mesh& mesh, const OriginalStats& original);

}  // namespace ergc::decoder
