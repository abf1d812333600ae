// What a .erg container holds, read without rebuilding a surface (`ergc info`).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "ergc/export.h"
#include "ergc/mesh.h"
#include "ergc/node_type.h"
#include "ergc/status.h"
#include "ergc/topology.h"

namespace ergc {

//! One section of a container as stored (framing included: tag, length, CRC).
struct SectionSize {
  std::string name;  //!< "header", "graph", "contours", "points" or "points (draco)"
  std::size_t bytes = 0;
};

//! One chunk of a progressive sketch (format version 4; a file of an older
//! version is one chunk): the graph and critical sections, then each round
//! of intermediate sections the error-bounded encoder added.
struct ChunkInfo {
  //! The file's bytes up to the end of this chunk: the smallest byte budget
  //! (DecodeSettings::max_bytes) that decodes it.
  std::size_t bytes = 0;
  //! The decoded surface of the chunks up to this one: its symmetric
  //! Hausdorff and mean distance from the original, relative to the
  //! diagonal, as the encoder measured them (0 when the file has no record).
  double hausdorff_rel = 0;
  double mean_rel = 0;
};

//! How a container is laid out: docs/FORMAT.md.
struct ContainerInfo {
  int version = 0;
  int bits = 0;        //!< quantization bits per coordinate, relative to the bbox diagonal
  bool draco = false;  //!< the point stream is a Draco point cloud
  std::size_t total_bytes = 0;
  std::size_t contours = 0;
  std::size_t points = 0;
  std::vector<SectionSize> sections;  //!< in file order; bytes sum to total_bytes minus the prefix
  std::vector<ChunkInfo> chunks;      //!< every chunk of the file, in order
  //! How many chunks were read (all but under a byte budget), and the bytes
  //! they take from the start of the file.
  std::size_t chunks_read = 0;
  std::size_t bytes_read = 0;
};

//! A container's contents in counts: what `ergc info FILE.erg` prints.
struct ERGC_API SketchInfo {
  ContainerInfo container;
  OriginalStats original;
  Vec3 direction{0, 0, 1};
  std::size_t levels = 0;
  std::size_t node_counts[kNodeTypes] = {};  //!< indexed by NodeType
  std::size_t nodes = 0;
  std::size_t arcs = 0;
  //! What an error-bounded encode aimed at and achieved (format version 3),
  //! relative to the original's bounding-box diagonal; all 0 for a sketch of
  //! fixed slicing or an older file. The distances are rounded up to 1e-5.
  double max_error = 0;
  double hausdorff_rel = 0;
  double mean_rel = 0;
  //! Independent cycles of the stored graph: arcs - nodes + components.
  long loops() const;
};

//! Reads container bytes and checks the sketch as decode would before it
//! builds anything, so a file one refuses the other refuses too. `name`
//! names the input in messages. Errors: kBadInput "NAME: what (byte N)" for
//! any corruption or an inconsistent sketch.
ERGC_API Expected<SketchInfo> inspect(std::string_view bytes, const std::string& name);

//! The counts as the JSON object `ergc info FILE.erg --json` prints, less
//! what the tool adds (file, format, seconds): version bytes bits draco
//! sections{NAME: bytes} original{...} direction levels nodes{total,min,...}
//! arcs loops contours points genus euler components max_error hausdorff_rel
//! mean_rel chunk_count chunks[{bytes hausdorff_rel mean_rel}].
ERGC_API std::string sketch_info_json(const SketchInfo& info);

//! One section stored in a sketch, as the polyline it is in the original's
//! coordinates: closed (the last point joins the first), planar, on the level
//! at `height` along the sketch's direction.
struct SketchSection {
  std::vector<Vec3> points;
  double height = 0;
};

//! A node of the stored graph: its representative point (the extreme vertex
//! of an extremum, the saddle vertex otherwise) and its type.
struct SketchGraphNode {
  Vec3 position;
  NodeType type = NodeType::kMinimum;
};

//! What a sketch stores, as geometry a viewer can draw over the decoded
//! surface: every section (critical and intermediate, in file order), the
//! nodes, and the arcs as (lower node, upper node) index pairs.
struct SketchGeometry {
  std::vector<SketchSection> contours;
  std::vector<SketchGraphNode> nodes;
  std::vector<std::array<std::size_t, 2>> arcs;
};

//! Reads container bytes, checks the sketch as inspect() does, and lifts its
//! sections from their level planes to 3D. `name` names the input in
//! messages. Errors: those of inspect().
ERGC_API Expected<SketchGeometry> sketch_geometry(std::string_view bytes, const std::string& name);

//! True when `bytes` starts with the container's magic ("ERG" 0x1A).
ERGC_API bool is_sketch(std::string_view bytes);

}  // namespace ergc
