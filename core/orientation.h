// Consistent, outward orientation of a closed orientable mesh.
#pragma once

#include <cstddef>
#include <vector>

#include "core/connectivity.h"
#include "ergc/mesh.h"
#include "ergc/status.h"

namespace ergc {

struct OrientationFix {
  std::size_t flipped_faces = 0;       //!< triangles whose winding was reversed
  std::size_t flipped_components = 0;  //!< components turned so their normals point out
};

//! Relative winding: sets flips[t] (0 or 1) so that, after reversing the
//! triangles with flips[t] = 1, every manifold edge is traversed in opposite
//! directions, the first triangle of each edge-connected patch keeping its
//! winding. Returns the first triangles of the patches where no choice agrees
//! (non-orientable ones); their flips are left as far as propagation got.
std::vector<FaceIndex> propagate_orientation(const Mesh& mesh, const MeshEdges& edges,
                                             std::vector<std::uint8_t>& flips);

//! Flips triangles so that every manifold edge is traversed in opposite
//! directions by its two triangles, then turns each closed component so its
//! signed volume is positive (normals point outward). Requires a manifold mesh
//! whose edges are `edges` and whose vertices lie in `vertex_component` (as
//! measure_topology numbers them, `component_count` in all); returns a
//! kTopology error when a component is not orientable. The edges'
//! triangle_edges and corners are updated as faces flip.
Expected<OrientationFix> orient_consistently(Mesh& mesh, MeshEdges& edges,
                                             const std::vector<std::uint32_t>& vertex_component,
                                             std::size_t component_count);

}  // namespace ergc
