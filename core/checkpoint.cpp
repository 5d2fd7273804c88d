#include "core/checkpoint.hpp"

#include <bit>
#include <cstdio>

#include "core/errors.hpp"
#include "tonerdem/provenance.hpp"

namespace tonerdem {
namespace {

constexpr const char* kFormat = "tonerdem checkpoint";
constexpr std::int64_t kVersion = 1;

std::string hex(std::uint64_t v) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
  return s;
}

template <class T>
std::vector<std::int64_t> as_int64(const std::vector<T>& v) {
  std::vector<std::int64_t> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out[i] = std::bit_cast<std::int64_t>(std::uint64_t{v[i]});
  return out;
}

}  // namespace

// --- writing ---

CheckpointWriter::CheckpointWriter(const std::string& path) : file_(io::Hdf5File::create(path)) {}

void CheckpointWriter::operator()(const std::string& name, const std::vector<double>& v) {
  file_.write(path_of(name), std::span<const double>(v));
}

void CheckpointWriter::operator()(const std::string& name, const std::vector<std::uint64_t>& v) {
  file_.write(path_of(name), std::span<const std::int64_t>(as_int64(v)));
}

void CheckpointWriter::operator()(const std::string& name, const std::vector<std::uint32_t>& v) {
  file_.write(path_of(name), std::span<const std::uint32_t>(v));
}

void CheckpointWriter::operator()(const std::string& name, const std::vector<std::uint8_t>& v) {
  file_.write(path_of(name),
              std::span<const std::uint32_t>(std::vector<std::uint32_t>(v.begin(), v.end())));
}

void CheckpointWriter::operator()(const std::string& name, double value) {
  file_.set_attribute(prefix_, name, value);
}

void CheckpointWriter::scalar(const std::string& name, std::uint64_t value) {
  file_.set_attribute(prefix_, name, std::bit_cast<std::int64_t>(value));
}

void CheckpointWriter::commit(CheckpointInfo info, std::uint64_t state_digest) {
  file_.set_attribute("/checkpoint", "format", std::string(kFormat));
  file_.set_attribute("/checkpoint", "version", kVersion);
  file_.set_attribute("/checkpoint", "kind", info.kind);
  file_.set_attribute("/checkpoint", "member", std::bit_cast<std::int64_t>(info.member));
  file_.set_attribute("/checkpoint", "state_digest", hex(state_digest));
  file_.set_attribute("/checkpoint", "wall_seconds", info.wall_seconds);
  file_.set_attribute("/checkpoint", "git_hash", std::string(provenance::git_hash));
  file_.set_attribute("/checkpoint", "tonerdem_version", std::string(provenance::version));
  file_.set_attribute("/config", "toml", info.config_toml);
  file_.commit();
}

// --- reading ---

CheckpointReader::CheckpointReader(const std::string& path, const std::string& kind)
    : file_(io::Hdf5File::open_read(path)) {
  const auto text = [&](const char* name) {
    return file_.get_attribute_string("/checkpoint", name);
  };
  if (!file_.exists("/checkpoint") || !file_.has_attribute("/checkpoint", "format") ||
      text("format") != kFormat)
    throw InputError("'" + path + "' is not a tonerdem checkpoint (no /checkpoint@format '" +
                     kFormat + "')");
  const std::int64_t version = file_.get_attribute_int64("/checkpoint", "version");
  if (version != kVersion)
    throw InputError("checkpoint '" + path + "' has format version " + std::to_string(version) +
                     "; this tonerdem reads version " + std::to_string(kVersion));
  info_.kind = text("kind");
  if (info_.kind != kind)
    throw InputError("checkpoint '" + path + "' holds a " + info_.kind + ", not a " + kind);
  info_.config_toml = file_.get_attribute_string("/config", "toml");
  info_.member = std::bit_cast<std::uint64_t>(file_.get_attribute_int64("/checkpoint", "member"));
  info_.wall_seconds = file_.get_attribute_double("/checkpoint", "wall_seconds");
  info_.git_hash = text("git_hash");
  const std::string digest = text("state_digest");
  std::size_t used = 0;
  try {
    stored_digest_ = std::stoull(digest, &used, 16);
  } catch (const std::exception&) {
    used = 0;
  }
  if (digest.size() != 16 || used != 16)
    throw InputError("checkpoint '" + path + "' has a malformed state digest '" + digest + "'");
}

void CheckpointReader::operator()(const std::string& name, std::vector<double>& v) {
  v = file_.read_doubles(path_of(name));
}

std::vector<std::int64_t> CheckpointReader::integers(const std::string& name,
                                                     std::uint64_t max) const {
  std::vector<std::int64_t> raw = file_.read_int64(path_of(name));
  for (std::int64_t x : raw)
    if (x < 0 || static_cast<std::uint64_t>(x) > max)
      throw InputError("checkpoint '" + file_.path() + "': " + path_of(name) + " holds " +
                       std::to_string(x) + ", outside [0, " + std::to_string(max) + "]");
  return raw;
}

void CheckpointReader::operator()(const std::string& name, std::vector<std::uint64_t>& v) {
  const std::vector<std::int64_t> raw = file_.read_int64(path_of(name));
  v.resize(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) v[i] = std::bit_cast<std::uint64_t>(raw[i]);
}

void CheckpointReader::operator()(const std::string& name, std::vector<std::uint32_t>& v) {
  const std::vector<std::int64_t> raw = integers(name, 0xffffffffull);
  v.assign(raw.begin(), raw.end());
}

void CheckpointReader::operator()(const std::string& name, std::vector<std::uint8_t>& v) {
  const std::vector<std::int64_t> raw = integers(name, 0xff);
  v.assign(raw.begin(), raw.end());
}

void CheckpointReader::operator()(const std::string& name, double& value) {
  value = file_.get_attribute_double(prefix_, name);
}

std::uint64_t CheckpointReader::scalar(const std::string& name, std::uint64_t max) const {
  const auto v = std::bit_cast<std::uint64_t>(file_.get_attribute_int64(prefix_, name));
  if (v > max)
    throw InputError("checkpoint '" + file_.path() + "': " + path_of(name) + " = " +
                     std::to_string(v) + " is out of range");
  return v;
}

void CheckpointReader::verify(std::uint64_t state_digest) const {
  if (state_digest != stored_digest_)
    throw InputError("checkpoint '" + file_.path() + "' is damaged: its state digest is " +
                     hex(state_digest) + ", not the stored " + hex(stored_digest_));
}

}  // namespace tonerdem
