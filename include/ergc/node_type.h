// The kinds of critical area (paper section 3), shared by the Reeb graph and
// the Sketch a container holds: one enum, one name table.
#pragma once

#include <cstdint>

#include "ergc/export.h"

namespace ergc {

//! Every node has exactly one type; degenerate and handle-like areas are
//! extrema spread over several loops (ExtremumKind says which way they open).
//! The values are stored in .erg files: never renumber them.
enum class NodeType : std::uint8_t {
  kMinimum = 0,
  kMaximum = 1,
  kSaddle = 2,
  kDegenerate = 3,
  kHandleLike = 4,
  kMacro = 5,
};
inline constexpr int kNodeTypes = 6;

//! For degenerate and handle-like nodes: on which side of its loops the node
//! lies. Stored in .erg files like NodeType.
enum class ExtremumKind : std::uint8_t { kNone = 0, kMinimum = 1, kMaximum = 2 };

//! "min", "max", "saddle", "degenerate", "handle_like", "macro": the names of
//! the JSON contract (DESIGN.md), also used in text reports.
ERGC_API const char* node_type_name(NodeType type);

}  // namespace ergc
