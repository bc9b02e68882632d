#include "io/base64.hpp"

#include <array>
#include <cctype>

#include "core/error.hpp"

namespace voltra::io {
namespace {

constexpr std::array<int, 256> makeTable() {
  std::array<int, 256> table{};
  for (int& v : table) v = -1;
  const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (int i = 0; i < 64; ++i) table[static_cast<unsigned char>(alphabet[i])] = i;
  return table;
}
constexpr std::array<int, 256> kTable = makeTable();

}  // namespace

std::vector<std::byte> decodeBase64(std::string_view text) {
  std::vector<std::byte> out;
  out.reserve(text.size() / 4 * 3);
  int group[4];
  int count = 0;
  int padding = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (std::isspace(c)) continue;
    if (c == '=') {
      if (count < 2) fail("base64: misplaced '=' at character ", i);
      group[count++] = 0;
      ++padding;
    } else {
      if (padding > 0) fail("base64: data after '=' inside a group at character ", i);
      if (kTable[c] < 0) fail("base64: invalid character 0x", std::hex, int(c), std::dec, " at character ", i);
      group[count++] = kTable[c];
    }
    if (count == 4) {
      const unsigned value =
          unsigned(group[0]) << 18 | unsigned(group[1]) << 12 | unsigned(group[2]) << 6 | unsigned(group[3]);
      out.push_back(std::byte(value >> 16));
      if (padding < 2) out.push_back(std::byte((value >> 8) & 0xff));
      if (padding < 1) out.push_back(std::byte(value & 0xff));
      count = 0;
      padding = 0;
    }
  }
  if (count != 0) fail("base64: the text ends inside a group (", count, " of 4 characters)");
  return out;
}

}  // namespace voltra::io
