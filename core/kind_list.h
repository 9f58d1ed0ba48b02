#pragma once
// A list of kinds (the plant kinds, core/plant_kinds.h; the nominal kinds,
// core/nominal_kinds.h): each kind a struct with a `static constexpr kInfo` that has a
// `name`. withKind is the one place where a kind chosen at run time becomes a type, once
// per run.

#include <array>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <type_traits>

namespace fpi {

template <class... Kinds>
struct KindList {
  static constexpr std::size_t size = sizeof...(Kinds);
  // The kinds' infos, in the list's order.
  static constexpr std::array<const std::common_type_t<std::remove_cv_t<decltype(Kinds::kInfo)>...>*, size> infos{
      &Kinds::kInfo...};
  // The index of the kind named `name`; -1 when there is none.
  static int find(std::string_view name) {
    for (std::size_t k = 0; k < size; ++k)
      if (name == infos[k]->name) return static_cast<int>(k);
    return -1;
  }
};

// Calls f.template operator()<Kind>() for the kind at `index` of the list and returns its
// result (a default-constructible type).
template <class F, class... Kinds>
auto withKind(int index, KindList<Kinds...>, F&& f) {
  using First = std::tuple_element_t<0, std::tuple<Kinds...>>;
  using Result = decltype(f.template operator()<First>());
  Result r{};
  int k = 0;
  // The fold stops at the first kind whose turn it is; the cast says its value is not needed.
  static_cast<void>(((k++ == index ? (r = f.template operator()<Kinds>(), true) : false) || ...));
  return r;
}

}  // namespace fpi
