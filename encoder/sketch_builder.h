// Graph -> Sketch: the critical sections, the graph, and optionally
// intermediate sections along arcs (paper section 6).
#pragma once

#include <cstddef>
#include <vector>

#include "core/sketch.h"
#include "core/topology.h"
#include "erg/reeb_graph.h"
#include "ergc/encode.h"

namespace ergc::encoder {

//! Per arc of a graph, the positions in its chain (ascending, both ends
//! excluded) of the contours kept as intermediate sections.
using ArcSections = std::vector<std::vector<std::size_t>>;

//! The intermediate sections `options` asks for: spread evenly, or where the
//! shape changes by more than options.tolerance (encoder/section_selection.h).
ArcSections chosen_sections(const ReebGraph& graph, const TopologyReport& topology,
                            const SectionSettings& options);

//! The sketch of `graph` for the mesh described by `topology`: every node's
//! boundary contours, every arc's end contours plus the chosen intermediate
//! ones, as 2D points in their level planes. Levels no kept contour uses are
//! dropped. Points are copied exactly (no simplification, no quantization).
Sketch build_sketch_with(const ReebGraph& graph, const TopologyReport& topology,
                         const ArcSections& sections);
//! build_sketch with the sections `options` chooses.
Sketch build_sketch(const ReebGraph& graph, const TopologyReport& topology,
                    const SectionSettings& options = {});

}  // namespace ergc::encoder
