#pragma once
// The TOML configuration layer: reads, validates and writes tonerdem::Config.
//
// Layout: one table per member of Config ([simulation], [domain], [rollers], [toner],
// [contact.toner_toner], [contact.toner_imaging_roller], [contact.toner_drum], [output]); every
// key is optional and starts from the default of Config{}. Every failure (syntax, unknown table or
// key, wrong type, out-of-range or inconsistent value) throws tonerdem::InputError with a one-line
// message "<source>: <dotted.key>: <what is wrong, with the allowed range>".
#include <string>
#include <string_view>

#include "core/config.hpp"

namespace tonerdem {

/// Parses `toml_text` (named `source_name` in messages) over `base` (default: Config{}).
Config load_config(std::string_view toml_text, std::string_view source_name,
                   const Config& base = Config{});

/// Reads the file at `path` (an unreadable file is an InputError naming it), then load_config.
Config load_config_file(const std::string& path, const Config& base = Config{});

/// The file's configuration, or the embedded default when `path` is empty (the CLI's --config).
Config load_config_or_default(const std::string& path);

/// The range and cross-field checks of load_config, for a Config built or changed in code (e.g.
/// by command-line overrides). Throws InputError naming the first offending dotted key.
void validate_config(const Config& config, std::string_view source_name);

/// The complete default configuration: every key with its value in Config{}, its unit, meaning
/// and allowed range in a comment. load_config(default_config_toml(), ...) gives Config{}.
std::string default_config_toml();

/// All keys of `config` as TOML that load_config accepts and that round-trips bitwise.
std::string to_toml(const Config& config);

}  // namespace tonerdem
