// The header section of the .erg container (docs/FORMAT.md, "Header"): the
// flags, the quantization bits, the original mesh's statistics, the box, the
// direction and the levels. Plain bytes, but for gap-coded levels: a range
// coded stream that fills the rest of the section.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "container/framing.h"
#include "core/sketch.h"
#include "ergc/status.h"

namespace ergc::container {

//! What the header says about the rest of the file.
struct Header {
  bool draco_points = false;  //!< the point stream is a Draco point cloud
  std::size_t chunks = 1;     //!< v4: the chunks the file holds (else 1)
};

//! The header payload of `sketch` (on the grid already) in `version` 3 or
//! 4 (v4: with its chunk count and prefix errors; v3 needs one chunk).
//! `levels_on_grid` are its levels as quantized_levels gives them; when
//! empty, the levels are stored as f64.
std::string write_header(const Sketch& sketch, const std::vector<std::int64_t>& levels_on_grid,
                         bool draco_points, int version);

//! Reads a version 1 header into sketch->bits, original, direction and
//! levels. Every value is checked (flags, bits 4..24, counts against the
//! bytes left, a finite non-degenerate box, a unit direction, ascending
//! levels) and every byte must be used; else kBadInput through `fail`.
Expected<Header> read_header_v1(const Section& section, const FailAt& fail, Sketch* sketch);
//! The same for version 2: the box may be f32 or f24, the direction code
//! and the level mode are in the flags, the face count is stored as its
//! difference from a closed mesh's.
Expected<Header> read_header_v2(const Section& section, const FailAt& fail, Sketch* sketch);
//! The same for version 3: the error record (target, measured distances)
//! follows the bits.
Expected<Header> read_header_v3(const Section& section, const FailAt& fail, Sketch* sketch);
//! The same for version 4: the chunk count (and with a target, the error of
//! every prefix of chunks but the whole) follows the error record.
Expected<Header> read_header_v4(const Section& section, const FailAt& fail, Sketch* sketch);

}  // namespace ergc::container
