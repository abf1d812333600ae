// mesh -> checked, oriented mesh -> ERG: the first half of every verb that
// needs a graph (reeb_graph, encode, write_graph), written once.
#pragma once

#include "erg/prepared_mesh.h"
#include "erg/reeb_graph.h"
#include "ergc/reeb_graph.h"

namespace ergc::api {

struct GraphRun {
  erg::PreparedMesh prepared;
  ReebGraph graph;
  erg::ErgTrace trace;  //!< filled only when asked for (graph GLB export)
};

//! A direction of any length as the unit vector of the height function.
//! Divided by its largest component first, so that neither huge components
//! (1e308) overflow the length nor tiny ones (1e-320) underflow it. kUsage
//! for a zero or non-finite vector.
Expected<Vec3> unit_direction(const Vec3& direction);

//! Checks and orients `mesh` (erg::prepare_mesh), then builds its ERG with
//! `settings` (direction made a unit vector), keeping the trace when
//! `keep_trace`; reports the steps through settings.on_stage.
Expected<GraphRun> run_graph(Mesh mesh, const GraphSettings& settings, bool keep_trace);

}  // namespace ergc::api
