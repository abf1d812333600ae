// The chunks of a progressive sketch (format v4, docs/FORMAT.md "Chunks"):
// chunk 0 holds the graph and the critical sections (enough to decode the
// exact genus), each later chunk more intermediate sections on the arcs.
// Here: the contours' file order, the sketch of chunk 0 alone, and the
// placement of a refinement's sections on their arcs as a reader adds them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/sketch.h"
#include "ergc/status.h"

namespace ergc::container {

//! A sketch with its contours in file order: chunk 0's in their order in the
//! sketch, then each later chunk's sorted by (arc, level).
struct ChunkedSketch {
  Sketch sketch;  //!< contours reordered, node and arc indices remapped
  //! chunk_starts[k] is the first contour of chunk k; the last entry is the
  //! contour count (so there are chunks + 1 entries).
  std::vector<std::size_t> chunk_starts;
  //! The arc each contour of a later chunk refines, indexed by contour -
  //! chunk_starts[1].
  std::vector<std::uint32_t> refined_arcs;
  std::size_t chunks() const { return chunk_starts.size() - 1; }
};

//! The number of chunks the contours' tags ask for (1 + the largest tag).
std::size_t chunk_count(const Sketch& sketch);

//! kInternal unless the tags are dense (every chunk 1..K-1 holds a contour),
//! every contour of a later chunk is an intermediate section of exactly one
//! arc and of no node, on an arc whose sections ascend in level (so a reader
//! places it by its level), and there is one prefix error per chunk but the last
//! when the error record has a target (none without). Indices must be in
//! range (check_sketch first).
Status check_chunks(const Sketch& sketch);

//! `sketch` (checked by check_chunks) in file order.
ChunkedSketch order_by_chunk(const Sketch& sketch);

//! The sketch of chunk 0 alone: the first `contours` contours of `ordered`
//! (in file order), its arcs without the sections of later chunks.
Sketch base_chunk(const Sketch& ordered, std::size_t contours);

//! Adds contour `c` of `sketch` to `arc` as an intermediate section, where
//! its level puts it; false (nothing changed) unless the arc's sections
//! ascend in level, its level lies strictly between the levels of the arc's
//! two ends and no section of the arc lies on it already.
bool insert_section(Sketch* sketch, std::uint32_t arc, std::uint32_t c);

}  // namespace ergc::container
