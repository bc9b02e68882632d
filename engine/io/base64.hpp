// Base64 (RFC 4648) for the inline arrays of VTK XML files. Whitespace is skipped, and
// padding may end any 4-character group: VTK encodes an array's header and its data as
// separate base64 runs written back to back.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace voltra::io {

// Throws an Error naming the offending character's position.
std::vector<std::byte> decodeBase64(std::string_view text);

}  // namespace voltra::io
