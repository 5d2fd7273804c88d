#include "core/toml_shield.hpp"

#include <array>
#include <cstddef>
#include <cstdio>

#include "core/errors.hpp"

namespace tonerdem {
namespace {

/// The code points toml++ 3.3.0 misclassifies, and the first placeholder of each span.
struct Span {
  char32_t first, last, placeholder;
};
constexpr char32_t kBlockFirst = 0xE000;
constexpr std::array<Span, 4> kSpans{{{0x00A1, 0x0499, 0xE000},
                                      {0x2C5E, 0x2FFF, 0xE3F9},
                                      {0x3001, 0x3057, 0xE79B},
                                      {0xFB26, 0xFEFE, 0xE7F2}}};
constexpr char32_t kBlockLast = 0xEBCA;
constexpr bool contiguous() {  // the placeholders of the spans follow each other from kBlockFirst
  char32_t next = kBlockFirst;
  for (const Span& s : kSpans) {
    if (s.placeholder != next) return false;
    next += s.last - s.first + 1;
  }
  return next == kBlockLast + 1;
}
static_assert(contiguous());

/// The code point of the well-formed 2- or 3-byte UTF-8 sequence at `s[i]`, and its length; 0
/// bytes for anything else (ASCII, 4-byte sequences, malformed bytes).
struct Decoded {
  char32_t cp = 0;
  std::size_t bytes = 0;
};
Decoded decode(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const auto cont = [&](std::size_t k) { return i + k < s.size() && (b(k) & 0xC0) == 0x80; };
  if (b(0) >= 0xC2 && b(0) <= 0xDF && cont(1))
    return {static_cast<char32_t>((b(0) & 0x1F) << 6 | (b(1) & 0x3F)), 2};
  if (b(0) >= 0xE0 && b(0) <= 0xEF && cont(1) && cont(2)) {
    const auto cp = static_cast<char32_t>((b(0) & 0x0F) << 12 | (b(1) & 0x3F) << 6 | (b(2) & 0x3F));
    if (cp >= 0x800 && (cp < 0xD800 || cp > 0xDFFF)) return {cp, 3};
  }
  return {};
}

void encode(char32_t cp, std::string& out) {
  if (cp < 0x800) {
    out += static_cast<char>(0xC0 | cp >> 6);
  } else {
    out += static_cast<char>(0xE0 | cp >> 12);
    out += static_cast<char>(0x80 | (cp >> 6 & 0x3F));
  }
  out += static_cast<char>(0x80 | (cp & 0x3F));
}

/// Rewrites every decoded code point through `map`, copying everything else byte by byte.
template <class Map>
std::string rewrite(std::string_view text, Map&& map) {
  std::string out;
  out.reserve(text.size() + text.size() / 2);
  for (std::size_t i = 0; i < text.size();) {
    const Decoded d = decode(text, i);
    if (d.bytes == 0) {
      out += text[i++];
      continue;
    }
    encode(map(d.cp, i), out);
    i += d.bytes;
  }
  return out;
}

[[noreturn]] void refuse(std::string_view text, std::size_t at, char32_t cp,
                         std::string_view source) {
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k < at; ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[k]) & 0xC0) != 0x80) {
      ++column;  // one per character: UTF-8 continuation bytes do not count
    }
  }
  std::array<char, 16> hex{};
  std::snprintf(hex.data(), hex.size(), "U+%04X", static_cast<unsigned>(cp));
  throw InputError(std::string(source) + ": line " + std::to_string(line) + ", column " +
                   std::to_string(column) + ": the private-use character " + hex.data() +
                   " is not accepted (U+E000-U+EBCA are reserved by the config loader)");
}

}  // namespace

std::string shield_toml_text(std::string_view text, std::string_view source_name) {
  return rewrite(text, [&](char32_t cp, std::size_t at) -> char32_t {
    if (cp >= kBlockFirst && cp <= kBlockLast) refuse(text, at, cp, source_name);
    for (const Span& s : kSpans)
      if (cp >= s.first && cp <= s.last) return s.placeholder + (cp - s.first);
    return cp;
  });
}

std::string unshield_toml_text(std::string_view text) {
  return rewrite(text, [](char32_t cp, std::size_t) -> char32_t {
    for (const Span& s : kSpans)
      if (cp >= s.placeholder && cp <= s.placeholder + (s.last - s.first))
        return s.first + (cp - s.placeholder);
    return cp;
  });
}

}  // namespace tonerdem
