#include "formats/json_nesting.h"

#include "core/parse_error.h"

namespace ergc::formats {

Status check_json_nesting(std::string_view json, const std::string& name, std::size_t max_depth,
                          std::size_t base) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character cannot end the string
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    switch (c) {
      case '"':
        in_string = true;
        break;
      case '[':
      case '{':
        if (++depth > max_depth) {
          return parse_error_at_byte(
              name, "JSON nesting deeper than " + std::to_string(max_depth) + " levels", base + i);
        }
        break;
      case ']':
      case '}':
        if (depth > 0) --depth;  // unbalanced text is the parser's to refuse
        break;
      default:
        break;
    }
  }
  return Status::ok();
}

}  // namespace ergc::formats
