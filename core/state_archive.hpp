#pragma once
// The dynamic state of a run, named member by member, for checkpoints (core/checkpoint.hpp) and
// state digests. Every class whose members change during a run has
//
//   template <class Archive> void visit_state(Archive& a);
//
// calling a(name, member) for each of them. An Archive writes them (a checkpoint), reads them
// back (a restart: vectors are resized to the stored length) or hashes them (StateDigest); one
// list per class serves all three, so a member added to the state cannot be saved but not restored.
// Members: double or std::uint64_t scalars, std::vector of double, std::uint64_t, std::uint32_t
// or std::uint8_t; a.fields(name, vector_of_structs, &S::m1, &S::m2, ...) visits one column per
// struct member; a.group(name, f) nests names ("contacts/eta").
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace tonerdem {

/// A 64-bit FNV-1a hash of the names, lengths and bit patterns of the visited state: two runs are
/// in the same state exactly when their digests agree (up to hash collisions).
class StateDigest {
 public:
  template <class T>
  void operator()(const std::string& name, const std::vector<T>& column) {
    bytes(name.data(), name.size());
    const std::uint64_t n = column.size();
    bytes(&n, sizeof n);
    bytes(column.data(), column.size() * sizeof(T));
  }
  template <class T>
  void operator()(const std::string& name, const T& scalar) {
    bytes(name.data(), name.size());
    bytes(&scalar, sizeof scalar);
  }
  template <class S, class... M>
  void fields(const std::string& name, const std::vector<S>& rows, M S::*... members) {
    (column_of(name, rows, members), ...);
  }
  template <class F>
  void group(const std::string& name, F&& visit) {
    bytes(name.data(), name.size());
    visit();
  }
  [[nodiscard]] std::uint64_t value() const { return hash_; }

 private:
  template <class S, class M>
  void column_of(const std::string& name, const std::vector<S>& rows, M S::*member) {
    std::vector<M> column(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) column[i] = rows[i].*member;
    (*this)(name, column);
  }
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) hash_ = (hash_ ^ p[i]) * 0x100000001b3ull;
  }
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

/// The digest of anything with visit_state.
template <class T>
std::uint64_t state_digest(const T& object) {
  StateDigest d;
  const_cast<T&>(object).visit_state(d);  // StateDigest only reads
  return d.value();
}

}  // namespace tonerdem
