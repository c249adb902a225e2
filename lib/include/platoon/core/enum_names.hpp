#pragma once
// One string table per enum: the names an enum's values have in files, on the command line and in
// messages. Each enum's toString and parse function read its table (and nothing else), so a name
// is spelt in one place.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace platoon {

template <typename E>
struct EnumName {
  E value;
  const char* name;
};

/// The name of `value` in `table` ("unknown" for a value the table lacks).
template <typename E, std::size_t N>
const char* nameIn(const std::array<EnumName<E>, N>& table, E value) {
  for (const EnumName<E>& n : table)
    if (n.value == value) return n.name;
  return "unknown";
}

/// The value named `name` in `table`, exactly as spelt there.
template <typename E, std::size_t N>
std::optional<E> valueIn(const std::array<EnumName<E>, N>& table, const std::string& name) {
  for (const EnumName<E>& n : table)
    if (name == n.name) return n.value;
  return std::nullopt;
}

/// Every name of `table`, in its order.
template <typename E, std::size_t N>
std::vector<std::string> namesIn(const std::array<EnumName<E>, N>& table) {
  std::vector<std::string> names;
  for (const EnumName<E>& n : table) names.emplace_back(n.name);
  return names;
}

/// "a, b, c": the names of `table` for a message.
template <typename E, std::size_t N>
std::string listOf(const std::array<EnumName<E>, N>& table) {
  std::string list;
  for (const EnumName<E>& n : table) list += (list.empty() ? "" : ", ") + std::string(n.name);
  return list;
}

}  // namespace platoon
