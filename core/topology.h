// Topology measurement: what `ergc info` reports, what the ERG requires of its
// input and what the decoder proves of its output.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/connectivity.h"
#include "ergc/mesh.h"
#include "ergc/topology.h"

namespace ergc {

//! Measures everything in TopologyReport. Linear in the mesh size.
TopologyReport measure_topology(const Mesh& mesh);
//! The same, reusing edges already built for this mesh. When
//! `vertex_component` is given it receives each vertex's component index
//! (kNoIndex for unreferenced vertices).
TopologyReport measure_topology(const Mesh& mesh, const MeshEdges& edges,
                                std::vector<std::uint32_t>* vertex_component = nullptr);

}  // namespace ergc
