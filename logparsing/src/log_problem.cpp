#include "kicklab/log/log_problem.h"

namespace kicklab::log {

std::string formatProblem(const std::string& file, std::uint64_t offset,
                          std::optional<std::uint32_t> frame, const std::string& cause) {
  std::string s = file + ": byte " + std::to_string(offset);
  if (frame) s += ", frame " + std::to_string(*frame);
  return s + ": " + cause;
}

}  // namespace kicklab::log
