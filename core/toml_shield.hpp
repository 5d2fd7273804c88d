#pragma once
// A shield between the config text and the TOML parser. toml++ 3.3.0 (Debian 12) reaches
// __builtin_unreachable() -- undefined behaviour -- when it tests one of 3019 non-ASCII code points
// (U+00A1-U+0499, U+2C5E-U+2FFF, U+3001-U+3057, U+FB26-U+FEFE) for whitespace, as it does outside
// strings and comments ("count = 3µ") and after a line-ending backslash in a multi-line string
// (marzer/tomlplusplus#190, #295). load_config parses a shielded copy of the text in which each of
// them is replaced, one to one, by a private-use code point that the parser classifies correctly,
// and maps the strings it reads and its messages back. The private-use block taken for this
// (U+E000-U+EBCA) is refused in the text, so the mapping is exact.
#include <string>
#include <string_view>

namespace tonerdem {

/// The shielded copy of `text` (UTF-8; malformed bytes are copied as they are for the parser to
/// report). InputError "<source>: line L, column C: ..." at a code point of the private-use block.
std::string shield_toml_text(std::string_view text, std::string_view source_name);

/// `text` with every placeholder mapped back to the code point it stands for.
std::string unshield_toml_text(std::string_view text);

}  // namespace tonerdem
