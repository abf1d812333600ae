#include "ergc/node_type.h"

namespace ergc {

const char* node_type_name(NodeType type) {
  switch (type) {
    case NodeType::kMinimum:
      return "min";
    case NodeType::kMaximum:
      return "max";
    case NodeType::kSaddle:
      return "saddle";
    case NodeType::kDegenerate:
      return "degenerate";
    case NodeType::kHandleLike:
      return "handle_like";
    case NodeType::kMacro:
      return "macro";
  }
  return "unknown";
}

}  // namespace ergc
