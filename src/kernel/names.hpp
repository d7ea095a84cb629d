// One table per option enum gives its parse_*, *_name and *_names functions (the names the
// CLI and Python spell), so that no front end maps names to values itself.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace tessera::detail {

template <class E>
struct Named {
  E value;
  std::string_view name;
};

template <class E, std::size_t N>
std::optional<E> parse_named(const Named<E> (&table)[N], std::string_view name) {
  for (const Named<E>& n : table)
    if (n.name == name) return n.value;
  return std::nullopt;
}

template <class E, std::size_t N>
std::string_view name_of(const Named<E> (&table)[N], E value) {
  for (const Named<E>& n : table)
    if (n.value == value) return n.name;
  return "?";
}

template <class E, std::size_t N>
std::vector<std::string_view> names_of(const Named<E> (&table)[N]) {
  std::vector<std::string_view> out;
  for (const Named<E>& n : table) out.push_back(n.name);
  return out;
}

}  // namespace tessera::detail
