// Mesh repair: turn an open, pinched or messy surface into a closed orientable
// manifold the ERG accepts, and say exactly what was done.
#pragma once

#include <cstddef>
#include <string>

#include "ergc/export.h"
#include "ergc/mesh.h"
#include "ergc/status.h"

namespace ergc {

//! What repair_mesh changed, in counts.
struct ERGC_API RepairReport {
  std::size_t welded_vertices = 0;           //!< duplicates of an earlier position merged
  std::size_t degenerate_faces_removed = 0;  //!< a repeated vertex (after welding)
  std::size_t duplicate_faces_removed = 0;   //!< same vertex set as another face
  std::size_t isolated_vertices_removed = 0;
  std::size_t flipped_faces = 0;  //!< winding reversed to agree with neighbours
  std::size_t nonmanifold_vertices_split =
      0;  //!< copies made to separate pinched fans and non-manifold edges
  std::size_t holes_filled = 0;
  std::size_t hole_faces_added = 0;
  std::size_t holes_unfaired = 0;  //!< filled, but fairing failed (patch left flat)

  //! "welded 12 vertices, filled 5 holes (+230 faces), ..." or "nothing to repair".
  std::string summary() const;
};

//! Welds duplicate vertices (exact positions), drops faces with a repeated
//! vertex and duplicate faces, orients consistently, splits non-manifold
//! vertices and edges, and fills every hole (CGAL's triangulate, refine and
//! fair). Refuses with kTopology what cannot be repaired into a surface: a
//! non-orientable one (a Moebius band) and a triangle soup (most edges on the
//! boundary). The result is closed and manifold, or an error says why not.
ERGC_API Expected<Mesh> repair_mesh(const Mesh& mesh, RepairReport* report = nullptr);

//! The counts as the JSON object `ergc repair --json` prints (and encode and
//! graph under "repair"), less the topology and seconds the tool adds.
ERGC_API std::string repair_report_json(const RepairReport& report);

}  // namespace ergc
