#pragma once
// Bridges between IDL sequences / strings in generated C structs and C++ containers.
// Writing: a sequence may borrow a vector's storage for the duration of one write().
// Reading: a lent sequence is viewed as a span.
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace tcf::dds {

/// Points `seq` at `values` without copying; `values` must outlive the write.
template <class Seq, class V>
void borrow(Seq& seq, std::span<V> values) {
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  static_assert(sizeof(Element) == sizeof(V), "sequence element and vector element differ");
  seq._buffer = reinterpret_cast<Element*>(values.data());
  seq._length = static_cast<std::uint32_t>(values.size());
  seq._maximum = seq._length;
  seq._release = false;
}
template <class Seq, class V>
void borrow(Seq& seq, std::vector<V>& values) {
  borrow(seq, std::span<V>(values));
}

/// Read-only view of a received sequence.
template <class Seq>
auto view(const Seq& seq) {
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  return std::span<const Element>(seq._buffer, seq._length);
}

/// C string field for writing; `text` must outlive the write.
inline char* borrow(const std::string& text) { return const_cast<char*>(text.c_str()); }

/// A received string field (null-safe).
inline std::string text(const char* field) { return field == nullptr ? std::string() : field; }

}  // namespace tcf::dds
