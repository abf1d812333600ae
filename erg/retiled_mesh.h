// T* made explicit: the mesh with every contour inserted as a chain of edges,
// each triangle labelled with its region. For exports and pictures only; the
// ERG itself never needs it.
#pragma once

#include <vector>

#include "erg/reeb_graph.h"

namespace ergc::erg {

struct RetiledMesh {
  Mesh mesh;  //!< original vertices first, then one vertex per cut
  std::vector<RegionIndex> triangle_region;
};

//! Triangulates every piece of every triangle (a convex polygon between two
//! levels) by a fan. The result is closed, manifold and oriented like `mesh`.
RetiledMesh retile(const Mesh& mesh, const MeshEdges& edges, const ErgTrace& trace);

}  // namespace ergc::erg
