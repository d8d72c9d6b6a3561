#include "kicklab/log/enum_names.h"

namespace kicklab::log {

std::string enumElementKey(std::string_view enumeration, std::string_view element) {
  std::string_view key = element;
  if (!enumeration.empty() && key.size() > enumeration.size() &&
      key.substr(0, enumeration.size()) == enumeration && key[enumeration.size()] == '.') {
    key.remove_prefix(enumeration.size() + 1);
  } else if (const auto dot = key.rfind('.'); dot != std::string_view::npos) {
    key.remove_prefix(dot + 1);
  }
  while (!key.empty() && key.front() == '_') key.remove_prefix(1);
  while (!key.empty() && key.back() == '_') key.remove_suffix(1);
  return std::string(key);
}

}  // namespace kicklab::log
