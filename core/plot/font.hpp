#pragma once
// The embedded bitmap font of the plots: 5 x 9 glyphs (7 rows above the baseline, 2 descender
// rows) on a 6-pixel advance, for printable ASCII plus µ, ° and ±. Drawn by tonerdem, no system
// fonts are read.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace tonerdem::plot::font {

inline constexpr int glyph_width = 5;  ///< columns of ink
inline constexpr int glyph_rows = 9;   ///< rows 0..6 above the baseline, 7..8 descenders
inline constexpr int cap_height = 7;   ///< height of capitals and digits
inline constexpr int advance = 6;      ///< horizontal step from one glyph to the next

/// One row per entry, bit (glyph_width - 1 - c) set where column c has ink.
using Glyph = std::array<std::uint8_t, glyph_rows>;

/// The glyph of a code point; '?' for code points the font lacks.
const Glyph& glyph(char32_t code);

/// Decodes UTF-8 (malformed bytes become U+FFFD, drawn as '?').
std::vector<char32_t> decode_utf8(std::string_view text);

}  // namespace tonerdem::plot::font
