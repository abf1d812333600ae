// The ERG as files: JSON (nodes, arcs, contours with their points, stats),
// Graphviz DOT (nodes coloured by type, ranked by height) and GLB (T* coloured
// by region, contours as line loops, the graph as points and lines: the
// paper's Fig. 9 in any glTF viewer).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "erg/reeb_graph.h"
#include "ergc/status.h"

namespace ergc::graph_export {

//! The summary keys of DESIGN.md's graph contract (`seconds` excluded: the
//! caller adds it): slices levels refinements nodes{...} arcs loops euler genus
//! morse_ok, plus direction, nudged_levels and per-component invariants.
nlohmann::json graph_summary(const ReebGraph& graph);

//! The whole graph: summary as "stats", nodes, arcs, contours with points.
nlohmann::json graph_document(const ReebGraph& graph);

//! Graphviz text: one vertex per node (colour by type), one edge per arc,
//! nodes at the same level on the same rank, lowest at the bottom.
std::string graph_dot(const ReebGraph& graph);

//! Writes the graph to `path` by extension: .json, .dot or .glb (the GLB also
//! needs the prepared mesh and the build's trace). Atomic; kUsage for an
//! unknown extension.
Status write_graph(const std::string& path, const ReebGraph& graph, const erg::PreparedMesh& mesh,
                   const erg::ErgTrace& trace);

}  // namespace ergc::graph_export
