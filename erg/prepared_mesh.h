// The ERG's precondition, checked once: a closed orientable 2-manifold,
// consistently and outwardly oriented, with its edges built.
#pragma once

#include "core/connectivity.h"
#include "core/orientation.h"
#include "core/topology.h"
#include "erg/contours.h"
#include "erg/regions.h"
#include "ergc/status.h"

namespace ergc::erg {

struct PreparedMesh {
  Mesh mesh;
  MeshEdges edges;
  TopologyReport topology;  //!< measured before reorientation
  OrientationFix orientation;
  //! Component of each vertex, numbered in order of first triangle (as in
  //! TopologyReport::components).
  std::vector<std::uint32_t> vertex_component;
};

//! Checks that `mesh` is a closed orientable manifold (else kTopology with the
//! defects and their counts) and orients it consistently and outwards.
Expected<PreparedMesh> prepare_mesh(Mesh mesh);

}  // namespace ergc::erg
