// Representative points of critical areas (paper section 3; DESIGN "Sketch"):
// the one vertex a node stands for, and the height range it covers.
#pragma once

#include <cstdint>
#include <vector>

#include "erg/heights.h"
#include "erg/prepared_mesh.h"
#include "erg/regions.h"
#include "ergc/reeb_graph.h"
#include "ergc/status.h"

namespace ergc::erg {

//! Sets, for every node (the critical region r has node region_node[r]), its
//! height range (over its vertices and its contours), its representative
//! point and its mesh component. The representative of a minimum area is its
//! lowest vertex, of a maximum area its highest; of a saddle or macro-node
//! the vertex whose link changes sign most often (a PL saddle), nearest the
//! middle of the node's vertex heights. Ties in height go to the lower vertex
//! index (simulation of simplicity). Fails with kInternal when a critical
//! region holds no vertex.
Status place_representatives(const PreparedMesh& input, const VertexHeights& heights,
                             const RegionSet& regions,
                             const std::vector<std::uint32_t>& region_node,
                             const std::vector<Contour>& contours, std::vector<Node>& nodes);

}  // namespace ergc::erg
