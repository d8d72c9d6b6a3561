#pragma once
// Standard base64 (RFC 4648 section 4, with padding), for data: URIs.

#include <string>
#include <string_view>

namespace kicklab::base {

std::string base64(std::string_view bytes);

}  // namespace kicklab::base
