#pragma once
// Names joined for messages: "a, b, c" (or with another separator).

#include <string>
#include <vector>

namespace wbc::model {

inline std::string Join(const std::vector<std::string>& items, const std::string& separator = ", ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += separator;
    out += items[i];
  }
  return out;
}

}  // namespace wbc::model
