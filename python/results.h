// The library's result types as Python dicts, keyed like the command line
// tool's --json output (DESIGN.md "Command line contract"), with numpy
// arrays where the JSON has lists of points.
#pragma once

#include <pybind11/pybind11.h>

#include "ergc/compare.h"
#include "ergc/decode.h"
#include "ergc/reeb_graph.h"
#include "ergc/repair.h"
#include "ergc/sketch_info.h"
#include "ergc/topology.h"

namespace ergc::python {

//! The keys of `ergc info --json` on a mesh (without file, format, polygons
//! and seconds): vertices faces edges components boundary_edges ... euler
//! genus genus_per_component bbox (min and max as tuples). An undefined
//! genus is None. Built from topology_json, as the tool's are.
pybind11::dict topology_dict(const TopologyReport& report);

//! The keys of `ergc info FILE.erg --json` without file, format and seconds
//! (sketch_info_json): version bytes bits draco sections original direction
//! levels nodes arcs loops contours points genus euler components.
pybind11::dict sketch_info_dict(const SketchInfo& info);

//! The keys of `ergc repair --json` without topology and seconds
//! (repair_report_json), plus summary (RepairReport::summary).
pybind11::dict repair_report_dict(const RepairReport& report);

//! What `ergc graph -o FILE.json` writes: stats (the keys of `ergc graph
//! --json`), levels (float64 heights), nodes, arcs and contours (points as
//! float64 N x 3 arrays).
pybind11::dict graph_dict(const ReebGraph& graph);

//! The keys of `ergc decode --json` without seconds, plus topology_message
//! (empty when topology_ok).
pybind11::dict decode_report_dict(const Decoded& decoded);

//! The keys of `ergc compare --json` without seconds; the topologies agree
//! under `same_topology`.
pybind11::dict comparison_dict(const Comparison& comparison);

}  // namespace ergc::python
