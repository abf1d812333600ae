// The Reeb graph as files: JSON (nodes, arcs, contours with their points,
// stats), Graphviz DOT (nodes coloured by type, ranked by height) and GLB (the
// retiled surface coloured by region, contours as line loops, the graph as
// points and lines: the paper's Fig. 9 in any glTF viewer).
#pragma once

#include <string>

#include "ergc/export.h"
#include "ergc/mesh.h"
#include "ergc/reeb_graph.h"
#include "ergc/status.h"

namespace ergc {

//! The summary of DESIGN.md's graph contract as a JSON object (`seconds`
//! excluded: the caller adds it): slices levels refinements nodes{...} arcs
//! loops euler genus morse_ok, plus direction, nudged_levels and
//! per-component invariants.
ERGC_API std::string graph_summary_json(const ReebGraph& graph);

//! Builds the graph of `mesh` (as reeb_graph does) and writes it to `path`
//! by extension: .json, .dot or .glb, atomically. Errors: those of
//! reeb_graph; kUsage for an unknown extension or an unwritable path. The
//! stage "writing PATH" is reported through settings.on_stage just before the
//! file is written.
ERGC_API Expected<ReebGraph> write_graph(const std::string& path, const Mesh& mesh,
                                         const GraphSettings& settings);

}  // namespace ergc
